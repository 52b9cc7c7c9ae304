#!/usr/bin/env bash
# meshinv pseudogt end to end on a small rendered dataset: photos of a real textured mesh (the
# CC0 chicken) and of the template rendered by `meshinv render` at known cameras, plus rows with
# bad input; checks every output file, the skip reasons, the resume and a forced redo.
# Usage: pseudogt_command.sh MESHINV SCRATCH DATA
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/pseudogt_command
data=$3
rm -rf "$scratch" && mkdir -p "$scratch/cars" && cd "$scratch" || exit 1
py=/usr/bin/python3

cat > cars/cam_a.json <<'JSON'
{"scale": 0.7, "translation": [0.05, -0.03], "rotation": [0.6124, 0.3536, -0.6124, 0.3536]}
JSON
cat > cars/cam_b.json <<'JSON'
{"scale": 0.6, "translation": [-0.04, 0.02], "rotation": [0.9239, 0.0, 0.3827, 0.0]}
JSON
cat > cars/far.json <<'JSON'
{"scale": 0.6, "translation": [5, 5], "rotation": [1, 0, 0, 0]}
JSON
render() { "$meshinv" render "$@" > /dev/null || fail "render $*"; }
chicken=$data/real/chicken/chicken.obj
render "$chicken" --fit --shading --camera cars/cam_a.json --size 128 -o cars/a.png --mask-out cars/a_mask.png
"$meshinv" template -o cars/template.obj > /dev/null || fail "template"
render cars/template.obj --camera cars/cam_b.json --size 128 -o cars/b.png --mask-out cars/b_mask.png
render "$chicken" --fit --camera cars/cam_a.json --size 96 -o cars/small.png --mask-out cars/small_mask.png
render "$chicken" --fit --camera cars/far.json --size 128 -o cars/empty.png --mask-out cars/empty_mask.png
echo "not a png" > cars/corrupt.png

cat > cars/manifest.csv <<'CSV'
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
a,train,chicken,0,a.png,a_mask.png,cam_a.json,,ok,
b,train,template,0,b.png,b_mask.png,cam_b.json,,ok,
missing,train,chicken,0,nothere.png,a_mask.png,cam_a.json,,ok,
corrupt,train,chicken,0,corrupt.png,a_mask.png,cam_a.json,,ok,
wrongsize,train,chicken,0,a.png,small_mask.png,cam_a.json,,ok,
offscreen,train,chicken,0,a.png,a_mask.png,far.json,,ok,
empty,train,chicken,0,empty.png,empty_mask.png,cam_a.json,,ok,
nocamera,train,chicken,0,a.png,a_mask.png,nothere.json,,ok,
failed,train,jeep,0,,,,,skipped,"assimp: cannot read ""jeep.x"", unknown format"
val1,val,chicken,0,a.png,a_mask.png,cam_a.json,,ok,
CSV

run=(cars/manifest.csv -o pgt --resolution 64 --fit-iterations 100 --threads 2)
"$meshinv" pseudogt "${run[@]}" > out.txt 2> err.txt || fail "pseudogt exited $?: $(cat err.txt)"
for f in manifest.csv report.json contact_sheet.png; do [ -s "pgt/$f" ] || fail "pgt/$f missing"; done
for id in a b; do
  for f in texture.png mesh_map.npy camera.json photo.png mask.png preview.png item.json; do
    [ -s "pgt/items/$id/$f" ] || fail "pgt/items/$id/$f missing"
  done
done
[ ! -e pgt/items/val1 ] || fail "a val item was processed with --split train"
grep -q "skipped missing" err.txt || fail "no log line for the missing photo: $(cat err.txt)"
oiiotool --info -v pgt/items/a/texture.png | grep -q "64 x   64, 4 channel" ||
  fail "texture is not 64x64 RGBA: $(oiiotool --info pgt/items/a/texture.png)"
