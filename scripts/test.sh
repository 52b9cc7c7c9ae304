#!/usr/bin/env bash
# Builds meshinv (if needed) and runs the whole test suite with ctest.
# Usage: scripts/test.sh [build-dir]          (after scripts/setup.sh)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-"$repo/build"}
[ -f "$build_dir/CMakeCache.txt" ] || cmake -S "$repo" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
# The small real-asset packages the asset tests use (cached in the gitignored data/assets/;
# TORCS, 333 MB, stays optional: scripts/fetch-assets.sh fetches everything).
"$repo/scripts/fetch-assets.sh" --only trigger-rally-data --only assimp-testmodels --only darknet \
  || echo "test: could not fetch the assets; the asset tests will be skipped" >&2
cmake --build "$build_dir" -j2
ctest --test-dir "$build_dir" --output-on-failure -j2
