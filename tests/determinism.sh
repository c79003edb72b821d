#!/usr/bin/env bash
# Determinism of `hydrolink run`: the same world run twice gives byte-identical output, and
# the result does not depend on the number of threads.
#
#   determinism.sh HYDROLINK WORLD [UNTIL]
#
# Runs WORLD twice with --threads 2 and once with --threads 1, each into its own temporary
# directory, and compares frames.csv, bodies.csv (when there are moving models), the .vtk.series
# files and every file under fluid/ and bodies/ byte for byte (cmp).
# summary.json is not compared: it holds wall-clock times.
set -euo pipefail

if (($# < 2)); then
  echo "usage: $0 HYDROLINK WORLD [UNTIL]" >&2
  exit 64
fi
hydrolink=$1
world=$2
until=${3:-0.05}

work=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-determinism.XXXXXX")
keep=0
cleanup() { if ((keep)); then echo "outputs kept in $work" >&2; else rm -rf "$work"; fi; }
trap cleanup EXIT

run() {  # run NAME THREADS
  local out="$work/$1"
  echo "run $1: $hydrolink run $world --threads $2 --quiet --until $until --out $out"
  local rc=0
  "$hydrolink" run "$world" --threads "$2" --quiet --until "$until" --out "$out" || rc=$?
  if ((rc != 0)); then
    echo "FAIL: run $1 exited with code $rc" >&2
    keep=1
    exit 1
  fi
}

# Lists the compared files of run $1, relative to its directory.
outputs() {
  (cd "$work/$1" && {
    echo frames.csv
    for f in bodies.csv fluid.vtk.series bodies.vtk.series; do if [[ -f $f ]]; then echo $f; fi; done
    find fluid bodies -type f | LC_ALL=C sort
  })
}

failures=0
compare() {  # compare A B WHAT
  local a=$1 b=$2 what=$3
  if ! diff <(outputs "$a") <(outputs "$b") >/dev/null; then
    echo "FAIL ($what): runs '$a' and '$b' wrote different sets of files:" >&2
    diff <(outputs "$a") <(outputs "$b") >&2 || true
    failures=$((failures + 1))
    return
  fi
  local n=0 differ=0 f
  while IFS= read -r f; do
    n=$((n + 1))
    if ! cmp "$work/$a/$f" "$work/$b/$f" >&2; then differ=$((differ + 1)); fi
  done < <(outputs "$a")
  if ((n < 2)); then
    echo "FAIL ($what): only $n output file(s); expected frames.csv and fluid frames" >&2
    failures=$((failures + 1))
  elif ((differ > 0)); then
    echo "FAIL ($what): $differ of $n files differ between runs '$a' and '$b'" >&2
    failures=$((failures + 1))
  else
    echo "ok ($what): $n files identical between runs '$a' and '$b'"
  fi
}

run threads2_a 2
run threads2_b 2
compare threads2_a threads2_b "repeatability, --threads 2"
run threads1 1
compare threads2_a threads1 "thread-count independence, --threads 1 vs 2"

if ((failures > 0)); then
  keep=1
  exit 1
fi
echo "determinism: all outputs identical"
