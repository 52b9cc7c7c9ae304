#!/usr/bin/env bash
# Segmentation accuracy on a rendered dataset (meshinv dataset render, docs/datasets.md): of the
# items whose background is a real photo (all of them when the dataset's report.json says
# `backgrounds: photos`; otherwise those whose background pixels vary more than a plain colour's
# noise), COUNT spread evenly over the manifest, each segmented by `meshinv segment` and compared with its exact
# mask. Prints per-item IoU and warnings, then the mean, median and minimum IoU, and the same for
# two other choices of the object among the thresholded probability map's 8-connected pieces (the
# product keeps the largest): the piece nearest the photo's centre, and the nearest of the large
# pieces (at least a quarter of the largest's size, kSecondPieceWarningRatio).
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
# The IoU against the exact mask of the product's mask and of the other two choices of the object.
cat > "$scratch/choices.py" <<'PY'
import sys
from collections import deque
import numpy as np
from pnm import pnm

def pieces(foreground):
    h, w = foreground.shape
    labels = np.full((h, w), -1, np.int32)
    sizes = []
    for start in zip(*np.nonzero(foreground)):
        if labels[start] >= 0:
            continue
        labels[start] = len(sizes)
        queue, size = deque([start]), 0
        while queue:
            y, x = queue.popleft()
            size += 1
            for ny in (y - 1, y, y + 1):
                for nx in (x - 1, x, x + 1):
                    if 0 <= ny < h and 0 <= nx < w and foreground[ny, nx] and labels[ny, nx] < 0:
                        labels[ny, nx] = len(sizes)
                        queue.append((ny, nx))
        sizes.append(size)
    return labels, np.array(sizes)

def iou(a, b):
    return (a & b).sum() / max(1, (a | b).sum())

ours, soft, exact = (pnm(path)[..., 0] > 127 for path in sys.argv[1:4])
labels, sizes = pieces(soft)
h, w = soft.shape
ys, xs = np.nonzero(labels >= 0)
distance = np.full(len(sizes), np.inf)
np.minimum.at(distance, labels[ys, xs], np.hypot(ys - (h - 1) / 2, xs - (w - 1) / 2))
nearest = int(np.argmin(distance)) if len(sizes) else -1
large = np.nonzero(sizes >= 0.25 * sizes.max())[0] if len(sizes) else []
nearest_large = int(large[np.argmin(distance[large])]) if len(large) else -1
print(f"{iou(ours, exact):.4f} {iou(labels == nearest, exact):.4f} "
      f"{iou(labels == nearest_large, exact):.4f} {len(sizes)}")
PY

/usr/bin/python3 - "$manifest" > "$scratch/items.txt" <<'PY'
import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    if row.get("status", "ok") == "ok":
        print(row["id"], row["photo"], row["mask"])
PY
# Pass 1: the photo-background items (background standard deviation over a plain colour's noise).
: > "$scratch/photo_items.txt"
if /usr/bin/python3 -c "
import json, sys
sys.exit(0 if json.load(open('$root/report.json'))['options']['backgrounds'] == 'photos' else 1)" \
    2> /dev/null; then
  cp "$scratch/items.txt" "$scratch/photo_items.txt"
fi
[ -s "$scratch/photo_items.txt" ] || while read -r id photo mask; do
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
  if ! "$meshinv" segment "${options[@]}" "$root/$photo" -o "$scratch/ours.png" \
      --soft "$scratch/soft.png" > /dev/null 2> "$scratch/err.txt"; then
    echo "$id: refused: $(cat "$scratch/err.txt")"
    echo "$id 0 0 0 0" >> "$scratch/results.txt"
    continue
  fi
  to_pnm "$scratch/ours.png" 0 "$scratch/ours.pgm"
  to_pnm "$scratch/soft.png" 0 "$scratch/soft.pgm"
  to_pnm "$root/$mask" 0 "$scratch/exact.pgm"
  read -r iou nearest nearest_large count < <(PYTHONPATH=$scratch /usr/bin/python3 \
    "$scratch/choices.py" "$scratch/ours.pgm" "$scratch/soft.pgm" "$scratch/exact.pgm")
  echo "$id: IoU $iou (nearest the centre $nearest, nearest large $nearest_large; $count pieces)" \
    "$(sed 's/^warning: /[warning: /; s/$/]/' "$scratch/err.txt" | tr '\n' ' ')"
  echo "$id $iou $nearest $nearest_large $count" >> "$scratch/results.txt"
done < "$scratch/chosen.txt"
/usr/bin/python3 - "$scratch/results.txt" <<'PY'
import sys
import numpy as np
table = np.array([[float(v) for v in line.split()[1:4]] for line in open(sys.argv[1])])
for name, values in zip(("largest piece (ours)", "nearest the centre", "nearest large piece"),
                        table.T):
    print(f"{name}: {len(values)} photo-background items: mean IoU {values.mean():.4f}, median "
          f"{np.median(values):.4f}, min {values.min():.4f}, {np.sum(values >= 0.95)} at 0.95 or more")
PY
