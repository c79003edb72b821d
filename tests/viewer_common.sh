# What tests/view.sh and tests/live_view.sh share; sourced with their arguments (HYDROLINK
# WORLD). Sets hydrolink, world, here (tests/) and work (a temporary directory, removed at
# exit with the server still running, if any); defines fail, serve and expect_404.

if (($# != 2)); then
  echo "usage: $0 HYDROLINK WORLD" >&2
  exit 64
fi
hydrolink=$1 world=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

work=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-$(basename "$0" .sh).XXXXXX")
server=
cleanup() {
  [[ -n $server ]] && kill "$server" 2>/dev/null && wait "$server" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# serve LOG COMMAND...: COMMAND in the background ($server), its output into LOG; waits up to
# 10 s for the address it prints: $url (http://HOST:PORT/) and $port.
serve() {
  local log=$1
  shift
  "$@" >"$log" 2>&1 &
  server=$!
  url=
  for _ in $(seq 100); do
    url=$(grep -o 'http://[^ /]*/' "$log" || true)
    [[ -n $url ]] && break
    sleep 0.1
  done
  [[ -n $url ]] || fail "no address printed: $(cat "$log")"
  port=${url##*:}
  port=${port%/}
}

# expect_404 PATH...: the server answers each path (sent as it is, ../ included) with 404.
expect_404() {
  local path code
  for path; do
    code=$(curl -s -o /dev/null -w '%{http_code}' --path-as-is "${url%/}$path")
    echo "GET $path: $code"
    [[ $code == 404 ]] || fail "GET $path answered $code"
  done
}
