#!/usr/bin/env bash
# Finding F1 (campaign 2026-12-18), reconstruct part: a bad row of `reconstruct --batch` is that
# item's failure, whatever the exception (std::bad_alloc from a PNG whose header claims
# 100000x100000, std::ios_base::failure from a camera path that is a folder): it is reported with
# its photo, and the good rows around it still finish; exit 1.
# Usage: f01_reconstruct_batch_bad_row.sh MESHINV SCRATCH SAMPLE_PHOTOS (samples/photos)
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/../cli/cli_checks.sh"
meshinv=$1
scratch=$2/f01_reconstruct_batch_bad_row
photos=$3
rm -rf "$scratch" && mkdir -p "$scratch/list/cameras" && cd "$scratch" || exit 1

for name in a b c; do
  cp "$photos/torcs-car4-trb1_0006.png" "list/$name.png"
  cp "$photos/torcs-car4-trb1_0006_mask.png" "list/${name}_mask.png"
done
# A valid 1x1 PNG whose IHDR then claims 100000x100000 (CRC recomputed, so the header is sound).
/usr/bin/python3 - <<'PY' || fail "writing huge.png"
import struct, zlib
def chunk(kind, data):
    return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data))
ihdr = struct.pack('>IIBBBBB', 100000, 100000, 8, 2, 0, 0, 0)
pixels = zlib.compress(b'\x00\xff\xff\xff')
open('list/huge.png', 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) +
                                  chunk(b'IDAT', pixels) + chunk(b'IEND', b''))
PY
cat > list/batch.csv <<'CSV'
photo,mask,class,camera
a.png,a_mask.png,,
huge.png,,,
c.png,c_mask.png,,cameras
b.png,b_mask.png,,
CSV

"$meshinv" reconstruct --batch list/batch.csv --init-samples 4 --init-finalists 2 \
  --iterations 2,2,2,2 --threads 1 --quiet -o out > out.txt 2> err.txt
status=$?
[ "$status" = 1 ] || fail "exit status $status, not 1: $(cat err.txt)"
grep -q "2 reconstructed, 0 already done, 2 failed" out.txt || fail "summary: $(cat out.txt)"
grep -q "error: item 1 (list/huge.png): list/huge.png: image header says 100000x100000" err.txt || fail "huge.png's row not named: $(cat err.txt)"
grep -q "error: item 2 (list/c.png): list/cameras: is not a file" err.txt || fail "the camera folder's row not named: $(cat err.txt)"
grep -q "internal error" err.txt && fail "a row's failure ended the batch: $(cat err.txt)"
for item in a b; do
  [ -s "out/$item/report.json" ] || fail "good row $item did not finish"
done
for item in huge c; do
  [ ! -e "out/$item" ] || fail "failed row $item left out/$item: $(ls -A "out/$item")"
done
[ "$failures" = 0 ] || exit 1
echo "ok"
