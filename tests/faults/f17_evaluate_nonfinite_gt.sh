#!/usr/bin/env bash
# Finding F17 (evaluate part): ground-truth meshes with a NaN or an Inf vertex (binary PLYs with
# texture coordinates, as the campaign's q04/q05) are refused with the file, the vertex and the
# coordinate named, and the good row after them is evaluated. Before the fix evaluate reported
# Chamfer, F-score and voxel IoU against them.
# Usage: f17_evaluate_nonfinite_gt.sh MESHINV SCRATCH PROJECT_SOURCE_DIR
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/../cli/cli_checks.sh"
source "$here/evaluate_dataset.sh"
meshinv=$1
scratch=$2/faults_f17_evaluate
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
make_evaluate_dataset "$meshinv" "$3"
python3 - <<'PY' || fail "write the PLYs"
import struct
faces = [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)]
uv = [(0, 0), (1, 0), (0, 1), (1, 1)]
def tetrahedron(path, bad):
    vertices = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]
    vertices[2][1] = bad
    header = ('ply\nformat binary_little_endian 1.0\ncomment TextureFile sample.png\n'
              'element vertex 4\nproperty float x\nproperty float y\nproperty float z\n'
              'element face 4\nproperty list uchar int vertex_indices\n'
              'property list uchar float texcoord\nend_header\n').encode()
    body = b''.join(struct.pack('<3f', *v) for v in vertices)
    for f in faces:
        body += struct.pack('<B3i', 3, *f) + struct.pack('<B6f', 6, *[c for i in f for c in uv[i]])
    open(path, 'wb').write(header + body)
tetrahedron('ds/gt/nan.ply', float('nan'))
tetrahedron('ds/gt/inf.ply', float('inf'))
PY
row nan car.png car_mask.png car.json gt/nan.ply
row inf car.png car_mask.png car.json gt/inf.ply
row good car.png car_mask.png car.json gt/sample.obj

"$meshinv" evaluate ds/manifest.csv "${fast[@]}" -o eval 2> err.txt
rc=$?
[ "$rc" = 0 ] || fail "evaluate exited $rc: $(cat err.txt)"
grep -q "skipped nan: ds/gt/nan.ply: vertex 2 has coordinate nan" err.txt ||
  fail "nan.ply not refused with its vertex: $(cat err.txt)"
grep -q "skipped inf: ds/gt/inf.ply: vertex 2 has coordinate inf" err.txt ||
  fail "inf.ply not refused with its vertex: $(cat err.txt)"
[ -s eval/items/good/item.json ] || fail "the good row was not evaluated: $(cat err.txt)"
for id in nan inf; do [ ! -e "eval/items/$id" ] || fail "refused row $id left eval/items/$id"; done

[ "$failures" = 0 ] || exit 1
echo "F17 (evaluate): all checks passed"
