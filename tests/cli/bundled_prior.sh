#!/usr/bin/env bash
# The bundled prior (samples/models/cars_small.safetensors, issue 8) is found without --model
# (the default-model lookup of the README's first command), loads as the small car configuration,
# and reconstructs a held-out car of samples/photos/ to a mask IoU that only a car-shaped prior
# reaches from the sphere.
# Usage: bundled_prior.sh MESHINV SCRATCH SOURCE_DIR
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/bundled_prior
source_dir=$3
photos=$source_dir/samples/photos
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
unset MESHINV_MODEL

# Run from the source tree so the lookup falls back to its samples/models/.
(cd "$source_dir" && "$meshinv" reconstruct "$photos/torcs-car4-trb1_0006.png" \
  --mask "$photos/torcs-car4-trb1_0006_mask.png" --init-samples 50 --iterations 20,10 --quiet \
  -o "$scratch/car") > out.txt 2> err.txt || fail "reconstruct with the bundled prior exited $?: $(cat err.txt)"
/usr/bin/python3 - <<'PY' || fail "report.json of the bundled-prior reconstruction"
import json
r = json.load(open("car/report.json"))
model = r["model"]
assert model["path"].endswith("samples/models/cars_small.safetensors"), model
assert model["latent_dim"] == 32 and model["texture_resolution"] == 128, model
assert model["class_count"] == 0, model
assert r["mask_iou"] > 0.7, r["mask_iou"]
print("mask IoU", r["mask_iou"])
PY
[ "$(grep -c '^v ' car/mesh.obj)" = 962 ] || fail "mesh.obj is not the 31-ring car template"
[ "$failures" = 0 ] || exit 1
echo "bundled prior: all checks passed"
