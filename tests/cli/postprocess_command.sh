#!/usr/bin/env bash
# meshinv postprocess: welds, checks and subdivides textured meshes, keeps their texture, and
# fails cleanly on bad input. Usage: postprocess_command.sh MESHINV_BINARY SCRATCH_DIR DATA_DIR
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/postprocess_command
data=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1

"$meshinv" template --texture-size 64 -o sphere.obj > /dev/null || fail "template"

"$meshinv" postprocess sphere.obj -o clean.obj > out.txt 2> err.txt || fail "postprocess defaults exited $?"
for f in clean.obj clean.mtl clean.png; do [ -s "$f" ] || fail "$f missing"; done
[ "$(grep -c '^v ' clean.obj)" = 482 ] || fail "clean.obj vertex count"
[ "$(grep -c '^f ' clean.obj)" = 960 ] || fail "clean.obj face count"
[ "$(grep -c '^vt ' clean.obj)" = 559 ] || fail "clean.obj distinct UVs"
grep -q "closed: yes, 2-manifold: yes, outward oriented: yes, self-intersections: 0" out.txt ||
  fail "checks line: $(cat out.txt)"
[ -s err.txt ] && fail "warnings on the clean template: $(cat err.txt)"
oiiotool sphere.png clean.png --diff > /dev/null || fail "texture changed"

"$meshinv" postprocess sphere.obj --subdivide 2 --report loop.json -o loop.ply > /dev/null ||
  fail "loop subdivision"
head -c 400 loop.ply | grep -q "element face 15360" || fail "loop.ply face count"
grep -q '"self_intersections": 0' loop.json || fail "report: $(cat loop.json)"
grep -q '"faces": 15360' loop.json || fail "report face count"
grep -q '"scheme": "loop"' loop.json || fail "report scheme"

"$meshinv" postprocess sphere.obj --subdivide 1 --scheme sqrt3 -o sqrt3.ply > out.txt ||
  fail "sqrt3 subdivision"
grep -q "1442 vertices, 2880 faces" out.txt ||
  fail "sqrt3 counts: $(cat out.txt)"

"$meshinv" postprocess "$data/real/chicken/chicken.obj" --report chicken.json -o chicken.obj \
  > out.txt 2> err.txt || fail "chicken exited $?"
[ -s chicken.png ] || fail "chicken texture missing"
grep -q '"vertices": 1433' chicken.json || fail "chicken report: $(head -c 600 chicken.json)"

grep -v '^mtllib' sphere.obj > untextured.obj
expect_error "names no texture; give one with --texture" postprocess untextured.obj -o bad.obj
"$meshinv" postprocess untextured.obj --texture sphere.png -o given.obj > /dev/null ||
  fail "--texture"
expect_error "unknown subdivision scheme 'butterfly' (valid: loop, sqrt3)" postprocess sphere.obj --scheme butterfly -o bad.obj
expect_error "option --subdivide must be in \[0, 8\]" postprocess sphere.obj --subdivide 9 -o bad.obj
expect_error "expects an integer" postprocess sphere.obj --subdivide two -o bad.obj
expect_error "missing.obj: no such file" postprocess missing.obj -o bad.obj
expect_error "expected one input mesh" postprocess -o bad.obj
expect_error "missing required option --output" postprocess sphere.obj
expect_error "unsupported mesh format" postprocess sphere.obj -o bad.stl
expect_error "no/such" postprocess sphere.obj --report no/such/r.json -o bad.obj
expect_error "no/such" postprocess sphere.obj -o no/such/bad.obj --report r.json
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > plain.off
expect_error "has no texture coordinates" postprocess plain.off -o bad.obj

[ "$failures" = 0 ] && echo "postprocess command: all checks passed"
exit "$failures"
