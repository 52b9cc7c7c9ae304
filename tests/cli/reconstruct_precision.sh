#!/usr/bin/env bash
# --precision fp32|bf16|auto (issue 23) on a bundled sample photo with the bundled prior:
# report.json records the precision that ran and the one asked for; bf16 runs where the CPU has
# AVX512_BF16 and is refused (non-zero exit, nothing written) where it has not; a bad value, or
# the option with --no-prior, is refused naming --precision.
# Usage: reconstruct_precision.sh MESHINV SCRATCH SOURCE_DIR
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/reconstruct_precision
source_dir=$3
photo=$source_dir/samples/photos/torcs-car4-trb1_0006
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
py=/usr/bin/python3

fast=("$photo.png" --mask "${photo}_mask.png" --model "$source_dir/samples/models/cars_small.safetensors"
      --init-samples 2 --iterations 1 --refine 0 --threads 2 --quiet)
# check_precision FOLDER RAN REQUESTED: report.json's two fields.
check_precision() {
  "$py" - "$@" <<'PY' || fail "$1/report.json: precision fields"
import json, sys
folder, ran, requested = sys.argv[1:]
o = json.load(open(f"{folder}/report.json"))['options']
assert o['precision_requested'] == requested, o['precision_requested']
assert o['precision'] in ran.split('|'), (o['precision'], ran)
PY
}

"$meshinv" reconstruct "${fast[@]}" -o auto > /dev/null 2> err.txt ||
  fail "reconstruct (auto) exited $?: $(cat err.txt)"
check_precision auto 'fp32|bf16' auto  # auto: bf16 where the CPU has it, else fp32
"$meshinv" reconstruct "${fast[@]}" --precision fp32 -o fp32 > /dev/null 2> err.txt ||
  fail "reconstruct --precision fp32 exited $?: $(cat err.txt)"
check_precision fp32 fp32 fp32

if "$meshinv" reconstruct "${fast[@]}" --precision bf16 -o bf16 > /dev/null 2> err.txt; then
  check_precision bf16 bf16 bf16
elif grep -q "no AVX512_BF16 products" err.txt; then
  echo "SKIP: --precision bf16 run: $(cat err.txt)"
  [ ! -e bf16 ] || fail "the refused bf16 run wrote bf16/"
else
  fail "reconstruct --precision bf16 exited non-zero: $(cat err.txt)"
fi

expect_error "option --precision: .*expected fp32, bf16 or auto" \
  reconstruct "${fast[@]}" --precision fp16 -o bad
expect_error "option --precision: .*expected fp32, bf16 or auto" \
  evaluate nothere.csv --precision fp16 -o bad
expect_error "--precision does not apply to --no-prior" \
  reconstruct "$photo.png" --mask "${photo}_mask.png" --no-prior --precision fp32 -o bad
"$meshinv" evaluate --help | grep -q -- "--precision" || fail "evaluate --help lacks --precision"

[ "$failures" = 0 ] || exit 1
echo "reconstruct --precision: all checks passed"
