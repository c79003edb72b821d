#!/usr/bin/env bash
# A full disk while a run writes its output: the run stops with exit code 4, a message naming
# the file and the reason, and no partial file (no *.tmp left, every CSV row whole, every
# .series file valid JSON naming files that exist). The output goes to a small tmpfs mounted in
# a private mount namespace (unshare, no root needed), filled at several sizes so that the disk
# runs out in different files.
#
#   full_disk.sh HYDROLINK WORLD
#
# Exits 77 (skipped) where unprivileged user namespaces are not allowed.
set -euo pipefail

hydrolink=$1 world=$2
if ! unshare --user --map-root-user --mount true 2>/dev/null; then
  echo "skipped: unshare --user --mount is not allowed here"
  exit 77
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-full-disk.XXXXXX")
trap 'rm -rf "$work"' EXIT

failures=0
fail() { echo "FAIL ($size): $*"; failures=$((failures + 1)); }
for size in 64k 300k 1m 2500k; do
  code=0
  mkdir "$work/disk_$size"
  unshare --user --map-root-user --mount bash -c '
    mount -t tmpfs -o size="$1" hydrolink-full "$2" || exit 90
    "$3" run "$4" --quiet --until 1 --out "$2/out" 2>"$2.stderr"
    code=$?
    cp -r "$2/out" "$2.out" 2>/dev/null
    exit $code' _ "$size" "$work/disk_$size" "$hydrolink" "$world" || code=$?
  out=$work/disk_$size.out stderr=$work/disk_$size.stderr
  echo "--- tmpfs of $size: exit code $code; $(cat "$stderr")"
  ((code == 4)) || fail "exit code $code, expected 4"
  grep -q "cannot write the output: .*: No space left on device" "$stderr" ||
    fail "the message does not name the file and the reason"
  [[ -d $out ]] || { fail "no output directory"; continue; }
  echo "    left: $(find "$out" -type f | wc -l) files, frames.csv $(wc -l <"$out/frames.csv" 2>/dev/null || echo -) lines"
  if find "$out" -name '*.tmp' | grep -q .; then fail "partial files: $(find "$out" -name '*.tmp')"; fi
  for csv in "$out"/*.csv; do
    [[ -f $csv ]] || continue
    fields=$(head -1 "$csv" | tr -cd , | wc -c)
    if [[ -s $csv && $(tail -c1 "$csv" | od -An -c | tr -d ' ') != '\n' ]]; then
      fail "$(basename "$csv") ends inside a row"
    fi
    if awk -F, -v n=$((fields + 1)) 'NF != n { bad = 1 } END { exit !bad }' "$csv"; then
      fail "$(basename "$csv") has a row with another number of fields than its header"
    fi
  done
  for series in "$out"/*.series; do
    [[ -f $series ]] || continue
    /usr/bin/python3 - "$series" <<'PY' || fail "$(basename "$series") is not whole"
import json, os, sys
path = sys.argv[1]
files = json.load(open(path))["files"]
missing = [f["name"] for f in files if not os.path.isfile(os.path.join(os.path.dirname(path), f["name"]))]
sys.exit(1 if missing else 0)
PY
  done
done
((failures == 0)) && echo "all sizes: exit code 4, whole files only"
exit $((failures > 0))
