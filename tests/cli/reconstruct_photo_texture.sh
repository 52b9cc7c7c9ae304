#!/usr/bin/env bash
# meshinv reconstruct --texture (issue 19): a red-tinted photo gives mesh.png the photo's red where
# the final camera sees the surface; texture_sources.png and report.json say where each texel came
# from; --texture generated writes the model's texture; a camera that sees nothing falls back to
# the generated texture with a warning; an odd --texture-size is refused for the photo texture.
# Usage: reconstruct_photo_texture.sh MESHINV SCRATCH MODEL (the small parity generator).
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/reconstruct_photo_texture
model=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
py=/usr/bin/python3

make_sample_photo "$model"
# The photo, tinted red: R kept and lifted, G and B darkened.
oiiotool inputs/photo.png --ch R,G,B --mulc 0.5,0.15,0.15 --addc 0.5,0.05,0.05 -o inputs/red.png \
  || fail "oiiotool tint"
fast=(--model "$model" --class 2 --init-samples 4 --init-finalists 2 --iterations 3,2 --seed 5)
"$meshinv" reconstruct inputs/red.png --mask inputs/mask.png "${fast[@]}" --camera inputs/camera.json \
  -o red --quiet > /dev/null 2> err.txt || fail "reconstruct red: $(cat err.txt)"
for f in mesh.png texture_sources.png; do
  oiiotool "red/$f" --ch R,G,B -o "red/${f%.png}.ppm" || fail "oiiotool $f"
done
oiiotool inputs/red.png --ch R,G,B -o inputs/red.ppm && oiiotool inputs/mask.png --ch 0 -o inputs/mask.pgm \
  || fail "oiiotool photo"
"$py" - <<'PY' || fail "the photo texture of the red photo"
import json, numpy as np
def pnm(path):
    data = open(path, 'rb').read()
    magic, width, height, depth, rest = data.split(maxsplit=4)
    channels = 3 if magic == b'P6' else 1
    return np.frombuffer(rest, np.uint8).reshape(int(height), int(width), channels) / 255.0
texture, sources = pnm('red/mesh.ppm'), pnm('red/texture_sources.ppm')
photo, mask = pnm('inputs/red.ppm'), pnm('inputs/mask.pgm')[..., 0] > 0.5
assert texture.shape == (512, 512, 3), texture.shape
seen = sources[..., 1] > 0.9
assert seen.sum() > 2000, seen.sum()
colour, target = texture[seen].mean(0), photo[mask].mean(0)
print('seen texels', seen.sum(), 'mean colour', colour, 'photo inside the mask', target)
assert colour[0] > colour[1] + 0.3 and colour[0] > colour[2] + 0.3, colour
assert np.abs(colour - target).max() < 0.1, (colour, target)
t = json.load(open('red/report.json'))['texture']
assert t['requested'] == t['source'] == 'photo' and t['size'] == 512 and t['warning'] is None, t
f = t['fractions']
assert f['seen'] > 0.1 and abs(f['seen'] + f['mirrored'] + f['generated'] - 1) < 1e-9, f
PY

# --texture generated: the model's texture at its own size, no sources picture.
"$meshinv" reconstruct inputs/red.png --mask inputs/mask.png "${fast[@]}" --camera inputs/camera.json \
  --texture generated -o generated --quiet > /dev/null 2> err.txt || fail "reconstruct --texture generated: $(cat err.txt)"
[ "$("$py" -c "import struct; print(*struct.unpack('>II', open('generated/mesh.png', 'rb').read()[16:24]))")" = "128 128" ] \
  || fail "generated mesh.png is not the model's 128²"
[ ! -e generated/texture_sources.png ] || fail "texture_sources.png written for the generated texture"

# A camera that never sees the mesh: a warning and the generated texture, not an empty one.
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --camera inputs/far.json \
  --fixed-camera -o far --quiet > /dev/null 2> err.txt || fail "reconstruct with a far camera: $(cat err.txt)"
grep -q "warning: texture: .*generated texture" err.txt || fail "no texture warning: $(cat err.txt)"
"$py" - <<'PY' || fail "report.json of the far camera"
import json
r = json.load(open('far/report.json'))
assert r['texture']['source'] == 'generated' and r['texture']['warning'] in r['warnings'], r['texture']
PY

expect_error "even texture size" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" \
  --texture-size 511 -o odd
expect_error "photo or generated" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" \
  --texture both -o both

[ "$failures" = 0 ] && echo "reconstruct --texture: all checks passed"
exit "$failures"
