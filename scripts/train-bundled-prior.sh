#!/usr/bin/env bash
# The bundled prior (issue 8): car dataset → pseudo-GT → small-configuration GAN, every step
# resumable (finished pictures, pseudo-GT assets and the training checkpoint are kept), so the
# script can be stopped and run again until training reaches its iteration count.
# The pseudo-GT meshes are fitted per asset, jointly to all its pictures (docs/pseudogt.md,
# "Per-asset shapes"): per-view fits gave lumpy shapes that differ from view to view.
# Usage: scripts/train-bundled-prior.sh [WORK]   (default data/prior; needs scripts/fetch-assets.sh
# and a build in build/). Run it with `nice` on a shared machine.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
meshinv="$repo/build/tools/meshinv"
assets="$repo/data/assets"
if [ $# -ge 1 ]; then
  work=$1  # as given: the reports record it so
else
  # From the repository, with paths relative to it: the reports name the folders they read that
  # way (samples/models/cars_small.training_report.json ships one), never this machine's layout.
  cd "$repo"
  work=data/prior assets=data/assets
fi
export OMP_WAIT_POLICY=passive
mkdir -p "$work"
"$meshinv" dataset render "$assets" -o "$work/cars" --views 100 --size 256 --seed 1 --quiet
pseudogt=pgt-asset
"$meshinv" pseudogt "$work/cars/manifest.csv" -o "$work/$pseudogt" --resolution 128 --split train \
  --template-rings 31 --shape-fit per-asset --shape-metrics --quiet
# A checkpoint is only continued on the pseudo-GT set it was trained on.
training="$work/cars_small.safetensors.training"
resume=()
if [ -f "$training/checkpoint.safetensors" ]; then
  if [ "$(cat "$training/pseudogt-set" 2>/dev/null)" != "$pseudogt" ]; then
    echo "train-bundled-prior: $training was trained on another pseudo-GT set than" \
      "$work/$pseudogt: move it away to start training on this one" >&2
    exit 1
  fi
  resume=(--resume)
fi
mkdir -p "$training"
echo "$pseudogt" > "$training/pseudogt-set"
"$meshinv" train --pseudogt "$work/$pseudogt" --config small --rings 31 --seed 1 \
  --checkpoint-every 250 --quiet "${resume[@]}" -o "$work/cars_small.safetensors"
