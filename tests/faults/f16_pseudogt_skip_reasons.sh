#!/usr/bin/env bash
# Finding F16, pseudogt's part (campaign 2026-12-18, G01, G02): skip reasons named no file. A mask
# covering the whole frame gave "the mask covers the whole frame …" without the mask; an empty
# photo field gave ": no such file". Now the reason names the mask file, and says the row has no
# photo. And the campaign's note (G04): a run where every attempted row is skipped exited 0; it
# now exits 1 after writing its manifest and report, while a rerun of a finished set exits 0.
# Usage: f16_pseudogt_skip_reasons.sh MESHINV SCRATCH
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/f16_pseudogt_skip_reasons
rm -rf "$scratch" && mkdir -p "$scratch/ds" && cd "$scratch" || exit 1

printf '{"scale": 0.7, "translation": [0.02, -0.01], "rotation": [0.6124, 0.3536, -0.6124, 0.3536]}\n' \
  > ds/cam.json
"$meshinv" template -o ds/template.obj > /dev/null || fail "template"
"$meshinv" render ds/template.obj --camera ds/cam.json --size 64 -o ds/photo.png \
  --mask-out ds/mask.png > /dev/null || fail "render"
/usr/bin/python3 -c "
import zlib, struct
def png(path, w, h, value):  # 8-bit grey, every pixel = value
    raw = b''.join(b'\x00' + bytes([value]) * w for _ in range(h))
    chunk = lambda t, d: struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
    open(path, 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 0, 0, 0, 0))
                           + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
png('ds/full_mask.png', 64, 64, 255)" || fail "full mask"
cat > ds/manifest.csv <<CSV
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
full,train,a,0,photo.png,full_mask.png,cam.json,template.obj,ok,
nophoto,train,b,0,,mask.png,cam.json,template.obj,ok,
CSV
tiny=(--resolution 32 --fit-iterations 2 --fit-size 32 --threads 1 --quiet)
for mode in per-asset per-view; do
  "$meshinv" pseudogt ds/manifest.csv "${tiny[@]}" --shape-fit $mode -o $mode > out.txt 2> err.txt
  rc=$?
  [ "$rc" = 1 ] || fail "$mode: nothing made but exit $rc"
  grep -q "no item could be made" err.txt || fail "$mode: no final error: $(cat err.txt)"
  /usr/bin/python3 - "$mode" <<'PY' || fail "$mode: reasons: $(cat err.txt)"
import csv, sys
rows = {r['id']: r for r in csv.DictReader(open(sys.argv[1] + '/manifest.csv'))}
full, nophoto = rows['full'], rows['nophoto']
assert full['status'] == 'skipped' and 'ds/full_mask.png: the mask covers the whole frame' in full['reason'], full
assert nophoto['status'] == 'skipped' and nophoto['reason'] == 'the row has no photo', nophoto
PY
done

# One good row: the set is made (exit 0), and a rerun that keeps it also exits 0.
echo "good,train,c,0,photo.png,mask.png,cam.json,template.obj,ok," >> ds/manifest.csv
for run in first rerun; do
  "$meshinv" pseudogt ds/manifest.csv "${tiny[@]}" -o good > out.txt 2> err.txt ||
    fail "$run with one good row exited $?: $(cat err.txt)"
done
grep -q "1 ok (1 kept" out.txt || fail "the rerun did not keep the item: $(cat out.txt)"

[ "$failures" = 0 ] && echo "F16 pseudogt skip reasons: all checks passed"
exit $(( failures > 0 ))
