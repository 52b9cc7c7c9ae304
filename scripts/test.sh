#!/usr/bin/env bash
# Builds meshinv (if needed) and runs the whole test suite with ctest.
# Usage: scripts/test.sh [build-dir]          (after scripts/setup.sh)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-"$repo/build"}
[ -f "$build_dir/CMakeCache.txt" ] || cmake -S "$repo" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j2
ctest --test-dir "$build_dir" --output-on-failure -j2
