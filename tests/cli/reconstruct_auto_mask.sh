#!/usr/bin/env bash
# meshinv reconstruct without --mask (issue 20): the mask is the photo's alpha channel when it is
# not fully opaque, else segmented; a given mask wins. The segmenter is a file whose output is
# known (a 1 x 1 convolution of the red channel, then the sigmoid, as in segment_command.sh), so
# no download is needed: an opaque photo's red disc is segmented, written as mask.png and named
# in report.json; an RGBA photo's alpha is used; --batch rows without a mask are segmented too;
# a photo with no object and a missing segmenter are refused cleanly (message, no files).
# The no-prior baseline keeps the reconstructions short.
# Usage: reconstruct_auto_mask.sh MESHINV_BINARY SCRATCH_DIR PYTHON TOOLS_DIR
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/cli_checks.sh"
meshinv=$1
scratch=$2/reconstruct_auto_mask
python=$3
tools=$4
rm -rf "$scratch" && mkdir -p "$scratch/inputs" && cd "$scratch" || exit 1

"$python" "$here/red_segmenter.py" "$tools" inputs/red.safetensors \
  || fail "writing the known-output segmenter"
"$python" - <<'PY' || fail "making the inputs"
import struct, zlib
import numpy as np
def png(path, pixels):  # 8-bit RGB, RGBA or grey, no filter
    h, w = pixels.shape[:2]
    channels = 1 if pixels.ndim == 2 else pixels.shape[2]
    rows = b"".join(b"\0" + pixels[y].astype(np.uint8).tobytes() for y in range(h))
    chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    colour = {1: 0, 3: 2, 4: 6}[channels]
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, colour, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
y, x = np.mgrid[0:128, 0:128] + 0.5
disc = (x - 64) ** 2 + (y - 70) ** 2 < 30 ** 2
rgb = np.stack([disc * 255, np.full_like(disc, 100, int), np.full_like(disc, 150, int)], -1)
png("inputs/photo.png", rgb)
np.save("inputs/disc.npy", disc)
# The alpha channel marks a rectangle, not the disc: the mask's source shows in the report.
box = (x > 30) & (x < 100) & (y > 50) & (y < 90)
png("inputs/rgba.png", np.concatenate([rgb, (box * 255)[..., None]], -1))
png("inputs/opaque_rgba.png", np.concatenate([rgb, np.full((128, 128, 1), 255)], -1))
png("inputs/box_mask.png", box * 255)
png("inputs/none.png", np.stack([np.zeros_like(disc, int), np.full_like(disc, 100, int),
                                 np.full_like(disc, 150, int)], -1))
PY
run() {
  "$meshinv" reconstruct "$@" --segmenter inputs/red.safetensors --no-prior --rings 16 \
    --texture-size 32 --iterations 30,20 --quiet
}
# report_is FOLDER SOURCE: report.json's mask_source, and mask.png only for a segmented mask.
report_is() {
  "$python" - "$1" "$2" <<'PY' || fail "$1: report.json / mask.png for a $2 mask"
import json, os, sys
folder, source = sys.argv[1:]
r = json.load(open(os.path.join(folder, "report.json")))
assert r["mask_source"] == source, r["mask_source"]
assert os.path.exists(os.path.join(folder, "mask.png")) == (source == "segmented")
if source == "segmented":
    s = r["segmentation"]
    assert s["segmenter"] == "inputs/red.safetensors" and s["threshold"] == 0.5, s
    assert s["component"] == "largest 8-connected component" and s["components"] == 1, s
    assert s["warnings"] == [] and s["mask"] == "mask.png", s
    # The first photo of a run loads the model: its time is within the segmentation's, and the
    # segmentation's within the job's total.
    t = r["timings_seconds"]
    assert 0 < s["model_load_seconds"] <= s["seconds"] == t["segmentation"] < t["total"], (s, t)
    assert r["cpu_seconds"]["segmentation"] > 0, r["cpu_seconds"]
else:
    assert "segmentation" not in r and "segmentation" not in r["timings_seconds"]
PY
}

run inputs/photo.png -o seg 2> err.txt || fail "reconstruct without a mask exited $?: $(cat err.txt)"
report_is seg segmented
"$python" - <<'PY' || fail "seg/mask.png is not the photo's disc"
import numpy as np, subprocess
out = subprocess.run(["oiiotool", "seg/mask.png", "-d", "uint8", "-o", "seg/mask.pgm"], check=True)
data = open("seg/mask.pgm", "rb").read()
mask = np.frombuffer(data[-128 * 128:], np.uint8).reshape(128, 128) > 127
disc = np.load("inputs/disc.npy")
iou = (mask & disc).sum() / (mask | disc).sum()
assert iou > 0.97, iou  # the fixture sees the photo at 64², its edge blurs
PY
run inputs/opaque_rgba.png -o opaque 2> err.txt || fail "opaque RGBA exited $?: $(cat err.txt)"
report_is opaque segmented
run inputs/rgba.png -o alpha 2> err.txt || fail "RGBA photo exited $?: $(cat err.txt)"
report_is alpha alpha
run inputs/photo.png --mask inputs/box_mask.png -o given 2> err.txt || fail "given mask exited $?"
report_is given given
run inputs/rgba.png --mask inputs/box_mask.png -o given_rgba 2> err.txt || fail "given mask, RGBA"
report_is given_rgba given
# A rerun with a mask replaces the segmented run's folder: its mask.png goes with it.
run inputs/photo.png --mask inputs/box_mask.png -o seg 2> err.txt || fail "rerun with a mask"
report_is seg given

# --batch: a row with an empty mask column is segmented, one with a mask uses it.
printf 'photo,mask,class,camera\nphoto.png,,,\nphoto.png,box_mask.png,,\n' \
  > inputs/list.csv
run --batch inputs/list.csv -o batch > /dev/null 2> err.txt || fail "batch exited $?: $(cat err.txt)"
report_is batch/photo segmented
report_is batch/photo-2 given

expect_error "inputs/none.png: no object found" reconstruct inputs/none.png \
  --segmenter inputs/red.safetensors --no-prior -o none
expect_error "scripts/fetch-segmenter.sh" reconstruct inputs/photo.png \
  --segmenter inputs/absent.safetensors --no-prior -o absent
grep -q "or give a mask instead (--mask" err.txt || fail "missing segmenter: no word of the mask: $(cat err.txt)"

[ "$failures" = 0 ] && echo "reconstruct auto mask: all checks passed"
exit "$failures"
