#!/usr/bin/env bash
# F16 (postprocess, render) and F17 (render): NaN, Inf and 1e38 vertices are refused where meshes
# are read, naming the file and the vertex (postprocess said "weld tolerance must be a finite
# distance >= 0, got nan"; render --fit wrote an all-white sheet with exit 0; an OBJ `v nan` line
# silently took its faces along); postprocess's own mesh errors name the file.
# Usage: f16_f17_nonfinite_meshes.sh MESHINV_BINARY SCRATCH_DIR
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/faults_f16_f17
rm -rf "$scratch" && mkdir -p "$scratch/in" && cd "$scratch" || exit 1

"$meshinv" template --rings 16 --texture-size 16 -o in/sphere.ply > /dev/null || fail "template"
ply_with_vertex() {  # ply_with_vertex NAME "x y z": a tetrahedron whose vertex 1 is replaced
  { printf 'ply\nformat ascii 1.0\ncomment TextureFile sphere.png\nelement vertex 4\n'
    printf 'property float x\nproperty float y\nproperty float z\nelement face 4\n'
    printf 'property list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n'
    printf '0 0 0\n%s\n0 1 0\n0 0 1\n' "$2"
    for f in "0 2 1" "0 1 3" "0 3 2" "1 2 3"; do printf '3 %s 6 0 0 1 0 0 1\n' "$f"; done
  } > "in/$1.ply"
}
ply_with_vertex q04_nan "nan 0 0"
ply_with_vertex q05_inf "inf 0 0"
ply_with_vertex u17_huge "1e38 0 0"
echo '{"scale": 0.7, "translation": [0, 0], "rotation": [1, 0, 0, 0]}' > in/camera.json
for m in q04_nan q05_inf u17_huge; do
  expect_error "in/$m.ply: vertex 1 has coordinate .*finite numbers within" \
    postprocess "in/$m.ply" -o out.ply
  expect_error "in/$m.ply: vertex 1 has coordinate" render "in/$m.ply" --fit --views 2 --size 32 -o v.png
  expect_error "in/$m.ply: vertex 1 has coordinate" render "in/$m.ply" --camera in/camera.json -o v.png
done
printf 'v 0 0 0\nv nan nan nan\nv 0 1 0\nv 0 0 1\nvt 0 0\nf 1/1 2/1 3/1\nf 1/1 3/1 4/1\n' > in/u06_nan.obj
expect_error "in/u06_nan.obj: line 2: vertex 1 has coordinate 'nan'" postprocess in/u06_nan.obj -o out.ply
expect_error "in/u06_nan.obj: line 2: vertex 1" render in/u06_nan.obj --fit --views 2 --size 32 -o v.png

# Every face collapses when welding (u18): a triangle whose corners are within the tolerance.
{ printf 'ply\nformat ascii 1.0\ncomment TextureFile sphere.png\nelement vertex 3\n'
  printf 'property float x\nproperty float y\nproperty float z\nelement face 1\n'
  printf 'property list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n'
  printf '0 0 0\n0 0 0\n0 0 0\n3 0 1 2 6 0 0 1 0 0 1\n'; } > in/u18_collapse.ply
expect_error "in/u18_collapse.ply: " postprocess in/u18_collapse.ply -o out.ply

[ "$failures" = 0 ] && echo "f16/f17 non-finite meshes: all checks passed"
exit "$failures"
