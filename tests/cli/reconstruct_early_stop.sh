#!/usr/bin/env bash
# meshinv reconstruct's early stop (issue 23): report.json records per stage the iterations run,
# the schedule's and whether the rule ended it; the rule is on by default (window 5, tolerance
# 0.01); with --no-early-stop every stage runs in full; the rule's settings need it on.
# Usage: reconstruct_early_stop.sh MESHINV SCRATCH MODEL (MODEL: the small class-conditional
# generator of the parity fixture).
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/reconstruct_early_stop
model=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1

make_sample_photo "$model"
fast=(--model "$model" --class 2 --init-samples 4 --init-finalists 2 --iterations 30,30,30
  --seed 5 --refine 4 --camera inputs/camera.json --quiet)
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --early-stop \
  --early-stop-window 3 --early-stop-tolerance 0.5 -o on > /dev/null 2> err.txt ||
  fail "--early-stop exited $?: $(cat err.txt)"
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --no-early-stop \
  -o off > /dev/null 2> err.txt || fail "--no-early-stop: $(cat err.txt)"
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" -o default \
  > /dev/null 2> err.txt || fail "the defaults: $(cat err.txt)"
/usr/bin/python3 - <<'PY' || fail "report.json's stages and options"
import json
on, off = json.load(open('on/report.json')), json.load(open('off/report.json'))
default = json.load(open('default/report.json'))
assert on['options']['early_stop'] == {'enabled': True, 'tolerance': 0.5, 'window': 3}
assert off['options']['early_stop']['enabled'] is False
assert default['options']['early_stop'] == {'enabled': True, 'tolerance': 0.01, 'window': 5}
for s in default['stages'][:3]:
    assert 10 <= s['iterations'] <= 30 and s['stopped_early'] == (s['iterations'] < 30), s
latent, refinement = on['stages'][:3], on['stages'][3]
for s in latent:
    assert s['planned_iterations'] == 30 and 6 <= s['iterations'] <= 30, s['iterations']
    assert s['stopped_early'] == (s['iterations'] < 30) and len(s['losses']) == s['iterations']
assert any(s['stopped_early'] for s in latent), [s['iterations'] for s in latent]
# The shape refinement is not a latent stage: the rule leaves it alone.
assert refinement['iterations'] == refinement['planned_iterations'] == 4
assert not refinement['stopped_early']
assert [(s['iterations'], s['planned_iterations'], s['stopped_early']) for s in off['stages']] == \
    [(30, 30, False)] * 3 + [(4, 4, False)]
# The same start: the stages agree until the first early stop.
n = latent[0]['iterations']
assert on['stages'][0]['losses'][:n] == off['stages'][0]['losses'][:n]
PY

"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --no-early-stop \
  --early-stop-window 3 -o refused > /dev/null 2> err.txt && fail "a window with --no-early-stop"
grep -q -- "--early-stop-window needs the early stop on (--no-early-stop was given)" err.txt ||
  fail "message: $(cat err.txt)"
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --no-early-stop \
  --early-stop -o refused > /dev/null 2> err.txt && fail "--early-stop with --no-early-stop"
grep -q -- "--early-stop and --no-early-stop exclude each other" err.txt ||
  fail "message: $(cat err.txt)"
[ ! -e refused ] || fail "a refused run wrote refused/"
"$meshinv" reconstruct --help | grep -q -- "--no-early-stop " || fail "--help lists no --no-early-stop"
"$meshinv" evaluate --help | grep -q -- "--early-stop-tolerance" || fail "evaluate --help"
[ "$failures" = 0 ] && echo "reconstruct --early-stop: all checks passed"
exit "$failures"
