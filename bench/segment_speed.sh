#!/usr/bin/env bash
# IS-Net on a 1024² photo, ours against ONNX Runtime in the same session (docs/performance.md):
# the real model's network input is made from the sample photo (isnet_parity_dump --photo), then
# onnxruntime-node runs data/models/isnet.onnx (the fp16 export as shipped) RUNS times, then
# segment_bench runs our converted model (cold: load + first forward with fresh buffers; warm:
# buffers kept), with OpenMP's default and its passive waiting, then ONNX Runtime again, so that a
# change in the machine's load shows. Both use 2 threads. Prints ONNX Runtime's JSON lines and Google Benchmark's table; the max |difference|
# of the two outputs comes last.
#
# Usage: bench/segment_speed.sh [BUILD_DIR] [RUNS]   (default build/, 3 runs)
# Needs scripts/fetch-segmenter.sh's data/models/ and npm once (onnxruntime-node 1.31.1 is
# installed into ${MESHINV_CACHE:-~/.cache/meshinv}/onnxruntime-node, not into the project).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$repo/build"}
runs=${2:-3}
models=$repo/data/models
[ -f "$models/isnet.onnx" ] && [ -f "$models/isnet.safetensors" ] ||
  { echo "segment_speed: no model in $models: run scripts/fetch-segmenter.sh" >&2; exit 1; }
ort=${MESHINV_CACHE:-"${XDG_CACHE_HOME:-$HOME/.cache}/meshinv"}/onnxruntime-node
if [ ! -f "$ort/node_modules/onnxruntime-node/package.json" ]; then
  # The package's post-install fetches from a host this machine cannot reach; the npm tarball
  # already carries the CPU library.
  ONNXRUNTIME_NODE_INSTALL=skip npm install --silent --no-audit --no-fund --prefix "$ort" \
    onnxruntime-node@1.31.1
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$build/tests/isnet_parity_dump" --photo "$repo/samples/photos/torcs-car4-trb1_0006.png" 1024 \
  "$scratch/input.npy"
peer() {
  NODE_PATH=$ort/node_modules node "$repo/bench/isnet_onnxruntime_peer.js" "$models/isnet.onnx" 2 \
    "$scratch/input.npy" "$scratch/onnxruntime.npy" "$runs"
}
ours() {  # ours [VAR=value]...: with OMP_WAIT_POLICY unset unless given
  env -u OMP_WAIT_POLICY "$@" OMP_NUM_THREADS=2 MESHINV_SEGMENTER="$models/isnet.safetensors" \
    "$build/bench/segment_bench" --benchmark_repetitions="$runs" --benchmark_min_time=0.01 \
    --benchmark_report_aggregates_only=false
}
peer
ours
# Passive waiting: what a shared machine needs (a spinning thread holds its core while its partner
# waits for another, docs/performance.md).
ours OMP_WAIT_POLICY=passive
peer
"$build/tests/isnet_parity_dump" "$models/isnet.safetensors" "$scratch/input.npy" "$scratch/ours.npy"
/usr/bin/python3 - "$scratch" <<'PY'
import sys
import numpy as np
ours, peer = (np.load(f"{sys.argv[1]}/{name}.npy") for name in ("ours", "onnxruntime"))
print(f"max |ours - onnxruntime| = {np.abs(ours - peer).max():.3g} on the sigmoid output")
PY
