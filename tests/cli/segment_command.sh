#!/usr/bin/env bash
# meshinv segment, with a segmenter file whose output is known (a 1 x 1 convolution of the red
# channel, then the sigmoid: the photo's red discs are the objects), on photos read through OIIO:
# writes the mask (and --soft map) at the photo's size, keeps the largest object, warns when it
# splits, and refuses cleanly (message, non-zero exit, no files) a photo with no object, a tiny
# photo, a photo too large to hold in memory (from its header, saying how much it would take), a
# missing or broken model, a bad threshold.
# Usage: segment_command.sh MESHINV_BINARY SCRATCH_DIR PYTHON TOOLS_DIR
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/cli_checks.sh"
meshinv=$1
scratch=$2/segment_command
python=$3
tools=$4
rm -rf "$scratch" && mkdir -p "$scratch/inputs" && cd "$scratch" || exit 1

"$python" "$here/red_segmenter.py" "$tools" inputs/red.safetensors \
  || fail "writing the known-output segmenter"
"$python" - <<'PY' || fail "making the inputs"
import numpy as np
def photo(path, width, height, discs):
    y, x = np.mgrid[0:height, 0:width] + 0.5
    red = np.zeros((height, width), bool)
    for cx, cy, r in discs:
        red |= (x - cx) ** 2 + (y - cy) ** 2 < r * r
    rgb = np.stack([red * 255, np.full_like(red, 100, int), np.full_like(red, 150, int)], -1)
    with open(path, "wb") as f:
        f.write(b"P6 %d %d 255\n" % (width, height) + rgb.astype(np.uint8).tobytes())
photo("inputs/one.ppm", 240, 160, [(100, 80, 50), (210, 30, 10)])
photo("inputs/two.ppm", 240, 160, [(60, 80, 45), (175, 80, 42)])
photo("inputs/none.ppm", 240, 160, [])
photo("inputs/tiny.ppm", 40, 30, [(20, 15, 10)])
# Headers claiming huge photos (no pixels follow): refused from the header, before allocating.
open("inputs/wide.ppm", "wb").write(b"P6 20000 300 255\n")
open("inputs/huge.ppm", "wb").write(b"P6 10000 10000 255\n")
PY
seg() { "$meshinv" segment --model inputs/red.safetensors "$@"; }

seg inputs/one.ppm -o mask.png --soft soft.png > out.txt 2> err.txt || fail "segment one.ppm exited $?"
[ -s mask.png ] && [ -s soft.png ] || fail "mask.png or soft.png missing"
grep -q "2 pieces above 0.5" out.txt || fail "summary line: $(cat out.txt)"
[ ! -s err.txt ] || fail "warnings for a clear object: $(cat err.txt)"
oiiotool --info mask.png | grep -q "240 x  160, 1 channel" || fail "mask.png: $(oiiotool --info mask.png)"
# The mask holds the large disc only: its mean is the disc's share of the photo (pi 50² / 240·160).
mean=$(oiiotool mask.png --printstats | sed -n 's/.*Stats Avg: *\([0-9.]*\).*/\1/p' | head -1)
"$python" -c "import math, sys; m = float(sys.argv[1]); e = math.pi * 50 ** 2 / (240 * 160) * 255;
sys.exit(abs(m - e) > 0.03 * e)" "$mean" || fail "mask mean $mean, expected the large disc's share"

seg inputs/two.ppm -o pair.png > /dev/null 2> err.txt || fail "segment two.ppm exited $?"
grep -q "warning: the mask splits into 2 large pieces" err.txt || fail "no split warning: $(cat err.txt)"
seg inputs/one.ppm -o strict.png --threshold 0.9 > out.txt || fail "--threshold 0.9"
grep -q "above 0.9" out.txt || fail "threshold not applied: $(cat out.txt)"

expect_error "inputs/none.ppm: no object found" segment --model inputs/red.safetensors inputs/none.ppm -o m.png --soft s.png
expect_error "is too small to segment: at least 64 pixels a side" segment --model inputs/red.safetensors inputs/tiny.ppm -o m.png
expect_error "sides of at most 16384 pixels are read" segment --model inputs/red.safetensors inputs/wide.ppm -o m.png
expect_error "10000x10000x3 (width x height x channels); at most 2^28 values (1 GiB as floats)" segment --model inputs/red.safetensors inputs/huge.ppm -o m.png
expect_error "run scripts/fetch-segmenter.sh" segment --model inputs/absent.safetensors inputs/one.ppm -o m.png
head -c 300 inputs/red.safetensors > inputs/broken.safetensors
expect_error "inputs/broken.safetensors: not a safetensors file or truncated" segment --model inputs/broken.safetensors inputs/one.ppm -o m.png
expect_error "option --threshold" segment --model inputs/red.safetensors inputs/one.ppm -o m.png --threshold 1
expect_error "missing required option --output" segment --model inputs/red.safetensors inputs/one.ppm
expect_error "give exactly one photo" segment --model inputs/red.safetensors -o m.png
expect_error "no such file" segment --model inputs/red.safetensors inputs/absent.png -o m.png

[ "$failures" = 0 ] && echo "segment command: all checks passed"
exit "$failures"
