#!/usr/bin/env bash
# F10: generate wrote an all-NaN mesh with exit 0 for a model with negative batch-norm running
# variances, for fc weights of 3e38 and for a code of 1e30. Now the first is refused at load, the
# code at read, and an output that overflows anyway is refused naming the model; nothing written.
# Usage: f10_nonfinite_generator.sh MESHINV_BINARY SCRATCH_DIR MODEL
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../cli/cli_checks.sh"
meshinv=$1
scratch=$2/faults_f10
model=$3
rm -rf "$scratch" && mkdir -p "$scratch/in" && cd "$scratch" || exit 1
inputs() { python3 "$here/fault_inputs.py" "$@" || fail "fault_inputs.py $*"; }

inputs model "$model" in/neg_running_var.safetensors --fill running_var=-1
inputs model "$model" in/huge_weights.safetensors --fill fc.weight=3e38
dim=$(python3 -c "import json,struct,sys; f=open(sys.argv[1],'rb'); n=struct.unpack('<Q',f.read(8))[0]; print(json.loads(f.read(n))['__metadata__']['latent_dim'])" "$model")
inputs npy-values 1e30 "$dim" in/z_huge.npy
inputs npy-values 0.5 "$dim" in/z_half.npy

"$meshinv" generate --model "$model" --z in/z_half.npy -o good > /dev/null || fail "generate a good sample"
grep -q -m1 '^v [-0-9]' good/sample.obj || fail "the good sample has no finite vertex"
rm -rf good

expect_error "in/neg_running_var.safetensors: tensor blk1.norm1.*running_var has a negative variance" \
  generate --model in/neg_running_var.safetensors --seed 1 -o out
expect_error "in/huge_weights.safetensors: the generator's output is not finite for the code of --seed 1" \
  generate --model in/huge_weights.safetensors --seed 1 -o out
expect_error "in/z_huge.npy: latent code component 0 is outside \[-1000, 1000\]" \
  generate --model "$model" --z in/z_huge.npy -o out

[ "$failures" = 0 ] && echo "f10 non-finite generator: all checks passed"
exit "$failures"
