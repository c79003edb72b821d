#!/usr/bin/env bash
# SIGINT and SIGTERM stop a run at the end of its step: exit code 130 / 143, summary.json with
# "interrupted": true, and DIR/checkpoints/interrupted.bin, which --resume continues from.
#
#   interrupt.sh HYDROLINK WORLD
set -euo pipefail

hydrolink=$1
world=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-interrupt.XXXXXX")
trap 'rm -rf "$out"' EXIT

failures=0
for signal in INT TERM; do
  dir=$out/$signal
  "$hydrolink" run "$world" --until 100 --quiet --out "$dir" &
  pid=$!
  for _ in $(seq 600); do  # at most 60 s: wait for a few frames
    [[ -f $dir/frames.csv ]] && (($(wc -l <"$dir/frames.csv") > 3)) && break
    sleep 0.1
  done
  kill -"$signal" "$pid"
  code=0
  wait "$pid" || code=$?
  expected=$([[ $signal == INT ]] && echo 130 || echo 143)
  if ((code != expected)); then
    echo "SIG$signal: exit code $code, expected $expected"; failures=$((failures + 1))
  fi
  if ! grep -q '"interrupted": true' "$dir/summary.json"; then
    echo "SIG$signal: summary.json does not say interrupted"; failures=$((failures + 1))
  fi
  if [[ ! -f $dir/checkpoints/interrupted.bin ]]; then
    echo "SIG$signal: no checkpoint"; failures=$((failures + 1))
    continue
  fi
  stopped=$(sed -n 's/.*"sim_time_s": \([0-9.e+-]*\).*/\1/p' "$dir/summary.json")
  until=$(awk -v t="$stopped" 'BEGIN { printf "%.6f", t + 0.02 }')
  if ! "$hydrolink" run "$world" --resume "$dir/checkpoints/interrupted.bin" --until "$until" \
      --quiet --out "$dir/resumed"; then
    echo "SIG$signal: --resume of the interrupt checkpoint failed"; failures=$((failures + 1))
  fi
  echo "SIG$signal: exit $code at t = $stopped s, resumed to $until s"
done
((failures == 0)) && echo "interrupt: OK"
exit "$failures"
