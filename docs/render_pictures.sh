#!/usr/bin/env bash
# Makes the pictures in docs/pictures/: each example world run to a moment worth seeing, its
# last frame drawn by `hydrolink render` from the default camera, 960 x 540; and the amphibot's
# also with the camera following its middle module (amphibot_forward_follow.png); the beach's
# as a sequence of six moments across the crossing, tiled 3 x 2 (amphibot_beach_sequence.png).
#
#   docs/render_pictures.sh [BUILD_DIR] [WORLD...]     (default: build, every world below)
#
# Runs take from seconds (dam_break) to minutes (printing) on 2 cores.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
shift || true

# world:simulated seconds
moments=(dam_break_box:0.8 dam_break:0.6 floating_box:1.5 viscous_dam_break:1.5
         amphibot_forward:3 amphibot_turn:4 amphibot_reverse:3 honey_pour:1.5 pour_cup:2
         printing:5 droplets:0.8 amphibot_beach:11 soft_cube:1
         elastic_gate:0.12 soft_grasp:0.9)
if (($# > 0)); then
  chosen=()
  for world in "$@"; do
    for m in "${moments[@]}"; do [[ ${m%%:*} == "$world" ]] && chosen+=("$m"); done
  done
  moments=("${chosen[@]}")
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-pictures.XXXXXX")
trap 'rm -rf "$work"' EXIT
for m in "${moments[@]}"; do
  world=${m%%:*} until=${m##*:}
  "$build/hydrolink" run "worlds/$world.sdf" --until "$until" --out "$work/$world" --quiet
  last=$(tail -1 "$work/$world/frames.csv" | cut -d, -f1)
  time=$(tail -1 "$work/$world/frames.csv" | cut -d, -f2)
  "$build/hydrolink" render "$work/$world" --first "$last" --width 960 --height 540 \
    --png "$work/$world/png" --quiet
  cp "$work/$world/png/frame_$(printf %06d "$last").png" "docs/pictures/$world.png"
  echo "docs/pictures/$world.png: t = $time s"
  if [[ $world == amphibot_forward ]]; then
    "$build/hydrolink" render "$work/$world" --first "$last" --width 960 --height 540 \
      --follow amphibot::body_3 --png "$work/$world/follow" --quiet
    cp "$work/$world/follow/frame_$(printf %06d "$last").png" "docs/pictures/${world}_follow.png"
    echo "docs/pictures/${world}_follow.png: t = $time s"
  fi
  if [[ $world == amphibot_beach ]]; then
    # t = 2, 3.6, 4.4, 5.5, 7.5, 11 s at 20 frames/s, from the side of the ramp.
    inputs=()
    for frame in 40 72 88 110 150 220; do
      "$build/hydrolink" render "$work/$world" --first $frame --last $frame --width 640 \
        --height 360 --camera -0.35 -2.2 1.5 -0.25 0 0 --fov 45 --range 0 0.3 \
        --png "$work/$world/seq" --quiet
      inputs+=(-i "$work/$world/seq/frame_$(printf %06d $frame).png")
    done
    ffmpeg -loglevel error -y "${inputs[@]}" -filter_complex \
      "[0][1][2]hstack=3[top];[3][4][5]hstack=3[bottom];[top][bottom]vstack" \
      "docs/pictures/${world}_sequence.png"
    echo "docs/pictures/${world}_sequence.png"
  fi
done
