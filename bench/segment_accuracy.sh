#!/usr/bin/env bash
# Segmentation accuracy on a rendered dataset (meshinv dataset render, docs/datasets.md): of the
# items whose background is a real photo (not a plain colour: the background's pixels vary), COUNT
# spread evenly over the manifest, each segmented by `meshinv segment` and compared with its exact
# mask. Prints per-item IoU and warnings, then the mean, median and minimum IoU.
#
# Usage: bench/segment_accuracy.sh MESHINV MANIFEST.csv [COUNT] [MODEL]   (COUNT default 30)
# Needs oiiotool (openimageio-tools) and python3 with numpy.
set -euo pipefail

meshinv=$1
manifest=$2
count=${3:-30}
model=${4:-}
root=$(cd "$(dirname "$manifest")" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
options=()
[ -n "$model" ] && options=(--model "$model")

# PNM reading shared by the steps below: the pixels are the file's last width·height·channels bytes.
cat > "$scratch/pnm.py" <<'PY'
import numpy as np
def pnm(path):
    data = open(path, "rb").read()
    parts = data[:32].split()  # P5 or P6, width, height, 255
    w, h = int(parts[1]), int(parts[2])
    channels = 3 if parts[0] == b"P6" else 1
    return np.frombuffer(data[-w * h * channels:], np.uint8).reshape(h, w, channels)
PY
to_pnm() { oiiotool "$1" --ch "$2" -d uint8 -o "$3"; }

/usr/bin/python3 - "$manifest" > "$scratch/items.txt" <<'PY'
import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    if row.get("status", "ok") == "ok":
        print(row["id"], row["photo"], row["mask"])
PY
# Pass 1: the photo-background items (background standard deviation over a plain colour's noise).
: > "$scratch/photo_items.txt"
while read -r id photo mask; do
  to_pnm "$root/$photo" 0,1,2 "$scratch/photo.ppm"
  to_pnm "$root/$mask" 0 "$scratch/exact.pgm"
  if PYTHONPATH=$scratch /usr/bin/python3 -c "
import sys
from pnm import pnm
photo, exact = pnm('$scratch/photo.ppm'), pnm('$scratch/exact.pgm')[..., 0] > 127
sys.exit(0 if photo[~exact].std(axis=0).mean() > 10 else 1)"; then
    echo "$id $photo $mask" >> "$scratch/photo_items.txt"
  fi
done < "$scratch/items.txt"
/usr/bin/python3 - "$scratch/photo_items.txt" "$count" > "$scratch/chosen.txt" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
count = min(int(sys.argv[2]), len(lines))
print("\n".join(lines[round(i * len(lines) / count)] for i in range(count)))
PY
echo "$(wc -l < "$scratch/photo_items.txt") of $(wc -l < "$scratch/items.txt") items have a photo background; segmenting $(wc -l < "$scratch/chosen.txt")"

# Pass 2: segment and compare.
: > "$scratch/results.txt"
while read -r id photo mask; do
  if ! "$meshinv" segment "${options[@]}" "$root/$photo" -o "$scratch/ours.png" > /dev/null 2> "$scratch/err.txt"; then
    echo "$id: refused: $(cat "$scratch/err.txt")"
    echo "$id 0" >> "$scratch/results.txt"
    continue
  fi
  to_pnm "$scratch/ours.png" 0 "$scratch/ours.pgm"
  to_pnm "$root/$mask" 0 "$scratch/exact.pgm"
  iou=$(PYTHONPATH=$scratch /usr/bin/python3 -c "
from pnm import pnm
ours, exact = pnm('$scratch/ours.pgm') > 127, pnm('$scratch/exact.pgm') > 127
print(f'{(ours & exact).sum() / max(1, (ours | exact).sum()):.4f}')")
  echo "$id: IoU $iou $(sed 's/^warning: /[warning: /; s/$/]/' "$scratch/err.txt" | tr '\n' ' ')"
  echo "$id $iou" >> "$scratch/results.txt"
done < "$scratch/chosen.txt"
/usr/bin/python3 - "$scratch/results.txt" <<'PY'
import sys
import numpy as np
values = np.array([float(line.split()[1]) for line in open(sys.argv[1])])
print(f"{len(values)} photo-background items: mean IoU {values.mean():.4f}, median "
      f"{np.median(values):.4f}, min {values.min():.4f}, {np.sum(values >= 0.95)} at 0.95 or more")
PY
