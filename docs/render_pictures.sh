#!/usr/bin/env bash
# Makes the pictures in docs/pictures/: each example world run to a moment worth seeing, its
# last frame drawn by `hydrolink render` from the default camera, 960 x 540; and the amphibot's
# also with the camera following its middle module (amphibot_forward_follow.png).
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
         printing:5 droplets:0.8)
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
done
