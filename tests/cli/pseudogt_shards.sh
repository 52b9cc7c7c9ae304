#!/usr/bin/env bash
# meshinv pseudogt --shard i/N and pseudogt join (issue 21) on a small rendered dataset of four
# assets (the template sphere from three cameras, the CC0 chicken with one unreadable row, a
# one-view ball and an asset the dataset skipped), rows interleaved: two shards and their join
# give the unsharded run's manifest, report (timings apart), pictures, asset records and items,
# per asset and per view (the per-view shards given by Slurm's array variables, --shard slurm).
# Also: a shard keeps its finished assets on a rerun; a shard without an asset (N beyond the
# assets) succeeds and writes its record, and a five-shard join of it gives the same manifest;
# the join refuses missing shards, records of two shard counts and a shard run with other
# options, naming them.
# Usage: pseudogt_shards.sh MESHINV SCRATCH DATA
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/pseudogt_shards
data=$3
rm -rf "$scratch" && mkdir -p "$scratch/cars" && cd "$scratch" || exit 1
py=/usr/bin/python3

render_pseudogt_pictures 64 "$data"

# Assets by first appearance: sphere 0, chicken 1, ball 2, gone 3; of two shards, 0 runs sphere
# and ball, 1 chicken and gone.
cat > cars/manifest.csv <<CSV
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
t1,train,sphere,0,t_c1.png,t_c1_mask.png,c1.json,template.obj,ok,
k1,train,chicken,0,k_c1.png,k_c1_mask.png,c1.json,$chicken,ok,
t2,train,sphere,0,t_c2.png,t_c2_mask.png,c2.json,template.obj,ok,
b1,train,ball,1,t_c3.png,t_c3_mask.png,c3.json,template.obj,ok,
k2,train,chicken,0,nothere.png,k_c1_mask.png,c2.json,$chicken,ok,
g1,train,gone,1,,,,,skipped,no photo rendered
t3,train,sphere,0,t_c3.png,t_c3_mask.png,c3.json,template.obj,ok,
CSV

run=(cars/manifest.csv --resolution 32 --fit-iterations 20 --fit-views 2 --fit-size 32 --threads 2
     --shape-metrics --sheet-items 4 --quiet)
"$meshinv" pseudogt "${run[@]}" -o whole > /dev/null 2> err.txt || fail "unsharded run: $(cat err.txt)"
# The two shards side by side in one folder, as the tasks of an array job run.
for i in 0 1; do
  "$meshinv" pseudogt "${run[@]}" -o sharded --shard $i/2 > out_$i.txt 2> err_$i.txt &
  pids[$i]=$!
done
for i in 0 1; do
  wait ${pids[$i]} || fail "shard $i/2: $(cat err_$i.txt)"
  grep -q "pseudogt shard $i/2:" out_$i.txt || fail "shard $i/2 output: $(cat out_$i.txt)"
done
[ ! -e sharded/manifest.csv ] && [ ! -e sharded/report.json ] && [ ! -e sharded/contact_sheet.png ] ||
  fail "a shard wrote the set's own files"
for f in shards/0-of-2/manifest.csv shards/0-of-2/report.json shards/1-of-2/report.json; do
  [ -s "sharded/$f" ] || fail "sharded/$f missing"
done
"$meshinv" pseudogt join sharded --threads 2 > join.txt 2> err.txt || fail "join: $(cat err.txt)"
grep -q "pseudogt join: 2 shards, 5 ok" join.txt || fail "join output: $(cat join.txt)"

# The same set: byte for byte where nothing is timed, the reports and asset records but timings.
for f in manifest.csv contact_sheet.png shapes.png; do
  cmp -s whole/$f sharded/$f || fail "$f differs between the unsharded and the joined set"
