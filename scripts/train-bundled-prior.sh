#!/usr/bin/env bash
# The bundled prior (issue 8): car dataset → pseudo-GT → small-configuration GAN, every step
# resumable (finished pictures, pseudo-GT items and the training checkpoint are kept), so the
# script can be stopped and run again until training reaches its iteration count.
# Usage: scripts/train-bundled-prior.sh [WORK]   (default data/prior; needs scripts/fetch-assets.sh
# and a build in build/). Run it with `nice` on a shared machine.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=${1:-"$repo/data/prior"}
meshinv="$repo/build/tools/meshinv"
export OMP_WAIT_POLICY=passive
mkdir -p "$work"
"$meshinv" dataset render "$repo/data/assets" -o "$work/cars" --views 100 --size 256 --seed 1 --quiet
"$meshinv" pseudogt "$work/cars/manifest.csv" -o "$work/pgt" --resolution 128 --split train \
  --template-rings 31 --quiet
resume=()
[ -f "$work/cars_small.safetensors.training/checkpoint.safetensors" ] && resume=(--resume)
"$meshinv" train --pseudogt "$work/pgt" --config small --rings 31 --seed 1 --checkpoint-every 250 \
  --quiet "${resume[@]}" -o "$work/cars_small.safetensors"
