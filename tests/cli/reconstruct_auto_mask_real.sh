#!/usr/bin/env bash
# The README's command on its sample photo with the photo alone (the mask segmented by the real
# IS-Net, scripts/fetch-segmenter.sh) against the same command with the photo's exact mask: the
# reconstruction's mask IoU (report.json: the render's silhouette against the mask it was fitted
# to) within 0.02 of the exact mask's; both printed, with the automatic mask's IoU against the
# exact one. Exits 77 (skipped) without the model.
# Usage: reconstruct_auto_mask_real.sh MESHINV_BINARY SCRATCH_DIR PYTHON SAMPLES_DIR PRIOR SEGMENTER
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/reconstruct_auto_mask_real
python=$3
samples=$4
prior=$5
segmenter=$6
if [ ! -f "$segmenter" ]; then
  echo "skipped: $segmenter does not exist (scripts/fetch-segmenter.sh fetches it)"
  exit 77
fi
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
photo=torcs-car4-trb1_0006
"$meshinv" reconstruct "$samples/$photo.png" --model "$prior" --segmenter "$segmenter" --quiet \
  -o auto 2> err.txt || fail "reconstruct $photo without a mask: $(cat err.txt)"
"$meshinv" reconstruct "$samples/$photo.png" --mask "$samples/${photo}_mask.png" --model "$prior" \
  --quiet -o exact 2> err.txt || fail "reconstruct $photo with its mask: $(cat err.txt)"
oiiotool auto/mask.png --ch 0 -d uint8 -o auto.pgm &&
  oiiotool "$samples/${photo}_mask.png" --ch 0 -d uint8 -o exact.pgm || fail "converting the masks"
"$python" - <<'PY' || fail "the automatic mask's reconstruction is not within 0.02 IoU of the exact one's"
import json
import numpy as np
def pgm(path):
    data = open(path, "rb").read()
    parts = data[:32].split()  # P5, width, height, 255: the pixels are the file's last bytes
    width, height = int(parts[1]), int(parts[2])
    return np.frombuffer(data[-width * height:], np.uint8).reshape(height, width) > 127
auto, exact = pgm("auto.pgm"), pgm("exact.pgm")
masks = (auto & exact).sum() / (auto | exact).sum()
a, e = (json.load(open(f + "/report.json")) for f in ("auto", "exact"))
assert a["mask_source"] == "segmented" and e["mask_source"] == "given"
print(f"automatic mask: IoU {masks:.4f} against the exact mask")
print(f"reconstruction mask IoU: {a['mask_iou']:.4f} (automatic mask), {e['mask_iou']:.4f} (exact)")
print(f"input view PSNR: {a['input_view']['psnr']:.2f} dB (automatic), {e['input_view']['psnr']:.2f} dB (exact)")
assert abs(a["mask_iou"] - e["mask_iou"]) <= 0.02
PY
[ "$failures" = 0 ] && echo "reconstruct auto mask (real model): all checks passed"
exit "$failures"
