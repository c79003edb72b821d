#!/usr/bin/env bash
# Sets up and builds hydrolink, then runs the test suite except the long runs (label `long`).
# The exit code is ctest's. Extra arguments go to ctest, e.g. ./scripts/test.sh -L unit
# A build configured with -DHYDROLINK_TESTS=OFF has no tests: that is an error, not a pass.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
exec ctest --test-dir "${HYDROLINK_BUILD_DIR:-build}" --output-on-failure --no-tests=error -j2 -LE long "$@"
