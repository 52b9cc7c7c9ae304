#!/usr/bin/env bash
# Finding F2 (campaign 2026-12-18): in a per-asset fit, one row with a finite but absurd camera
# (scale 1e30) made the shared fit non-finite, so every row of its asset was skipped with a reason
# naming no file, exit 0. Now the bad row alone is skipped, naming its camera file, and the asset
# is fitted on the two good rows. Per-view mode skips the same row with the same reason.
# Usage: f02_pseudogt_bad_camera.sh MESHINV SCRATCH
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/f02_pseudogt_bad_camera
rm -rf "$scratch" && mkdir -p "$scratch/ds" && cd "$scratch" || exit 1

camera() {  # camera NAME SCALE QW QX QY QZ
  printf '{"scale": %s, "translation": [0.02, -0.01], "rotation": [%s, %s, %s, %s]}\n' \
    "$2" "$3" "$4" "$5" "$6" > "ds/$1.json"
}
camera good1 0.7 0.6124 0.3536 -0.6124 0.3536
camera good2 0.6 0.9239 0.0 0.3827 0.0
camera huge 1e30 0.7071 0.7071 0.0 0.0
"$meshinv" template -o ds/template.obj > /dev/null || fail "template"
for c in good1 good2; do
  "$meshinv" render ds/template.obj --camera ds/$c.json --size 64 -o ds/$c.png \
    --mask-out ds/${c}_mask.png > /dev/null || fail "render $c"
done
# The bad row's own picture is a good one: only its camera is absurd.
cat > ds/manifest.csv <<CSV
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
good1,val,sphere,0,good1.png,good1_mask.png,good1.json,template.obj,ok,
bad,val,sphere,0,good2.png,good2_mask.png,huge.json,template.obj,ok,
good2,val,sphere,0,good2.png,good2_mask.png,good2.json,template.obj,ok,
CSV

tiny=(ds/manifest.csv --split val --resolution 32 --fit-iterations 2 --fit-size 32 --threads 1 --quiet)
for mode in per-asset per-view; do
  "$meshinv" pseudogt "${tiny[@]}" --shape-fit $mode -o $mode > out.txt 2> err.txt ||
    fail "$mode: exited $?: $(cat err.txt)"
  /usr/bin/python3 - "$mode" <<'PY' || fail "$mode: rows: $(cat err.txt)"
import csv, sys
mode = sys.argv[1]
rows = {r['id']: r for r in csv.DictReader(open(mode + '/manifest.csv'))}
assert rows['good1']['status'] == 'ok' and rows['good2']['status'] == 'ok', rows
assert rows['bad']['status'] == 'skipped', rows['bad']
assert rows['bad']['reason'].startswith('ds/huge.json: camera "scale" must be in'), rows['bad']
PY
  grep -q "skipped bad (row 2): .*huge.json" err.txt || fail "$mode: no log line naming huge.json"
done
/usr/bin/python3 -c "
import json; r = json.load(open('per-asset/assets/sphere.json'))
assert r['views'] == 2, r" || fail "the per-asset fit did not use the two good views"

[ "$failures" = 0 ] && echo "F2 pseudogt bad camera: all checks passed"
exit $(( failures > 0 ))
