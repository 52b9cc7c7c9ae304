#!/usr/bin/env bash
# Finding F3: a ground-truth mesh with coordinates of ±1e38 (a textured tetrahedron, as the
# campaign's u17) or beyond ±1e6 is refused with the file and the vertex's coordinate named,
# quickly, and the good row after it is evaluated. Before the fix the item was scored against it
# (in the campaign: CGAL's exact fallback in the voxel IoU running for minutes).
# Usage: f03_evaluate_huge_gt.sh MESHINV SCRATCH PROJECT_SOURCE_DIR
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/../cli/cli_checks.sh"
source "$here/evaluate_dataset.sh"
meshinv=$1
scratch=$2/faults_f03_evaluate
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
make_evaluate_dataset "$meshinv" "$3"
tetrahedron huge "v 1e38 1e38 1e38" "v 1e38 -1e38 -1e38" "v -1e38 1e38 -1e38" "v -1e38 -1e38 1e38"
tetrahedron far "v 1 1 1" "v 1 -1 -1" "v -1 1 -1" "v -1 -1 2e6"
row huge car.png car_mask.png car.json gt/huge.obj
row far car.png car_mask.png car.json gt/far.obj
row good car.png car_mask.png car.json gt/sample.obj

timeout 120 "$meshinv" evaluate ds/manifest.csv "${fast[@]}" -o eval 2> err.txt
rc=$?
[ "$rc" = 0 ] || fail "evaluate exited $rc (124: it ran away): $(cat err.txt)"
grep -q "skipped huge: ds/gt/huge.obj: line 3: vertex 0 has coordinate '1e38'" err.txt ||
  fail "huge.obj not refused with its vertex: $(cat err.txt)"
grep -q "skipped far: ds/gt/far.obj: vertex 3 has z = 2e+06, beyond ±1e6" err.txt ||
  fail "far.obj not refused with its vertex: $(cat err.txt)"
[ -s eval/items/good/item.json ] || fail "the good row was not evaluated: $(cat err.txt)"
for id in huge far; do [ ! -e "eval/items/$id" ] || fail "refused row $id left eval/items/$id"; done

[ "$failures" = 0 ] || exit 1
echo "F3: all checks passed"
