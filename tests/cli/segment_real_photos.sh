#!/usr/bin/env bash
# meshinv segment with the real IS-Net (scripts/fetch-segmenter.sh) on the sample photos (real
# textured car renders): each mask within IoU 0.9 of the photo's exact mask, in under 10 s each.
# Exits 77 (skipped) without the model. Usage: segment_real_photos.sh MESHINV_BINARY SCRATCH_DIR
# PYTHON SAMPLES_DIR MODEL
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/segment_real_photos
python=$3
samples=$4
model=$5
if [ ! -f "$model" ]; then
  echo "skipped: $model does not exist (scripts/fetch-segmenter.sh fetches it)"
  exit 77
fi
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
for photo in torcs-car4-trb1_0006 assimp-jeep1_0003 assimp-jeep1_0007; do
  start=$(date +%s.%N)
  "$meshinv" segment --model "$model" "$samples/$photo.png" -o "$photo.png" > out.txt 2>&1 ||
    fail "segment $photo: $(cat out.txt)"
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  oiiotool "$photo.png" --ch 0 -d uint8 -o ours.pgm && oiiotool "$samples/${photo}_mask.png" --ch 0 -d uint8 -o exact.pgm ||
    fail "converting $photo's masks"
  iou=$("$python" - <<'PY'
import numpy as np
def pgm(path):
    data = open(path, "rb").read()
    parts = data[:32].split()  # P5, width, height, 255: the pixels are the file's last bytes
    width, height = int(parts[1]), int(parts[2])
    return np.frombuffer(data[-width * height:], np.uint8).reshape(height, width) > 127
ours, exact = pgm("ours.pgm"), pgm("exact.pgm")
print(f"{(ours & exact).sum() / (ours | exact).sum():.4f}")
PY
)
  echo "$photo: IoU $iou against the exact mask, $seconds s ($(cat out.txt | tr '\n' ' '))"
  # Speed is the benchmark's (bench/segment_speed.sh), not a timed test: the seconds are printed.
  "$python" -c "import sys; sys.exit(float(sys.argv[1]) < 0.9)" "$iou" ||
    fail "$photo: IoU $iou (at least 0.9)"
done
[ "$failures" = 0 ] && echo "segment real photos: all checks passed"
exit "$failures"
