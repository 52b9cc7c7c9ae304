#!/usr/bin/env bash
# Finding F11, pseudogt's part (campaign 2026-12-18, GP12): --fit-size 100000 had no upper bound;
# every item ran out of memory (reason std::bad_alloc) and the run exited 0. And the campaign's
# note: --threads -1 was accepted. Both are now option errors, before any file is written.
# Usage: f11_pseudogt_option_bounds.sh MESHINV SCRATCH
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/f11_pseudogt_option_bounds
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
cat > manifest.csv <<CSV
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
a,train,a,0,photo.png,mask.png,cam.json,,ok,
CSV
expect_error "option --fit-size must be in \[16, 1024\], got 100000" pseudogt manifest.csv -o out --fit-size 100000
expect_error "option --threads must be in \[1, 256\], got -1" pseudogt manifest.csv -o out --threads -1
expect_error "option --threads must be in \[1, 256\], got 0" pseudogt manifest.csv -o out --threads 0

[ "$failures" = 0 ] && echo "F11 pseudogt option bounds: all checks passed"
exit $(( failures > 0 ))
