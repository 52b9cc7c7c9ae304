#!/usr/bin/env bash
# Re-renders the sample photos of held-out (val-split) cars from the fetched assets, exactly as
# the bundled prior's dataset rendered them (scripts/train-bundled-prior.sh: `meshinv dataset
# render ... --views 100 --size 256 --seed 1`; an item depends only on the seed, the asset and the
# view index, so rendering the first views of two assets gives the same pictures).
# Usage: samples/photos/regenerate.sh [MESHINV] [ASSETS_DIR]   (after scripts/fetch-assets.sh)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
meshinv=${1:-"$repo/build/tools/meshinv"}
assets=${2:-"$repo/data/assets"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
{ head -1 "$repo/samples/datasets/cars.csv"
  grep -E '^(assimp-jeep1|torcs-car4-trb1),' "$repo/samples/datasets/cars.csv"; } > "$work/table.csv"
"$meshinv" dataset render "$assets" -o "$work/cars" --views 8 --size 256 --seed 1 \
  --table "$work/table.csv" --quiet
for id in assimp-jeep1_0003 assimp-jeep1_0007 torcs-car4-trb1_0006; do
  cp "$work/cars/photos/$id.png" "$repo/samples/photos/$id.png"
  cp "$work/cars/masks/$id.png" "$repo/samples/photos/${id}_mask.png"
  cp "$work/cars/cameras/$id.json" "$repo/samples/photos/${id}_camera.json"
done
echo "wrote $repo/samples/photos/"
