#!/usr/bin/env bash
# Finding F1 (evaluate part): a row whose photo's PNG header claims 100000 × 100000 pixels
# (std::bad_alloc while reading it) and a row whose camera path is a folder
# (std::ios_base::failure) are those rows' failures, each reported with its file; the good rows
# before and after them are evaluated and the report is written. Before the fix either row ended
# the whole run with "internal error" (exit 3) and no report.
# Usage: f01_evaluate_bad_row.sh MESHINV SCRATCH PROJECT_SOURCE_DIR
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/../cli/cli_checks.sh"
source "$here/evaluate_dataset.sh"
meshinv=$1
scratch=$2/faults_f01_evaluate
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
make_evaluate_dataset "$meshinv" "$3"

# A valid 1 × 1 PNG whose IHDR then says 100000 × 100000 (CRC recomputed).
python3 - <<'PY' || fail "write the huge-header PNG"
import struct, zlib
def chunk(kind, data):
    return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data))
ihdr = struct.pack('>IIBBBBB', 100000, 100000, 8, 2, 0, 0, 0)
png = (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) +
       chunk(b'IDAT', zlib.compress(b'\x00\x80\x80\x80')) + chunk(b'IEND', b''))
open('ds/huge.png', 'wb').write(png)
PY
mkdir -p ds/camera_folder
row good1 car.png car_mask.png car.json gt/sample.obj
row huge huge.png car_mask.png car.json gt/sample.obj
row camdir car.png car_mask.png camera_folder gt/sample.obj
row good2 car.png car_mask.png car.json gt/sample.obj

# The address-space limit keeps a reader that believed the header from taking the machine.
(ulimit -v 8000000; "$meshinv" evaluate ds/manifest.csv "${fast[@]}" -o eval) 2> err.txt
rc=$?
[ "$rc" = 0 ] || fail "evaluate exited $rc (expected 0: good rows done): $(cat err.txt)"
grep -q "internal error" err.txt && fail "a bad row was an internal error: $(cat err.txt)"
for id in good1 good2; do
  [ -s "eval/items/$id/item.json" ] || fail "good row $id was not evaluated: $(cat err.txt)"
done
for id in huge camdir; do [ ! -e "eval/items/$id" ] || fail "bad row $id left eval/items/$id"; done
grep -q "skipped huge: .*huge.png" err.txt || fail "no log line naming huge.png: $(cat err.txt)"
grep -q "skipped camdir: .*camera_folder" err.txt ||
  fail "no log line naming camera_folder: $(cat err.txt)"
python3 - <<'PY' || fail "report content"
import json
r = json.load(open('eval/report.json'))
assert r['evaluated'] == 2 and r['rows'] == 4 and r['pending'] == 0, (r['evaluated'], r['rows'])
reasons = {s['id']: s['reason'] for s in r['skipped']}
assert set(reasons) == {'huge', 'camdir'}, reasons
assert 'huge.png' in reasons['huge'] and 'camera_folder' in reasons['camdir'], reasons
PY

[ "$failures" = 0 ] || exit 1
echo "F1 (evaluate): all checks passed"
