#!/usr/bin/env bash
# A run killed with SIGKILL leaves only whole files: every fluid and body frame on disk parses
# (right header, and the same size as every other frame of its kind but for the title line,
# which holds the time: particle and triangle counts do not change), every frames.csv row
# names an existing file, and the series
# files are complete JSON. Half-written data may only sit in *.tmp files.
#
#   kill_mid_write.sh HYDROLINK WORLD FRAMES_BEFORE_KILL
# The run is killed once it has listed that many frames (however slow the build, e.g. under
# sanitizers), while it writes the next ones.
set -euo pipefail

hydrolink=$1
world=$2
frames_before_kill=$3
out=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-kill.XXXXXX")
trap 'rm -rf "$out"' EXIT

"$hydrolink" run "$world" --until 100 --quiet --out "$out" &
pid=$!
for _ in $(seq 600); do  # at most 60 s
  rows=0
  if [[ -f $out/frames.csv ]]; then rows=$(($(wc -l <"$out/frames.csv") - 1)); fi
  ((rows >= frames_before_kill)) && break
  sleep 0.1
done
kill -KILL "$pid"
wait "$pid" 2>/dev/null || true

failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

check_frames() {  # check_frames DIR: headers and one common size
  local dir=$1 size="" n=0 f
  for f in "$out/$dir"/*.vtk; do
    [[ -e $f ]] || continue
    n=$((n + 1))
    [[ $(head -c 26 "$f") == "# vtk DataFile Version 3.0" ]] || fail "$f: bad header"
    local s
    s=$(($(stat -c %s "$f") - $(head -n 2 "$f" | tail -n 1 | wc -c)))
    if [[ -z $size ]]; then size=$s; elif [[ $s != "$size" ]]; then fail "$f: $s bytes, others $size"; fi
  done
  ((n >= frames_before_kill)) || fail "$dir: only $n frames before the kill"
  echo "$dir: $n frames of $size bytes besides their title"
}
check_frames fluid
check_frames bodies

rows=0
while IFS=, read -r frame time file bodies bgeo _; do
  [[ $frame == frame ]] && continue
  rows=$((rows + 1))
  for f in "$file" "$bodies" "$bgeo"; do
    [[ -z $f || -e $out/$f ]] || fail "frames.csv row $frame names missing $f"
  done
done <"$out/frames.csv"
echo "frames.csv: $rows rows, all files present"

for s in fluid.vtk.series bodies.vtk.series; do
  [[ $(tail -c 3 "$out/$s") == $']\n}' || $(tail -n 2 "$out/$s" | tr -d ' \n') == "]}" ]] ||
    fail "$s does not end its JSON"
done

if ((failures > 0)); then exit 1; fi
echo "ok: every file a killed run left is whole"
