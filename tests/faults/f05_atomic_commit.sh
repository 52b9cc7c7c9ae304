#!/usr/bin/env bash
# F5: a reconstruction's commit is all or nothing. A folder blocking one of the outputs fails the
# run naming it, with the earlier run's files intact and consistent; in a batch the blocked item
# is not counted done, and the rerun completes it. A new run into an earlier run's folder leaves
# none of the earlier files (OUT26: no z.npy beside a no-prior report); a user's own files in the
# output folder are kept.
# Usage: f05_atomic_commit.sh MESHINV SCRATCH MODEL
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../cli/cli_checks.sh"
source "$here/fault_checks.sh"
meshinv=$1
scratch=$2/faults_f05
model=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
make_sample_photo "$model"

# Single run (OUT24): an earlier run, then a folder where overlay.png goes.
reconstruct_into out --seed 5 || fail "first run: $(cat err.txt)"
rm out/overlay.png && mkdir -p out/overlay.png/sub && echo x > out/overlay.png/sub/f
before=$(tree out)
reconstruct_into out --seed 9 && fail "a run blocked by out/overlay.png/ succeeded"
grep -q "out/overlay.png" err.txt || fail "the error does not name out/overlay.png: $(cat err.txt)"
grep -q "internal error" err.txt && fail "blocked output reported as internal: $(cat err.txt)"
[ "$(tree out)" = "$before" ] || fail "the failed run changed out/ (a mix of two runs)"
"$py" -c "import json; assert json.load(open('out/report.json'))['options']['seed'] == 5" \
  || fail "out/report.json is not the earlier run's"
[ -z "$(ls -A | grep partial)" ] || fail "staging left: $(ls -A | grep partial)"

# Batch (B14): r1 blocked, r2 fine; r1 is not done; the rerun completes it.
cp inputs/photo.png inputs/r1.png && cp inputs/photo.png inputs/r2.png
printf 'photo,mask,class,camera\nr1.png,mask.png,2,\nr2.png,mask.png,2,\n' > inputs/b14.csv
mkdir -p batch/r1/overlay.png/sub && echo x > batch/r1/overlay.png/sub/f
batch=(reconstruct --batch inputs/b14.csv --model "$model" "${fast[@]}" --quiet -o batch)
"$meshinv" "${batch[@]}" > out.txt 2> err.txt && fail "the blocked batch exited 0"
grep -q "1 reconstructed, 0 already done, 1 failed" out.txt || fail "batch: $(cat out.txt err.txt)"
[ ! -e batch/r1/report.json ] || fail "the failed item r1 has a report.json (counted done)"
rm -r batch/r1/overlay.png
"$meshinv" "${batch[@]}" > out.txt 2> err.txt || fail "batch rerun: $(cat out.txt err.txt)"
grep -q "1 reconstructed, 1 already done, 0 failed" out.txt || fail "rerun: $(cat out.txt)"
for f in mesh.obj mesh.mtl mesh.png mesh.ply report.json turntable.png overlay.png loss.svg \
  camera.json z.npy; do
  [ -s "batch/r1/$f" ] || fail "batch/r1/$f missing after the rerun"
done

# OUT26: a no-prior run into a GAN run's folder: no stale z.npy.
reconstruct_into gan || fail "GAN run: $(cat err.txt)"
[ -s gan/z.npy ] || fail "gan/z.npy missing"
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png --no-prior --iterations 2,2,2,2 \
  --threads 1 --quiet -o gan 2> err.txt || fail "no-prior run: $(cat err.txt)"
[ ! -e gan/z.npy ] || fail "the GAN run's z.npy survived the no-prior run"
[ -s gan/report.json ] && [ -s gan/mesh.obj ] || fail "no-prior outputs missing"

# A user's folder: their files stay, the reconstruction's are replaced.
mkdir -p mine/photos && echo notes > mine/notes.txt && echo old > mine/z.npy
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png --no-prior --iterations 2,2,2,2 \
  --threads 1 --quiet -o mine 2> err.txt || fail "run into a user folder: $(cat err.txt)"
[ "$(cat mine/notes.txt)" = notes ] && [ -d mine/photos ] || fail "the user's files in mine/ changed"
[ ! -e mine/z.npy ] && [ -s mine/report.json ] || fail "mine/: $(ls -A mine)"
[ -z "$(ls -A mine | grep partial)" ] || fail "staging left in mine/"

[ "$failures" = 0 ] || exit 1
echo "f05 atomic commit: all checks passed"
