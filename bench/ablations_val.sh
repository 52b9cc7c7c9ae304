#!/usr/bin/env bash
# The paper's ablations (Table 4: mask loss, texture loss, camera fine-tuning; Table 6: the
# spatial threshold ε_s of the Chamfer texture loss) as `meshinv evaluate` runs on the same
# dataset rows with the same seed, one variant at a time, each against the reference objective
# by `meshinv evaluate compare` (paired per item). docs/results.md quotes the output.
# Usage: bench/ablations_val.sh MESHINV MANIFEST MODEL OUT [VARIANT...]
#   VARIANT: baseline iou l1 texl1 fixedcam eps008 eps024 eps032 (default: all, in that order).
#   A variant whose OUT/<variant>/report.json exists is skipped (evaluate itself resumes a
#   half-done one), so the script can be rerun after an interruption.
set -euo pipefail
meshinv=$1 manifest=$2 model=$3 out=$4
shift 4
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(baseline iou l1 texl1 fixedcam eps008 eps024 eps032)

# The switches of each variant; everything else is evaluate's default (the dataset camera,
# seed 1234, 500 candidates, 10 finalists, 4 × 50 iterations).
variant_options() {
  case $1 in
    baseline) ;;
    iou) echo --mask-loss iou ;;
    l1) echo --mask-loss l1 ;;
    texl1) echo --texture-loss l1 ;;
    fixedcam) echo --fixed-camera ;;
    eps008) echo --spatial-threshold 0.08 ;;
    eps024) echo --spatial-threshold 0.24 ;;
    eps032) echo --spatial-threshold 0.32 ;;
    *) echo "unknown variant $1" >&2; return 1 ;;
  esac
}

mkdir -p "$out"
sha256sum "$model" > "$out/model.sha256"
for variant in "${variants[@]}"; do
  options=$(variant_options "$variant")
  if [ ! -f "$out/$variant/report.json" ]; then
    echo "$(date -u +%H:%M:%S) $variant: evaluate $options"
    # shellcheck disable=SC2086 # the options are words on purpose
    "$meshinv" evaluate "$manifest" --model "$model" --threads 2 --quiet \
      $options -o "$out/$variant" > "$out/$variant.log" 2>&1
  fi
  if [ "$variant" != baseline ] && [ -f "$out/baseline/report.json" ]; then
    "$meshinv" evaluate compare "$out/$variant" "$out/baseline" -o "$out/$variant-vs-baseline.md"
  fi
done
echo "$(date -u +%H:%M:%S) done"
