#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer: configures its own build
# folder (build-sanitize/: MESHINV_SANITIZE=ON, RelWithDebInfo, no benchmarks; the MeshLab plugin
# is left out, a sanitized module cannot load into MeshLab), builds it and runs ctest there. A
# sanitizer report ends the program that triggered it (-fno-sanitize-recover), so its test fails.
# Run it before landing changes to the file readers and writers (geometry/*_io, camera_json, npy,
# core/nn/safetensors, the model file, staging and atomic output) and to the renderer's or the
# networks' buffers, and before each release (README.md, "Sanitizer build").
# Usage: scripts/test-sanitized.sh [ctest arguments]   e.g. -R 'unit: |faults: |cli: '
# Environment: MESHINV_SANITIZE_BUILD_DIR (default build-sanitize), JOBS (default 2).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${MESHINV_SANITIZE_BUILD_DIR:-"$repo/build-sanitize"}
jobs=${JOBS:-2}
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$repo" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMESHINV_SANITIZE=ON \
  -DMESHINV_BUILD_BENCHMARKS=OFF "${launcher[@]}"
cmake --build "$build_dir" -j"$jobs"
# Stack traces for undefined behaviour; leak checking stays on (ASan's default).
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" "$@"
