#!/usr/bin/env bash
# `hydrolink run --view` on a small world:
#  1. the live page in headless Chromium (web/tests/live.mjs) and a second WebSocket client watch
#     at once; a client sending a garbage frame is closed while the others go on; paths outside
#     the page's own answer 404; a second run asking for the same port exits with 2;
#  2. the run's frames are byte-identical to those of a run without viewer (pause included);
#  3. a client that never reads does not slow the run (simulated time per wall second within
#     10 % of a run without viewer, best of three pairs on a shared machine) and is skipped
#     frames instead.
#
#   live_view.sh HYDROLINK WORLD
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/viewer_common.sh"
client="/usr/bin/python3 $here/live_client.py"

# start_live NAME UNTIL: a live run in the background ($server); sets $port.
start_live() {
  serve "$work/$1.log" "$hydrolink" run "$world" --view 0 --until "$2" --threads 1 --quiet \
    --out "$work/$1"
}

# 1. Watchers.
start_live live 60
echo "live at http://127.0.0.1:$port/"
$client frames 127.0.0.1 "$port" 40 >"$work/frames.txt" &
watcher=$!
expect_404 /api/live /../../etc/passwd /%2e%2e/%2e%2e/etc/passwd /web/viewer.js
$client garbage 127.0.0.1 "$port" || fail "a garbage WebSocket frame did not close its connection"
code=0
"$hydrolink" run "$world" --view "$port" --until 0.01 --quiet --out "$work/taken" 2>"$work/taken.log" || code=$?
echo "a second run on the same port: exit $code, $(cat "$work/taken.log")"
((code == 2)) && grep -q -- "--view $port" "$work/taken.log" || fail "a taken port did not give exit 2 naming --view"
particles=$(awk -F, 'NR == 2 { print $6 }' "$work/live/frames.csv")
(cd "$here/../web" && node tests/live.mjs "http://127.0.0.1:$port/" "$particles")
wait "$watcher" || fail "the second client lost its connection"
echo "the second client got $(wc -l <"$work/frames.txt") frames, t = $(head -1 "$work/frames.txt" | cut -d' ' -f1) to $(tail -1 "$work/frames.txt" | cut -d' ' -f1) s"
sort -g -c -k1,1 "$work/frames.txt" || fail "the second client's frames go back in time"
kill -INT "$server"
code=0
wait "$server" || code=$?
server=
((code == 130)) || fail "the live run ended with $code, expected 130 (SIGINT): $(cat "$work/live.log")"

# 2. The same frames without a viewer, up to the live run's last one.
last=$(tail -1 "$work/live/frames.csv" | cut -d, -f2)
"$hydrolink" run "$world" --until "$last" --threads 1 --quiet --out "$work/plain"
for dir in fluid bodies; do
  diff -rq "$work/live/$dir" "$work/plain/$dir" || fail "$dir frames differ without a viewer"
done
compared=$(find "$work/live/fluid" "$work/live/bodies" -name '*.vtk' | wc -l)
((compared > 10)) || fail "only $compared frames to compare"
echo "$compared frame files to t = $last s byte-identical with and without viewers"

# 3. A client that never reads. The run's own clocks (summary.json: stepping, and output with
# the snapshots handed to the viewer) leave out the start and the server's shutdown.
sim_rate() {
  /usr/bin/python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))
print(s["sim_time_s"] / (s["wall_time_s"] + s["output_time_s"]))' "$1/summary.json"
}
# Runs of about 5 s: as long in simulated time as the live run's speed makes that (a sanitizer
# build is 30 times slower), 0.2 to 4 s.
until=$(/usr/bin/python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))
print(round(min(4.0, max(0.2, 5 * s["real_time_factor"])), 2))' "$work/live/summary.json")
within=0
for attempt in 1 2 3; do
  "$hydrolink" run "$world" --until "$until" --threads 1 --quiet --out "$work/base"
  start_live stalled "$until"
  $client stall 127.0.0.1 "$port" 600 >"$work/stalled.txt" &
  staller=$!
  wait "$server"
  server=
  kill -USR1 "$staller" 2>/dev/null || true  # it may have given up already (its own deadline)
  wait "$staller" || fail "the stalled client: $(cat "$work/stalled.txt")"
  plain=$(sim_rate "$work/base") live=$(sim_rate "$work/stalled")
  got=$(tail -1 "$work/stalled.txt")
  offered=$(/usr/bin/python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))
print(int(30 * (s["wall_time_s"] + s["output_time_s"])))' "$work/stalled/summary.json")
  echo "attempt $attempt, to t = $until s: $plain simulated s per wall s without viewer, $live with a client that never reads; it got $got of about $offered frames"
  ((got < offered / 2)) || fail "the stalled client got $got frames: it was not stalled"
  if awk -v a="$plain" -v b="$live" 'BEGIN { exit !(b >= a / 1.1) }'; then within=1; break; fi
done
((within)) || fail "a stalled client slowed the run by more than 10 % in three attempts"
echo PASS
