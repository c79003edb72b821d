#!/usr/bin/env bash
# `hydrolink view` on a short run: the page in headless Chromium (web/tests/replay.mjs, with
# playwright-core from web/node_modules), and the server's answers to paths outside its own (404).
#
#   view.sh HYDROLINK WORLD
set -euo pipefail

if (($# != 2)); then
  echo "usage: $0 HYDROLINK WORLD" >&2
  exit 64
fi
hydrolink=$1 world=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

work=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-view.XXXXXX")
server=
cleanup() {
  [[ -n $server ]] && kill "$server" 2>/dev/null && wait "$server" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$hydrolink" run "$world" --quiet --until 0.2 --out "$work/run"
"$hydrolink" view "$work/run" --port 0 >"$work/view.log" 2>&1 &
server=$!
for _ in $(seq 50); do
  url=$(grep -o 'http://[^ ]*' "$work/view.log" || true)
  [[ -n $url ]] && break
  sleep 0.1
done
[[ -n $url ]] || fail "no URL printed: $(cat "$work/view.log")"
echo "serving at $url"

for path in /../../etc/passwd /%2e%2e/%2e%2e/etc/passwd /..%2f..%2fetc/passwd /web/index.html \
            /node_modules/three/package.json /api/frame/../../frames.csv /api/frame/x; do
  code=$(curl -s -o /dev/null -w '%{http_code}' --path-as-is "${url%/}$path")
  echo "GET $path: $code"
  [[ $code == 404 ]] || fail "GET $path answered $code"
done

node "$here/../web/tests/replay.mjs" "$url" "$work/run"
