#!/usr/bin/env bash
# The MeshLab plugin in the real meshlabserver (Debian's MeshLab 2020.09, under Xvfb): the
# committed reconstruct.mlx replays and writes a mesh with wedge UVs and its texture; bad input
# ends the filter with MeshLab's error message and exit code 255, never an abort or a crash; the
# committed project.mlx projects a photo onto a PLY mesh's texture (and refuses one without UVs).
# The plugin is loaded from a private copy of MeshLab's layout (scripts/meshlab-private-root.sh),
# so nothing is installed into the system.
# Usage: meshlab_plugin.sh MESHINV PLUGIN.so SCRATCH MODEL
#   MODEL: the small class-conditional generator of the parity fixture (latent 8, 5 classes).
#   meshlab_plugin.sh --absent "why": skips (exit 77) saying why the plugin was not built.
set -u
if [ "${1:-}" = "--absent" ]; then
  echo "SKIP: the MeshLab plugin was not built: $2"
  exit 77
fi
for tool in meshlabserver xvfb-run; do
  command -v "$tool" > /dev/null || { echo "SKIP: $tool is not installed (apt-get install meshlab xvfb)"; exit 77; }
done
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# One X server (Xvfb) for every meshlabserver run below: MeshLab needs a display, even headless.
if [ -z "${MESHINV_UNDER_XVFB:-}" ]; then
  MESHINV_UNDER_XVFB=1 exec xvfb-run -a bash "${BASH_SOURCE[0]}" "$@"
fi
source "$here/../cli/cli_checks.sh"
meshinv=$1
plugin=$2
scratch=$3/meshlab_plugin
model=$4
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
py=/usr/bin/python3

MESHLAB_STOCK_PLUGINS=libio_base.so "$here/../../scripts/meshlab-private-root.sh" mlroot "$plugin" || { echo "FAIL: private MeshLab root"; exit 1; }
# meshlab_server MLX [args]: runs the private meshlabserver on a script; output in server.txt.
meshlab_server() {
  local script=$1; shift
  mlroot/bin/meshlabserver -s "$script" "$@" > server.txt 2>&1
}

# The photo: a generator sample rendered from a known camera, as in the CLI test.
make_sample_photo "$model"
# An input layer (PLY: Debian's OBJ import is broken) with another vertex count than the
# reconstruction's 482, to tell which layer was saved.
"$meshinv" postprocess inputs/sample/sample.obj --subdivide 1 -o inputs/input.ply > /dev/null \
  || fail "input.ply"

# The committed script, with the model from MESHINV_MODEL (its "model" parameter is empty).
export MESHINV_MODEL=$model OMP_WAIT_POLICY=passive
meshlab_server "$here/reconstruct.mlx" -i inputs/input.ply -o out.obj -m wt
rc=$?
[ "$rc" = 0 ] || fail "meshlabserver exited $rc: $(tail -20 server.txt)"
grep -q "mask IoU" server.txt || fail "the log lacks the report's mask IoU: $(tail -20 server.txt)"
[ "$(grep -c '^v ' out.obj)" = 482 ] || fail "out.obj: $(grep -c '^v ' out.obj) vertices, not the reconstruction's 482"
[ "$(grep -c '^f ' out.obj)" = 960 ] || fail "out.obj face count"
[ "$(grep -c '^vt ' out.obj)" -gt 0 ] || fail "out.obj has no texture coordinates"
grep -q '^f [0-9]*/[0-9]* [0-9]*/[0-9]* [0-9]*/[0-9]*' out.obj || fail "faces without wedge UVs"
for f in mesh.obj mesh.mtl mesh.png mesh.ply report.json turntable.png overlay.png loss.svg camera.json z.npy; do
  [ -s "reconstruction/$f" ] || fail "reconstruction/$f missing"
done
texture=$(sed -n 's/^map_Kd //p' out.obj.mtl)
[ "$texture" = "$PWD/reconstruction/mesh.png" ] || fail "out.obj.mtl names texture '$texture'"
"$py" - "$texture" <<'PY' || fail "texture or UVs"
import json, struct, sys
png = open(sys.argv[1], 'rb').read()
assert png[:8] == b'\x89PNG\r\n\x1a\n'
width, height = struct.unpack('>II', png[16:24])
assert (width, height) == (64, 64), (width, height)  # texture_size 64 in the script
uvs = [tuple(map(float, l.split()[1:3])) for l in open('out.obj') if l.startswith('vt ')]
assert all(0 <= u <= 1 and 0 <= v <= 1 for u, v in uvs), 'UV outside [0, 1]'
assert len(set(uvs)) > 100, len(set(uvs))
# The same UVs as the reconstruction's own mesh.obj (MeshLab only re-indexes them).
ours = [tuple(map(float, l.split()[1:3])) for l in open('reconstruction/mesh.obj') if l.startswith('vt ')]
assert sorted(set((round(u, 5), round(v, 5)) for u, v in uvs)) == \
    sorted(set((round(u, 5), round(v, 5)) for u, v in ours)), 'UVs differ from mesh.obj'
