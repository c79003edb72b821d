#!/usr/bin/env bash
# `hydrolink render` through the command line: a short run drawn into an MP4 has one video frame
# per output frame at the asked size (ffprobe), --png writes one PNG per chosen frame, the same
# bytes for 1 and 2 threads, and bad requests exit with 2 and say what is wrong.
#
#   render.sh HYDROLINK WORLD
set -euo pipefail

if (($# != 2)); then
  echo "usage: $0 HYDROLINK WORLD" >&2
  exit 64
fi
hydrolink=$1 world=$2

work=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-render.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$hydrolink" run "$world" --quiet --until 0.05 --out "$work/run"
frames=$(($(wc -l <"$work/run/frames.csv") - 1))

"$hydrolink" render "$work/run" --out "$work/video.mp4" --width 320 --height 240 --quiet
probe=$(ffprobe -v error -count_frames -select_streams v:0 \
  -show_entries stream=nb_read_frames,width,height -of csv=p=0 "$work/video.mp4")
echo "frames.csv: $frames frames; video (width,height,frames): $probe"
[[ $probe == "320,240,$frames" ]] || fail "expected 320,240,$frames"
[[ ! -e $work/video.mp4.tmp ]] || fail "the temporary video was left behind"

"$hydrolink" render "$work/run" --png "$work/png" --width 64 --height 48 --every 2 --quiet
pngs=$(find "$work/png" -name 'frame_*.png' | wc -l)
echo "--every 2: $pngs PNG files"
((pngs == (frames + 1) / 2)) || fail "expected $(((frames + 1) / 2)) PNG files"
[[ -f $work/png/frame_000002.png ]] || fail "no frame_000002.png"

# The same pictures whatever the number of threads drawing them.
for threads in 1 2; do
  OMP_NUM_THREADS=$threads "$hydrolink" render "$work/run" --png "$work/threads$threads" \
    --width 64 --height 48 --quiet
done
diff -r "$work/threads1" "$work/threads2" >/dev/null || fail "1 and 2 threads drew different pictures"
echo "1 and 2 threads: the same $(find "$work/threads1" -name '*.png' | wc -l) PNG files"

# Bad requests: exit 2 and a message naming what is wrong.
expect_bad() {
  local pattern=$1
  shift
  local status=0
  "$hydrolink" render "$@" >"$work/out.txt" 2>&1 || status=$?
  ((status == 2)) || fail "render $*: exit $status, expected 2: $(cat "$work/out.txt")"
  grep -q -- "$pattern" "$work/out.txt" || fail "render $*: no '$pattern' in: $(cat "$work/out.txt")"
  echo "render $*: exit 2, $(head -1 "$work/out.txt")"
}
expect_bad "frames.csv: not found" "$work/nowhere" --png "$work/p"
expect_bad "choose --out" "$work/run"
expect_bad "must be a .mp4" "$work/run" --out "$work/video.avi"
expect_bad "even sizes" "$work/run" --out "$work/odd.mp4" --width 321
expect_bad "expected speed, pressure" "$work/run" --png "$work/p" --color-by colour
expect_bad "no frame between 900" "$work/run" --png "$work/p" --first 900
expect_bad "needs HI > LO" "$work/run" --png "$work/p" --range 1 0
printf 'not a vtk file\n' >"$work/run/fluid/fluid_000003.vtk"
expect_bad "fluid_000003.vtk: expected '# vtk" "$work/run" --png "$work/p"
echo "PASS"
