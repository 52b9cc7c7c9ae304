#!/usr/bin/env bash
# F12 (main's classification): an output folder that cannot be created (a file is in its path) is
# the user's error for generate, evaluate, pseudogt and train: exit 1 with "error:" and the path,
# never "internal error" (exit 3).
# Usage: f12_user_errors.sh MESHINV SCRATCH MODEL MAKE_TINY_PSEUDOGT
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../cli/cli_checks.sh"
meshinv=$1
scratch=$2/faults_f12
model=$3
make_pgt=$4
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
echo x > afile
echo 'id,split,asset,class,photo,mask,camera,gt_mesh,status,reason' > manifest.csv
"$make_pgt" pgt 128 3 > /dev/null || fail "make_tiny_pseudogt exited $?"

# expect_user_error PATH ARGS...: meshinv ARGS exits 1, naming PATH, not as an internal error.
expect_user_error() {
  local path=$1; shift
  "$meshinv" "$@" > /dev/null 2> err.txt
  local rc=$?
  [ "$rc" = 1 ] || fail "meshinv $*: exit $rc, not 1: $(cat err.txt)"
  grep -q "error: .*$path" err.txt || fail "meshinv $*: the error does not name $path: $(cat err.txt)"
  grep -q "internal error" err.txt && fail "meshinv $*: $(cat err.txt)"
}

expect_user_error afile/g generate --model "$model" --seed 1 --class 2 -o afile/g
expect_user_error afile/e evaluate manifest.csv --model "$model" --init-samples 2 --iterations 1 \
  --split all -o afile/e
expect_user_error afile/p pseudogt manifest.csv --split all --quiet -o afile/p
expect_user_error afile/w train --pseudogt pgt --batch 2 --iterations 1 --quiet \
  -o model.safetensors --work afile/w
[ "$(ls | sort | tr '\n' ' ')" = "afile err.txt manifest.csv pgt " ] || fail "left: $(ls)"

[ "$failures" = 0 ] || exit 1
echo "f12 user errors: all checks passed"
