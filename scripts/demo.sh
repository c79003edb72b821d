#!/usr/bin/env bash
# Sets up and builds hydrolink, then runs the dam break with a floating box into
# out/dam_break_box.
# Extra arguments go to `hydrolink run`, e.g. ./scripts/demo.sh --until 0.5 --threads 4
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
exec "${HYDROLINK_BUILD_DIR:-build}/hydrolink" run worlds/dam_break_box.sdf --out out/dam_break_box "$@"
