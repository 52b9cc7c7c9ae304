#!/usr/bin/env bash
# The segmentation study's composites: the val cars rendered (meshinv dataset render, real textured
# assets) over the background regions of bench/segment_background_regions.txt, then
# bench/segment_accuracy.sh on COUNT of them. The dataset is kept in OUT (OUT/backgrounds holds the
# cut regions), so that `meshinv evaluate OUT/dataset/manifest.csv --mask auto` can follow.
#
# Usage: bench/segment_composites.sh MESHINV ASSETS_DIR OUT [COUNT] [MODEL]   (COUNT default 30)
# Needs oiiotool (openimageio-tools) and python3 with numpy.
set -euo pipefail

meshinv=$1
assets=$2
out=$3
count=${4:-30}
model=${5:-}
regions=$(dirname "$0")/segment_background_regions.txt
mkdir -p "$out/backgrounds"
index=0
grep -v '^#' "$regions" | while read -r photo x y width height what; do
  index=$((index + 1))
  source=$assets/backgrounds/$photo
  channels=0,1,2
  oiiotool --info -v "$source" | grep -q 'channel list: Y$' && channels=0,0,0
  oiiotool "$source" --cut "${width}x${height}+${x}+${y}" --ch "$channels" -d uint8 \
    -o "$out/backgrounds/$(printf %02d "$index").png"
  echo "region $index: $photo ${width}x${height}+${x}+${y} ($what)"
done
"$meshinv" dataset render "$assets" --views 10 --size 256 --seed 2 --split val \
  --backgrounds photos --photos "$out/backgrounds" -o "$out/dataset" --quiet
"$(dirname "$0")/segment_accuracy.sh" "$meshinv" "$out/dataset/manifest.csv" "$count" $model
