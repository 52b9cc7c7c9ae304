#!/usr/bin/env bash
# F13: render's output files (-o, --mask-out, --soft-mask-out; the turntable's views and contact
# sheet) appear all together or not at all: an unwritable one leaves none of the others.
# Usage: f13_render_all_or_nothing.sh MESHINV_BINARY SCRATCH_DIR
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/faults_f13
rm -rf "$scratch" && mkdir -p "$scratch/in" "$scratch/out" && cd "$scratch" || exit 1

"$meshinv" template --rings 31 --texture-size 64 -o in/sphere.obj > /dev/null || fail "template"
echo '{"scale": 0.7, "translation": [0, 0], "rotation": [1, 0, 0, 0]}' > in/cropcam.json
echo x > afile
cd out || exit 1
expect_error "afile/s.png: cannot write" render ../in/sphere.obj --camera ../in/cropcam.json --size 32 \
  --mask-out mask.png --soft-mask-out ../afile/s.png -o view.png
expect_error "afile/m.png: cannot write" render ../in/sphere.obj --camera ../in/cropcam.json --size 32 \
  --mask-out ../afile/m.png --soft-mask-out soft.png -o view.png
"$meshinv" render ../in/sphere.obj --camera ../in/cropcam.json --size 32 --mask-out mask.png \
  --soft-mask-out soft.png -o view.png > /dev/null || fail "render with good paths"
[ "$(ls | sort | tr '\n' ' ')" = "err.txt mask.png soft.png view.png " ] || fail "files: $(ls)"
cd ..

[ "$failures" = 0 ] && echo "f13 render all or nothing: all checks passed"
exit "$failures"
