#!/usr/bin/env bash
# The no-prior baseline (meshinv reconstruct --no-prior, default settings) on pictures of a
# dataset (`meshinv dataset render` layout): one row per picture with the mask IoU against the
# input mask, the camera source, the output mesh's self-intersections and the time; with
# --sheet, a contact sheet (photo | overlay | turntable) of the pictures.
# Usage: bench/no_prior_val.sh MESHINV DATASET_DIR OUT [--estimate] [--sheet SHEET.png] ID...
#   --estimate: the camera estimated from the mask instead of the dataset's (given) camera.
set -euo pipefail
meshinv=$1 dataset=$2 out=$3
shift 3
estimate=0 sheet=""
while [ $# -gt 0 ]; do
  case $1 in
    --estimate) estimate=1; shift ;;
    --sheet) sheet=$2; shift 2 ;;
    *) break ;;
  esac
done
mkdir -p "$out"
echo "| picture | camera | mask IoU | self-intersecting face pairs | seconds |"
echo "|---|---|---|---|---|"
rows=()
for id in "$@"; do
  camera=(--photo-camera "$dataset/cameras/$id.json")
  [ "$estimate" = 1 ] && camera=()
  "$meshinv" reconstruct "$dataset/photos/$id.png" --mask "$dataset/masks/$id.png" "${camera[@]}" \
    --no-prior --quiet -o "$out/$id" 2> "$out/$id.log"
  /usr/bin/python3 - "$out/$id/report.json" "$id" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
source = 'estimated' if r['camera_estimate'] else 'given'
pairs = r['mesh_checks']['output'].get('self_intersections', 0)
print(f"| {sys.argv[2]} | {source} | {r['mask_iou']:.3f} | {pairs} | {r['timings_seconds']['total']:.1f} |")
PY
  if [ -n "$sheet" ]; then
    oiiotool "$dataset/photos/$id.png" --resize 128x128 "$out/$id/overlay.png" --resize 128x128 \
      "$out/$id/turntable.png" --resize 0x128 --mosaic 3x1 -o "$out/$id/row.png"
    rows+=("$out/$id/row.png")
  fi
done
if [ -n "$sheet" ]; then oiiotool "${rows[@]}" --mosaic "1x${#rows[@]}" -o "$sheet"; fi
