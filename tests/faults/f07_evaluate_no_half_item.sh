#!/usr/bin/env bash
# Finding F7: rows that fail after their reconstruction (the campaign's E07: a dataset camera of
# scale 0, which the metrics' known-camera alignment refuses; and a ground truth of zero area,
# which the surface metrics refuse) are reported skipped and leave no items/<id>/ at all: the
# reconstruction, the metric files and item.json appear together or not at all. A rerun fails
# the same way and still leaves nothing. Before the fix items/<id>/ kept the reconstruction's
# files without item.json. The cameras are estimated from the masks, so that the inversion runs
# whatever the dataset camera says.
# Usage: f07_evaluate_no_half_item.sh MESHINV SCRATCH PROJECT_SOURCE_DIR
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/../cli/cli_checks.sh"
source "$here/evaluate_dataset.sh"
meshinv=$1
scratch=$2/faults_f07_evaluate
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
make_evaluate_dataset "$meshinv" "$3"
cat > ds/scale0.json <<'JSON'
{"scale": 0.0, "translation": [0.0, 0.0], "rotation": [1.0, 0.0, 0.0, 0.0]}
JSON
tetrahedron point "v 0.5 0.5 0.5" "v 0.5 0.5 0.5" "v 0.5 0.5 0.5" "v 0.5 0.5 0.5"
row scale0 car.png car_mask.png scale0.json gt/sample.obj
row point car.png car_mask.png car.json gt/point.obj
row good car.png car_mask.png car.json gt/sample.obj

for run in first rerun; do
  "$meshinv" evaluate ds/manifest.csv "${fast[@]}" --camera estimate -o eval 2> err.txt
  rc=$?
  [ "$rc" = 0 ] || fail "$run: evaluate exited $rc: $(cat err.txt)"
  for id in scale0 point; do
    grep -q "skipped $id: " err.txt || fail "$run: $id was not skipped: $(cat err.txt)"
    [ ! -e "eval/items/$id" ] || fail "$run: the skipped row left eval/items/$id: $(ls -A "eval/items/$id")"
  done
  [ -z "$(ls -A eval/items | grep -v '^good$')" ] || fail "$run: stray entries in eval/items: $(ls -A eval/items)"
  [ -s eval/items/good/item.json ] || fail "$run: the good row is not done"
done

[ "$failures" = 0 ] || exit 1
echo "F7: all checks passed"