r = json.load(open('reconstruction/report.json'))
assert [s['iterations'] for s in r['stages']] == [3, 2, 3] and r['class'] == 2, r['stages']
assert r['options']['refinement']['iterations'] == 3  # refine_iterations of the script
assert r['options']['init_samples'] == 4 and r['options']['seed'] == 5
# The script's given camera, not fine-tuned (fine_tune_camera false, the default).
assert r['options']['camera_fine_tuning'] == 'automatic' and r['camera_fine_tuned'] is False, r['options']
# The filter's default frame (upright, as reconstruct's), and the layer is the mesh as written.
assert r['frame']['name'] == 'upright', r['frame']
box = lambda f: [(min(c), max(c)) for c in zip(*[tuple(map(float, l.split()[1:4])) for l in open(f) if l.startswith('v ')])]
assert all(abs(a - b) < 1e-4 for p, q in zip(box('out.obj'), box('reconstruction/mesh.obj')) for a, b in zip(p, q)), 'layer differs from mesh.obj'
assert 'psnr' in r['input_view'], r['input_view']
PY
# PLY output carries the texture file and per-wedge UVs too.
meshlab_server "$here/reconstruct.mlx" -o out.ply -m wt sa
grep -q "^comment TextureFile $PWD/reconstruction/mesh.png" out.ply || fail "out.ply names no texture"
grep -q "property list uchar float texcoord" out.ply || fail "out.ply has no wedge UVs"

# bad_input PATTERN PARAM VALUE: the script with one parameter changed fails with exit 255 and
# MeshLab's error message holding PATTERN, and writes no output.
bad_input() {
  local pattern=$1 name=$2 value=$3
  sed "s|name=\"$name\" value=\"[^\"]*\"|name=\"$name\" value=\"$value\"|" "$here/reconstruct.mlx" > bad.mlx
  grep -q "name=\"$name\" value=\"$value\"" bad.mlx || { fail "no parameter $name"; return; }
  rm -rf bad_out.obj reconstruction
  meshlab_server bad.mlx -o bad_out.obj -m wt
  local rc=$?
  [ "$rc" = 255 ] || fail "$name=$value: meshlabserver exited $rc, not 255: $(tail -5 server.txt)"
  grep -q -- "$pattern" server.txt || fail "$name=$value: no '$pattern' in: $(tail -5 server.txt)"
  [ ! -e bad_out.obj ] && [ ! -e reconstruction ] || fail "$name=$value: output written"
}
echo "not a model" > wrong.safetensors
head -c 2000 "$model" > truncated.safetensors
bad_input "inputs/missing.png" photo inputs/missing.png
bad_input "empty_mask.png: mask is empty" mask inputs/empty_mask.png
bad_input "wrong.safetensors" model wrong.safetensors
bad_input "truncated.safetensors" model truncated.safetensors
MESHINV_MODEL=$PWD/nowhere.safetensors bad_input "nowhere.safetensors: no such model file" photo inputs/photo.png

# The projection filter on a PLY with wedge UVs (the photo's own mesh, seen through its camera).
"$meshinv" postprocess inputs/sample/sample.obj -o inputs/sample.ply > /dev/null || fail "sample.ply"
meshlab_server "$here/project.mlx" -i inputs/sample.ply -o projected.obj -m wt
rc=$?
[ "$rc" = 0 ] || fail "projection: meshlabserver exited $rc: $(tail -20 server.txt)"
grep -q "visible fraction" server.txt || fail "the log lacks the visible fraction: $(tail -20 server.txt)"
[ "$(sed -n 's/^map_Kd //p' projected.obj.mtl)" = "$PWD/projected.png" ] \
  || fail "projected.obj.mtl names $(sed -n 's/^map_Kd //p' projected.obj.mtl)"
"$py" - <<'PY' || fail "projected texture"
import struct, zlib
png = open('projected.png', 'rb').read()
width, height, depth, colour = struct.unpack('>IIBB', png[16:26])
assert (width, height, depth, colour) == (64, 64, 8, 6), (width, height, depth, colour)  # RGBA
chunks, i = b'', 8
while i < len(png):
    n, kind = struct.unpack('>I4s', png[i:i + 8])
    if kind == b'IDAT':
        chunks += png[i + 8:i + 8 + n]
    i += 12 + n
raw, stride, rows, previous = zlib.decompress(chunks), 4 * width, [], bytearray(4 * width)
for r in range(height):  # undo PNG's per-row filters (RFC 2083, 6)
    kind, line = raw[r * (stride + 1)], bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
    for x in range(stride):
        a = line[x - 4] if x >= 4 else 0
        b, c = previous[x], previous[x - 4] if x >= 4 else 0
        p = a + b - c
        paeth = min((abs(p - a), 0, a), (abs(p - b), 1, b), (abs(p - c), 2, c))[2]
        line[x] = (line[x] + (0, a, b, (a + b) // 2, paeth)[kind]) & 255
    rows.append(line)
    previous = line
alpha = [row[4 * x + 3] for row in rows for x in range(width)]
seen = sum(a == 255 for a in alpha)
assert set(alpha) <= {0, 255} and 0.05 * len(alpha) < seen < 0.95 * len(alpha), seen
PY
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > no_uvs.ply
rm -f projected.png
meshlab_server "$here/project.mlx" -i no_uvs.ply -o bad_out.obj -m wt
rc=$?
[ "$rc" = 255 ] || fail "projection without wedge UVs: meshlabserver exited $rc, not 255"
grep -q "no per-wedge texture coordinates" server.txt || fail "no wedge-UV message: $(tail -5 server.txt)"
[ ! -e projected.png ] && [ ! -e bad_out.obj ] || fail "projection without wedge UVs wrote output"

[ "$failures" = 0 ] && echo "meshlab plugin: all checks passed"
exit "$failures"