done
# item.json holds the item's timings: compared below without them.
items() { (cd "$1" && md5sum $(ls items/*/* | grep -v item.json)); }
[ "$(items whole)" = "$(items sharded)" ] || fail "items differ"
same() { "$py" "$(dirname "${BASH_SOURCE[0]}")/same_figures.py" "$@"; }
same whole/report.json sharded/report.json || fail "report.json differs"
for f in assets/sphere.json assets/chicken.json assets/ball.json $(cd whole && ls items/*/item.json); do
  same whole/$f sharded/$f || fail "$f differs"
done
"$py" - <<'PY' || fail "shard records"
import csv, json
r0, r1 = (json.load(open('sharded/shards/%d-of-2/report.json' % i)) for i in (0, 1))
assert [i['id'] for i in r0['items']] == ['t1', 't2', 'b1', 't3'], r0['items']
assert [i['id'] for i in r1['items']] == ['k1', 'k2', 'g1'], r1['items']
assert r0['shard']['index'] == 0 and r1['shard']['count'] == 2 and r0['shard']['shape_metrics']
assert [a['asset'] for a in r0['assets']] == ['sphere', 'ball'] and 'shapes' not in r0
rows = list(csv.DictReader(open('sharded/shards/1-of-2/manifest.csv')))
assert [r['id'] for r in rows] == ['k1', 'k2', 'g1'] and rows[0]['status'] == 'ok', rows
joined = json.load(open('sharded/report.json'))
assert 'shard' not in joined and joined['summary']['ok'] == 5, joined['summary']
assert [a['asset'] for a in joined['assets']] == ['sphere', 'chicken', 'ball'], joined['assets']
PY

# Per view: the same rule, the same join; the shards as the tasks of `sbatch --array=0-1`.
"$meshinv" pseudogt "${run[@]}" --shape-fit per-view -o view_whole > /dev/null 2>&1 || fail "per-view run"
for i in 0 1; do
  SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=1 SLURM_ARRAY_TASK_COUNT=2 \
    "$meshinv" pseudogt "${run[@]}" --shape-fit per-view -o view --shard slurm > /dev/null 2>&1 ||
    fail "per-view shard $i of the array"
done
[ -s view/shards/1-of-2/report.json ] || fail "--shard slurm wrote no record of shard 1/2"

"$meshinv" pseudogt join view --threads 2 > /dev/null 2> err.txt || fail "per-view join: $(cat err.txt)"
cmp -s view_whole/manifest.csv view/manifest.csv || fail "per-view manifest differs"
same view_whole/report.json view/report.json || fail "per-view report.json differs"

# Resume per shard: shard 0 keeps both its assets, nothing rewritten; the join still works.
before=$(md5sum sharded/items/*/*)
"$meshinv" pseudogt "${run[@]}" -o sharded --shard 0/2 > /dev/null 2>&1 || fail "shard 0/2 rerun"
[ "$(md5sum sharded/items/*/*)" = "$before" ] || fail "the shard's rerun changed items"
"$py" -c "
import json; s = json.load(open('sharded/shards/0-of-2/report.json'))['summary']
assert s['resumed'] == 4 and s['computed'] == 0, s" || fail "the shard's rerun did not resume"
"$meshinv" pseudogt join sharded --threads 2 > /dev/null 2>&1 || fail "join after the rerun"
cmp -s whole/manifest.csv sharded/manifest.csv || fail "manifest after the rerun and join"

# A shard with no asset succeeds and writes its record; five shards (the items copied, so kept)
# join into the same manifest.
mkdir -p five && cp -r sharded/items sharded/assets five/
"$meshinv" pseudogt "${run[@]}" -o five --shard 4/5 > out.txt 2> err.txt || fail "empty shard: $(cat err.txt)"
grep -q "pseudogt shard 4/5: 0 ok" out.txt || fail "empty shard output: $(cat out.txt)"
"$py" -c "
import json; r = json.load(open('five/shards/4-of-5/report.json'))
assert r['items'] == [] and r['assets'] == [] and r['summary']['items'] == 0, r" || fail "empty record"
[ "$(cat five/shards/4-of-5/manifest.csv)" = "$(head -1 whole/manifest.csv)" ] || fail "empty manifest"
for i in 0 1 2 3; do
  "$meshinv" pseudogt "${run[@]}" -o five --shard $i/5 > /dev/null 2>&1 || fail "shard $i/5"
done
"$meshinv" pseudogt join five --threads 2 > /dev/null 2> err.txt || fail "five-shard join: $(cat err.txt)"
cmp -s whole/manifest.csv five/manifest.csv || fail "the five-shard join's manifest differs"
"$py" -c "
import json; s = json.load(open('five/report.json'))['summary']
assert s['resumed'] == 5 and s['computed'] == 0, s" || fail "the items did not carry over to five shards"
[ -z "$(find sharded five -name '*partial*')" ] || fail "temporary files left behind"

# Refusals, naming the shards or files; the set's files are not written.
mkdir bad && cd bad
mkdir -p missing/shards && cp -r ../sharded/shards/0-of-2 missing/shards/
expect_error "missing shard 1/2" pseudogt join missing
mkdir -p five/shards && cp -r ../five/shards/{0,3}-of-5 five/shards/
expect_error "missing shards 1/5, 2/5, 4/5" pseudogt join five
mkdir -p stale && cp -r ../sharded/shards stale/ && cp -r ../five/shards/4-of-5 stale/shards/
expect_error "different shard counts (0-of-2, 1-of-2, 4-of-5)" pseudogt join stale
mkdir -p other && cp -r ../sharded/shards other/
"$py" -c "
import json; f = 'other/shards/1-of-2/report.json'; r = json.load(open(f)); r['resolution'] = 64
json.dump(r, open(f, 'w'))"
expect_error "other/shards/1-of-2/report.json: made with other options than other/shards/0-of-2/report.json (resolution 64 against 32)" \
  pseudogt join other
expect_error "no shard record" pseudogt join nowhere
[ -z "$(ls {missing,five,stale,other}/{manifest.csv,report.json} 2>/dev/null)" ] ||
  fail "a refused join wrote the set's files"
expect_error "option --shard expects i/N" pseudogt ../cars/manifest.csv -o out --shard 2/2
cd ..

[ "$failures" = 0 ] && echo "pseudogt shards: all checks passed"
exit $(( failures > 0 ))
