#!/usr/bin/env bash
# The torchvision converters (tools/convert_vgg.py, tools/convert_inception.py) refuse a state dict
# with a missing, misshapen, non-finite or unexpected entry: a message naming the entry and the
# input file, a non-zero exit, and no output file.
# Usage: converter_errors.sh PYTHON SOURCE_DIR SCRATCH VGG19.pth INCEPTION_V3.pth
set -u
python=$1 source_dir=$2 scratch=$3/converter_errors vgg=$4 inception=$5
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1

"$python" - "$vgg" "$inception" <<'PY' || { echo "FAIL: could not write the bad state dicts"; exit 1; }
import sys, torch
vgg = torch.load(sys.argv[1], map_location="cpu")
inception = torch.load(sys.argv[2], map_location="cpu")
missing = dict(vgg); del missing["features.5.weight"]
torch.save(missing, "vgg_missing.pth")
shape = dict(vgg); shape["features.2.bias"] = torch.zeros(65)
torch.save(shape, "vgg_shape.pth")
nan = dict(vgg); nan["features.0.weight"] = vgg["features.0.weight"].clone(); nan["features.0.weight"][0, 0, 0, 0] = float("nan")
torch.save(nan, "vgg_nan.pth")
extra = dict(inception); extra["Mixed_8a.conv.weight"] = torch.zeros(1)
torch.save(extra, "inception_extra.pth")
torch.save(vgg, "vgg_as_inception.pth")
PY

# expect_refusal TOOL INPUT PATTERN
expect_refusal() {
  "$python" "$source_dir/tools/$1" "$2" out.safetensors > /dev/null 2> err.txt && fail "$1 $2 succeeded"
  grep -q -- "$2: $3" err.txt || fail "$1 $2: stderr lacks '$2: $3': $(cat err.txt)"
  [ ! -e out.safetensors ] || { fail "$1 $2 wrote out.safetensors"; rm -f out.safetensors; }
  [ -z "$(ls -A | grep -v '\.pth$\|^err.txt$')" ] || fail "$1 $2 left files: $(ls -A)"
}
expect_refusal convert_vgg.py vgg_missing.pth "state dict has no features.5.weight (not a torchvision vgg19?)"
expect_refusal convert_vgg.py vgg_shape.pth "features.2.bias has shape (65,), expected (64,)"
expect_refusal convert_vgg.py vgg_nan.pth "features.0.weight holds non-finite values"
expect_refusal convert_inception.py inception_extra.pth "unexpected entry Mixed_8a.conv.weight"
expect_refusal convert_inception.py vgg_as_inception.pth "state dict has no Conv2d_1a_3x3.conv.weight (not a torchvision inception_v3?)"

[ "$failures" = 0 ] && echo "converter errors: all checks passed"
exit "$failures"