"$py" - <<'PY' || fail "pseudo-GT content"
import csv, json, numpy as np
rows = list(csv.DictReader(open('pgt/manifest.csv')))
header = open('pgt/manifest.csv').readline().strip()
assert header == 'id,asset,class,texture,mesh_map,camera,photo,mask,fit_iou,visible_fraction,status,reason', header
by_id = {r['id']: r for r in rows}
assert sorted(by_id) == sorted(['a', 'b', 'missing', 'corrupt', 'wrongsize', 'offscreen', 'empty',
                                'nocamera', 'failed']), sorted(by_id)
for i in ('a', 'b'):
    r = by_id[i]
    assert r['status'] == 'ok' and r['reason'] == '', r
    # The chicken's legs and tail are beyond a sphere deformation; the template photo is a sphere.
    assert float(r['fit_iou']) > {'a': 0.75, 'b': 0.9}[i], r
    assert 0.1 < float(r['visible_fraction']) < 0.9, r
    m = np.load('pgt/' + r['mesh_map'])
    assert m.shape == (3, 32, 32) and m.dtype == np.float32 and np.isfinite(m).all()
    assert np.abs(m).max() > 0, 'the fit did not move the mesh'
    cam = json.load(open('pgt/' + r['camera']))
    assert set(cam) == {'scale', 'translation', 'rotation'}, cam
reasons = {i: by_id[i]['reason'] for i in by_id if by_id[i]['status'] == 'skipped'}
assert set(reasons) == {'missing', 'corrupt', 'wrongsize', 'offscreen', 'empty', 'nocamera', 'failed'}, reasons
assert 'nothere.png' in reasons['missing'], reasons
assert 'corrupt.png' in reasons['corrupt'], reasons
assert '96x96 but the photo' in reasons['wrongsize'], reasons
assert 'off-screen' in reasons['offscreen'], reasons
assert 'no foreground' in reasons['empty'], reasons
assert 'nothere.json' in reasons['nocamera'], reasons
assert reasons['failed'] == 'dataset: assimp: cannot read "jeep.x", unknown format', reasons
r = json.load(open('pgt/report.json'))
s = r['summary']
assert s['ok'] == 2 and s['skipped'] == 7 and s['computed'] == 2 and s['resumed'] == 0, s
assert s['seconds_per_computed_item'] > 0 and s['items_per_second'] > 0, s
assert all('seconds' in i for i in r['items'] if i['status'] == 'ok')
PY

# Resume: nothing is recomputed and the files stay as they were.
before=$(md5sum pgt/items/*/texture.png pgt/items/*/mesh_map.npy)
"$meshinv" pseudogt "${run[@]}" --quiet > out2.txt 2> err2.txt || fail "rerun exited $?: $(cat err2.txt)"
[ "$(md5sum pgt/items/*/texture.png pgt/items/*/mesh_map.npy)" = "$before" ] || fail "rerun changed finished items"
"$py" -c "
import json; s = json.load(open('pgt/report.json'))['summary']
assert s['resumed'] == 2 and s['computed'] == 0 and s['ok'] == 2, s" || fail "rerun did not resume"
# An item without its record is redone, the other kept.
rm pgt/items/b/item.json
"$meshinv" pseudogt "${run[@]}" --quiet > /dev/null 2>&1 || fail "redo run"
"$py" -c "
import json; s = json.load(open('pgt/report.json'))['summary']
assert s['resumed'] == 1 and s['computed'] == 1, s" || fail "redo of one item"
[ -s pgt/items/b/item.json ] || fail "redone item has no record"
[ -z "$(find pgt -name '*partial*' -o -name '*.tmp*')" ] || fail "temporary files left behind"

# Whole-run errors: clean failures, nothing written.
mkdir bad && cd bad
expect_error "has no column 'asset'" pseudogt <(printf 'id,split\nx,train\n') -o out
expect_error "nothere.csv: cannot open" pseudogt nothere.csv -o out
expect_error "resolution" pseudogt ../cars/manifest.csv -o out --resolution 2
cd ..

[ "$failures" = 0 ] && echo "pseudogt command: all checks passed"
exit $(( failures > 0 ))
