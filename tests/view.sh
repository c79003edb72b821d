#!/usr/bin/env bash
# `hydrolink view` on a short run: the page in headless Chromium (web/tests/replay.mjs, with
# playwright-core from web/node_modules), and the server's answers to paths outside its own (404).
#
#   view.sh HYDROLINK WORLD
#
# VIEW_UNTIL: how long the run goes (s; 0.2 unless given).
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/viewer_common.sh"

"$hydrolink" run "$world" --quiet --until "${VIEW_UNTIL:-0.2}" --out "$work/run"
serve "$work/view.log" "$hydrolink" view "$work/run" --port 0
echo "serving at $url"
expect_404 /../../etc/passwd /%2e%2e/%2e%2e/etc/passwd /..%2f..%2fetc/passwd /web/index.html \
  /node_modules/three/package.json /api/frame/../../frames.csv /api/frame/x

node "$here/../web/tests/replay.mjs" "$url" "$work/run"
