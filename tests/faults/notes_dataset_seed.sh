#!/usr/bin/env bash
# The fault campaign's note on seeds (2026-12-18): `dataset render --seed -3` was accepted and
# wrapped around to the uint32 seed 4294967293. A negative seed is now an option error, before
# any file is written.
# Usage: notes_dataset_seed.sh MESHINV SCRATCH
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/notes_dataset_seed
rm -rf "$scratch" && mkdir -p "$scratch/assets" && cd "$scratch" || exit 1
expect_error "option --seed must be in \[0, 2147483647\], got -3" dataset render assets -o out --views 1 --seed -3

[ "$failures" = 0 ] && echo "dataset seed note: all checks passed"
exit $(( failures > 0 ))
