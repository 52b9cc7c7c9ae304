# Shared by the evaluate fault scripts (sourced): a tiny dataset under ds/ in the current folder,
# with the campaign's bad rows added by each script beside good ones.
#   ds/car.png, ds/car_mask.png, ds/car.json: a real photo, mask and dataset camera (samples/photos)
#   ds/gt/sample.obj (+ .mtl, .png): a generated textured mesh of the bundled prior, the good rows'
#     ground truth
#   ds/manifest.csv: the header; add rows with `row id photo mask camera gt_mesh`
# Defines $model and the fast evaluate options ${fast[@]}, and uses cli_checks.sh's fail().
# Usage: make_evaluate_dataset MESHINV PROJECT_SOURCE_DIR
make_evaluate_dataset() {
  local photos=$2/samples/photos
  model=$2/samples/models/cars_small.safetensors
  mkdir -p ds || return 1
  cp "$photos"/torcs-car4-trb1_0006.png ds/car.png
  cp "$photos"/torcs-car4-trb1_0006_mask.png ds/car_mask.png
  cp "$photos"/torcs-car4-trb1_0006_camera.json ds/car.json
  "$1" generate --model "$model" --seed 3 -o ds/gt > /dev/null || fail "generate the ground truth"
  echo "id,split,asset,class,photo,mask,camera,gt_mesh,status,reason" > ds/manifest.csv
  fast=(--model "$model" --init-samples 4 --init-finalists 2 --iterations 2,2,2,2 --threads 1
        --surface-samples 500 --voxels 16 --quiet)
}

# row ID PHOTO MASK CAMERA GT_MESH: a val row of status ok (paths relative to ds/).
row() { echo "$1,val,sample,0,$2,$3,$4,$5,ok," >> ds/manifest.csv; }

# A textured OBJ tetrahedron beside the good ground truth (its material and texture), with the
# four given vertex lines: ds/gt/NAME.obj.
tetrahedron() {
  local name=$1; shift
  { echo "mtllib sample.mtl"; echo "usemtl meshinv_texture"; printf '%s\n' "$@"
    printf 'vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n'
    printf 'f 1/1 2/2 3/3\nf 1/1 4/4 2/2\nf 1/1 3/3 4/4\nf 2/2 4/4 3/3\n'; } > "ds/gt/$name.obj"
}
