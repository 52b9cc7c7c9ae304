#!/usr/bin/env bash
# meshinv pseudogt --shape-fit per-asset (the default) against per-view on a small rendered
# dataset: three views of the template sphere and two of the CC0 chicken (one of them unreadable),
# with gt_mesh. Checks that an asset's items share one mesh map, the asset records, the shape
# metrics against gt_mesh, the per-asset resume (an unfinished item redoes its asset, to the same
# bytes) and that a per-view set is not taken for a per-asset one.
# Usage: pseudogt_per_asset.sh MESHINV SCRATCH DATA
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/pseudogt_per_asset
data=$3
rm -rf "$scratch" && mkdir -p "$scratch/cars" && cd "$scratch" || exit 1
py=/usr/bin/python3

render_pseudogt_pictures 96 "$data"

cat > cars/manifest.csv <<CSV
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
t1,train,sphere,0,t_c1.png,t_c1_mask.png,c1.json,template.obj,ok,
t2,train,sphere,0,t_c2.png,t_c2_mask.png,c2.json,template.obj,ok,
t3,train,sphere,0,t_c3.png,t_c3_mask.png,c3.json,template.obj,ok,
k1,train,chicken,0,k_c1.png,k_c1_mask.png,c1.json,$chicken,ok,
k2,train,chicken,0,nothere.png,k_c1_mask.png,c2.json,$chicken,ok,
CSV

run=(cars/manifest.csv --resolution 64 --fit-iterations 60 --fit-views 2 --fit-size 64 --threads 2 --shape-metrics)
"$meshinv" pseudogt "${run[@]}" -o pgt > out.txt 2> err.txt || fail "per-asset run exited $?: $(cat err.txt)"
"$meshinv" pseudogt "${run[@]}" -o view --shape-fit per-view --quiet > /dev/null 2> err_view.txt ||
  fail "per-view run exited $?: $(cat err_view.txt)"
for f in manifest.csv report.json contact_sheet.png shapes.png assets/sphere.json assets/chicken.json; do
  [ -s "pgt/$f" ] || fail "pgt/$f missing"
done
grep -q "skipped k2" err.txt || fail "no log line for the missing photo: $(cat err.txt)"
grep -q "mean Chamfer-L2" out.txt || fail "no shape summary: $(cat out.txt)"
"$py" - <<'PY' || fail "per-asset content"
import csv, json, numpy as np
def rows(folder):
    return {r['id']: r for r in csv.DictReader(open(folder + '/manifest.csv'))}
asset, view = rows('pgt'), rows('view')
assert [asset[i]['status'] for i in ('t1', 't2', 't3', 'k1', 'k2')] == ['ok'] * 4 + ['skipped'], asset
assert 'nothere.png' in asset['k2']['reason'], asset['k2']
maps = {i: np.load('pgt/' + asset[i]['mesh_map']) for i in ('t1', 't2', 't3', 'k1')}
assert (maps['t1'] == maps['t2']).all() and (maps['t1'] == maps['t3']).all(), 'an asset has two maps'
assert not (maps['t1'] == maps['k1']).all()
view_maps = [np.load('view/' + view[i]['mesh_map']) for i in ('t1', 't2', 't3')]
assert not (view_maps[0] == view_maps[1]).all(), 'per-view items share a map'
for i in ('t1', 't2', 't3'):  # the sphere is a sphere from every side
    assert float(asset[i]['fit_iou']) > 0.85, asset[i]
    assert json.load(open('pgt/items/%s/item.json' % i))['shape_fit'] == 'per-asset'
record = json.load(open('pgt/assets/sphere.json'))
assert record['views'] == 3 and record['shape_fit'] == 'per-asset', record
assert [e['id'] for e in record['items']] == ['t1', 't2', 't3'], record
chicken = json.load(open('pgt/assets/chicken.json'))
assert chicken['views'] == 1 and chicken['items'][1]['status'] == 'skipped', chicken
report = json.load(open('pgt/report.json'))
assert report['fit']['shape_fit'] == 'per-asset' and report['fit']['views_per_step'] == 2, report['fit']
assert [a['asset'] for a in report['assets']] == ['sphere', 'chicken'], report['assets']
assert abs(report['assets'][0]['fit_iou']['mean'] -
           np.mean([float(asset[i]['fit_iou']) for i in ('t1', 't2', 't3')])) < 1e-5
shapes = {a['asset']: a for a in report['shapes']['assets']}
assert shapes['sphere']['distinct_meshes'] == 1 and shapes['sphere']['items'] == 3, shapes
# The sphere's fit against the sphere itself: close; the chicken's legs are beyond a sphere.
assert shapes['sphere']['chamfer_l2'] < 0.01 < shapes['chicken']['chamfer_l2'], shapes
assert shapes['sphere']['fscore']['0.05']['fscore'] > 0.8, shapes
# Three views of the sphere overlap in texels; the chicken has one readable view.
assert shapes['sphere']['texture_spread']['texels'] > 0, shapes
assert 0 < shapes['sphere']['texture_spread']['std'] < 0.5, shapes
assert shapes['chicken']['texture_spread']['texels'] == 0, shapes
vs = {a['asset']: a for a in json.load(open('view/report.json'))['shapes']['assets']}
assert vs['sphere']['distinct_meshes'] == 3, vs
PY

# Resume: all kept, nothing rewritten.
before=$(md5sum pgt/items/*/texture.png pgt/items/*/mesh_map.npy)
"$meshinv" pseudogt "${run[@]}" -o pgt --quiet > /dev/null 2>&1 || fail "rerun"
[ "$(md5sum pgt/items/*/texture.png pgt/items/*/mesh_map.npy)" = "$before" ] || fail "rerun changed items"
"$py" -c "
import json; r = json.load(open('pgt/report.json')); s = r['summary']
assert s['resumed'] == 4 and s['computed'] == 0, s
assert all(a['resumed'] for a in r['assets']), r['assets']" || fail "rerun did not resume"
# An unfinished item redoes its asset (the same fit: seeded), the other asset is kept.
rm pgt/items/t2/item.json
"$meshinv" pseudogt "${run[@]}" -o pgt --quiet > /dev/null 2>&1 || fail "redo run"
"$py" -c "
import json; r = json.load(open('pgt/report.json')); s = r['summary']
assert s['resumed'] == 1 and s['computed'] == 3, s
assert [a['resumed'] for a in r['assets']] == [False, True], r['assets']" || fail "redo of one asset"
[ "$(md5sum pgt/items/*/texture.png pgt/items/*/mesh_map.npy)" = "$before" ] || fail "redo is not reproducible"
# A per-view set is no per-asset set: every item is redone.
"$meshinv" pseudogt "${run[@]}" -o view --quiet > /dev/null 2>&1 || fail "per-asset run on a per-view set"
"$py" -c "
import json; s = json.load(open('view/report.json'))['summary']
assert s['resumed'] == 0 and s['computed'] == 4, s" || fail "per-view items taken for per-asset ones"
[ -z "$(find pgt view -name '*partial*' -o -name '*.tmp*')" ] || fail "temporary files left behind"

mkdir bad && cd bad
expect_error "shape-fit must be per-asset or per-view" pseudogt ../cars/manifest.csv -o out --shape-fit blob
expect_error "fit-views must be" pseudogt ../cars/manifest.csv -o out --fit-views 0
cd ..

[ "$failures" = 0 ] && echo "pseudogt per-asset: all checks passed"
exit $(( failures > 0 ))
