#!/usr/bin/env bash
# meshinv train: a few iterations of the small configuration on a tiny pseudo-GT set; an
# interrupted run resumed from its checkpoint ends bit-identical to an uninterrupted one (log,
# checkpoint and model); the model loads in `generate`; bad input fails cleanly.
# Usage: train_command.sh MESHINV SCRATCH MAKE_TINY_PSEUDOGT
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/train_command
make_pgt=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1

"$make_pgt" pgt 128 3 || fail "make_tiny_pseudogt exited $?"
common=(--pseudogt pgt --batch 2 --checkpoint-every 2 --quiet)
"$meshinv" train "${common[@]}" --iterations 4 -o full.safetensors --work full.work \
  || fail "train 4 iterations exited $?"
"$meshinv" train "${common[@]}" --iterations 2 -o part.safetensors --work part.work \
  || fail "train 2 iterations exited $?"
"$meshinv" train "${common[@]}" --iterations 4 -o part.safetensors --work part.work --resume \
  || fail "resume to 4 iterations exited $?"
for f in checkpoint.safetensors log.csv loss_curves.svg report.json samples_0000002.png \
         samples_0000004.png; do
  [ -s "full.work/$f" ] || fail "full.work/$f missing"
done
[ "$(wc -l < full.work/log.csv)" = 5 ] || fail "log.csv should hold a header and 4 iterations"
cmp -s full.work/log.csv part.work/log.csv || fail "resumed loss log differs from the uninterrupted one"
cmp -s full.work/checkpoint.safetensors part.work/checkpoint.safetensors \
  || fail "resumed checkpoint differs from the uninterrupted one"
cmp -s full.safetensors part.safetensors || fail "resumed model differs from the uninterrupted one"
/usr/bin/python3 -c "
import json; r = json.load(open('full.work/report.json'))
assert r['iteration'] == 4 and r['configuration'] == 'small', r
assert r['this_run']['images_per_second'] > 0, r
" || fail "report.json content"
grep -q "<polyline" full.work/loss_curves.svg || fail "loss_curves.svg has no curve"

"$meshinv" generate --model full.safetensors --seed 1 --rings 31 -o sample > /dev/null \
  || fail "generate with the trained model exited $?"
[ "$(grep -c '^v ' sample/sample.obj)" = 962 ] || fail "sample.obj should have the 31-ring template's 962 vertices"
# The model file's sample grid is the run's last one (the same codes, the exported EMA generator).
"$meshinv" generate --model full.safetensors --seed 2022 --truncation 0.75 --grid 4 -o grid > /dev/null \
  || fail "generate --grid exited $?"
oiiotool grid/grid.png full.work/samples_0000004.png --diff > diff.txt 2>&1 \
  || fail "generate --grid differs from the run's samples_0000004.png: $(tail -3 diff.txt)"
expect_error "--grid needs --seed" generate --model full.safetensors --grid 2 -o x
expect_error "option --grid must be in \[1, 64\], got 0" generate --model full.safetensors --seed 1 --grid 0 -o x

cp -r pgt pgt16 && echo '{"template_rings": 16}' > pgt16/report.json
expect_error "fitted on the 16-ring template; --rings 31 would train on another" train --pseudogt pgt16 --rings 31 -o x.safetensors
expect_error "nowhere/manifest.csv: cannot open" train --pseudogt nowhere -o x.safetensors
expect_error "unknown training configuration \"huge\" (valid: small, official)" train --pseudogt pgt --config huge -o x.safetensors
expect_error "pseudo-GT textures are 128², the official configuration trains 512²" train --pseudogt pgt --config official -o x.safetensors
expect_error "a checkpoint exists: give --resume" train "${common[@]}" --iterations 4 -o y.safetensors --work full.work
expect_error "checkpoint has seed = 0, this training has 3" train "${common[@]}" --seed 3 --iterations 6 -o y.safetensors --work full.work --resume
expect_error "no checkpoint to resume from" train "${common[@]}" --iterations 2 -o y.safetensors --work full.work/none --resume
exit $((failures > 0))
