#!/usr/bin/env bash
# meshinv render: one camera and the turntable on real files, and clean failures on bad input.
# Usage: render_command.sh MESHINV_BINARY SCRATCH_DIR DATA_DIR
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/render_command
data=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
png_size() { oiiotool --info "$1" 2>/dev/null | grep -o '[0-9]* *x *[0-9]*, [0-9] channel' | tr -s ' '; }

"$meshinv" template -o sphere.obj > /dev/null || fail "template"
cat > camera.json <<'JSON'
{"scale": 0.7, "translation": [0.05, -0.03], "rotation": [0.6124, 0.3536, -0.6124, 0.3536]}
JSON
"$meshinv" render sphere.obj --camera camera.json -o view.png --mask-out mask.png \
  --soft-mask-out soft.png > out.txt || fail "render with a camera"
[ "$(png_size view.png)" = "256 x 256, 4 channel" ] || fail "view.png is $(png_size view.png)"
[ "$(png_size mask.png)" = "256 x 256, 1 channel" ] || fail "mask.png is $(png_size mask.png)"
[ -s soft.png ] || fail "soft.png missing"
covered=$(grep -o '[0-9]* pixels covered' out.txt | cut -d' ' -f1)
# A sphere of radius 0.7 NDC covers π·0.35² of the image: ~25,000 of 65,536 pixels.
[ "${covered:-0}" -gt 24000 ] && [ "${covered:-0}" -lt 26500 ] || fail "covered pixels: $covered"

"$meshinv" render sphere.obj --views 12 --size 128 -o turntable.png > /dev/null || fail "turntable"
[ "$(ls turntable_*.png | wc -l)" = 12 ] || fail "turntable views: $(ls turntable_*.png | tr '\n' ' ')"
for az in 000 030 090 180 330; do [ -s "turntable_$az.png" ] || fail "turntable_$az.png missing"; done
[ -s turntable.png ] || fail "contact sheet missing"

"$meshinv" render "$data/real/chicken/chicken.obj" --fit --views 4 --size 64 --shading -o chicken.png \
  > /dev/null || fail "real textured OBJ with its own texture"
[ -s chicken.png ] || fail "chicken contact sheet missing"

echo '{"scale": 0.7, "translation": [0, 0]}' > no_rotation.json
echo '{"scale": 0.7, translation' > broken.json
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > bare.obj
expect_error "missing.json: no such file" render sphere.obj --camera missing.json -o x.png
expect_error 'no_rotation.json: camera has no "rotation"' render sphere.obj --camera no_rotation.json -o x.png
expect_error "broken.json: not valid JSON" render sphere.obj --camera broken.json -o x.png
expect_error "bare.obj: has no texture coordinates" render bare.obj --camera camera.json -o x.png
expect_error "exactly one of --camera and --views" render sphere.obj --camera camera.json --views 12 -o x.png
expect_error "nothing.png: no such file" render sphere.obj --texture nothing.png --camera camera.json -o x.png
expect_error "missing.obj: no such file" render missing.obj --camera camera.json -o x.png
expect_error "go with --camera" render sphere.obj --views 12 --mask-out m.png -o x.png

[ "$failures" = 0 ] && echo "render command: all checks passed"
exit "$failures"
