#!/usr/bin/env bash
# F8: faces the mesh cannot keep (a third face on an edge, a duplicate, a repeated corner) were
# dropped silently and postprocess described the pruned mesh as the input ("faces: 2",
# two_manifold true for a file of 3). They are now counted and reported, and an OBJ face on a
# missing vertex or texture coordinate is an error naming the file and line.
# Usage: f08_refused_faces.sh MESHINV_BINARY SCRATCH_DIR
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/faults_f08
rm -rf "$scratch" && mkdir -p "$scratch/in" && cd "$scratch" || exit 1
python3 -c "import zlib,struct,sys
def chunk(k,d): return struct.pack('>I',len(d))+k+d+struct.pack('>I',zlib.crc32(k+d)&0xffffffff)
rows=b''.join(b'\0'+b'\x80\x40\x20'*4 for _ in range(4))
open('in/t.png','wb').write(b'\x89PNG\r\n\x1a\n'+chunk(b'IHDR',struct.pack('>IIBBBBB',4,4,8,2,0,0,0))+chunk(b'IDAT',zlib.compress(rows))+chunk(b'IEND',b''))"

# q01: three triangles on the edge 0-1; q07: a face listed twice; u08: a repeated corner.
ply() {  # ply NAME FACE...: vertices of a square pyramid, the given faces with UVs, texture t.png
  local name=$1; shift
  { printf 'ply\nformat ascii 1.0\ncomment TextureFile t.png\nelement vertex 5\n'
    printf 'property float x\nproperty float y\nproperty float z\nelement face %d\n' $#
    printf 'property list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n'
    printf '0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n'
    for f in "$@"; do printf '3 %s 6 0 0 1 0 0 1\n' "$f"; done; } > "in/$name.ply"
}
ply q01_nonmanifold_edge "0 1 2" "1 0 3" "0 1 4"
ply q07_duplicate_face "0 1 2" "0 1 2" "0 2 3"
ply u08_degenerate "0 1 2" "1 1 3" "0 2 3"

"$meshinv" postprocess in/q01_nonmanifold_edge.ply --no-weld --report q01.json -o q01.ply \
  > out.txt 2> err.txt || fail "postprocess q01: $(cat err.txt)"
grep -q "in/q01_nonmanifold_edge.ply: 1 of the file's 3 triangles were not kept: 1 non-manifold" \
  err.txt || fail "q01 warning: $(cat err.txt)"
python3 - q01.json <<'PY' || fail "q01 report: $(cat q01.json)"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["input_file"] == {"triangles": 3, "not_kept": 1}, r["input_file"]
assert r["input"]["faces"] == 2 and r["input"]["two_manifold"] is False, r["input"]
assert any("1 of the file's 3 triangles were not kept" in w for w in r["warnings"]), r["warnings"]
PY
"$meshinv" postprocess in/q07_duplicate_face.ply --no-weld -o q07.ply > /dev/null 2> err.txt \
  || fail "postprocess q07"
grep -q "1 of the file's 3 triangles were not kept: 1 non-manifold" err.txt || fail "q07: $(cat err.txt)"
"$meshinv" postprocess in/u08_degenerate.ply --no-weld -o u08.ply > /dev/null 2> err.txt \
  || fail "postprocess u08"
grep -q "1 of the file's 3 triangles were not kept: 1 degenerate (a corner repeated)" err.txt \
  || fail "u08: $(cat err.txt)"
echo '{"scale": 0.7, "translation": [0, 0], "rotation": [1, 0, 0, 0]}' > in/camera.json
"$meshinv" render in/q01_nonmanifold_edge.ply --camera in/camera.json --size 16 -o q01.png \
  > /dev/null 2> err.txt || fail "render q01"
grep -q "warning: in/q01_nonmanifold_edge.ply: 1 of the file's 3 triangles" err.txt \
  || fail "render q01 warning: $(cat err.txt)"

# OBJ: the same counts from OpenMesh's reader, and bad indices are errors naming the line.
obj_head='mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\nvt 0 0\nvt 1 0\nvt 0 1\n'
printf 'newmtl m\nmap_Kd t.png\n' > in/t.mtl
printf "${obj_head}usemtl m\nf 1/1 2/2 3/3\nf 2/1 1/2 4/3\nf 1/1 2/2 5/3\n" > in/q01.obj
printf "${obj_head}usemtl m\nf 1/1 2/2 3/3\nf 1/1 3/2 4/9\n" > in/m09_vt_out_of_range.obj
printf "${obj_head}usemtl m\nf 1/1 2/2 3/3\nf 1/1 3/2 9/3\n" > in/v_out_of_range.obj
# (OpenMesh's OBJ reader keeps a third face on an edge by splitting its vertices: counted as kept.)
"$meshinv" postprocess in/q01.obj --no-weld --report q01_obj.json -o q01_obj.ply > /dev/null \
  2> err.txt || fail "q01.obj"
python3 - q01_obj.json <<'PY' || fail "q01.obj report: $(cat q01_obj.json)"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["input_file"] == {"triangles": 3, "not_kept": 0}, r["input_file"]
assert r["input"]["faces"] == 3, r["input"]
PY
printf "${obj_head}usemtl m\nf 1/1 2/2 3/3\nf 1/1 1/2 4/3\nf 1/1 3/2 4/3\n" > in/u08.obj
"$meshinv" postprocess in/u08.obj --no-weld -o u08_obj.ply > /dev/null 2> err.txt || fail "u08.obj"
grep -q "in/u08.obj: 1 of the file's 3 triangles were not kept: 1 degenerate" err.txt \
  || fail "u08.obj: $(cat err.txt)"
expect_error "in/m09_vt_out_of_range.obj: line 12: face corner '4/9' names no texture coordinate of the 3" \
  postprocess in/m09_vt_out_of_range.obj -o m09.ply
expect_error "in/m09_vt_out_of_range.obj: line 12" render in/m09_vt_out_of_range.obj \
  --camera in/camera.json --size 16 -o m09.png
expect_error "in/v_out_of_range.obj: line 12: face corner '9/3' names no vertex of the 5" \
  postprocess in/v_out_of_range.obj -o v.ply

[ "$failures" = 0 ] && echo "f08 refused faces: all checks passed"
exit "$failures"
