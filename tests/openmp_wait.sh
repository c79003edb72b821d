#!/usr/bin/env bash
# The command line runs with a short OpenMP spin (GOMP_SPINCOUNT=1000) unless the user chose a
# wait policy, and summary.json says which setting the run went with.
#
#   openmp_wait.sh HYDROLINK WORLD
set -euo pipefail

hydrolink=$1
world=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-openmp-wait.XXXXXX")
trap 'rm -rf "$out"' EXIT

failures=0
check() {  # check EXPECTED ENV...
  local expected=$1
  shift
  env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT "$@" "$hydrolink" run "$world" --until 0.01 --quiet \
    --out "$out/run"
  local got
  got=$(grep -o '"openmp_wait": "[^"]*"' "$out/run/summary.json")
  echo "$* -> $got"
  if [[ $got != "\"openmp_wait\": \"$expected\"" ]]; then
    echo "expected $expected"; failures=$((failures + 1))
  fi
}
check GOMP_SPINCOUNT=1000
check OMP_WAIT_POLICY=passive OMP_WAIT_POLICY=passive
check GOMP_SPINCOUNT=300000 GOMP_SPINCOUNT=300000
exit $((failures > 0))
