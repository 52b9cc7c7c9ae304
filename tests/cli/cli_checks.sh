# Shared by the CLI test scripts (sourced): a failure counter and the bad-input check.
# Needs $meshinv (the binary) and runs in the script's scratch folder.
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_error "pattern" args...: meshinv exits non-zero, stderr holds the pattern, and no file
# appears in the folder (nothing half-written).
expect_error() {
  local pattern=$1; shift
  local before; before=$(ls | sort)
  if "$meshinv" "$@" > /dev/null 2> err.txt; then fail "meshinv $* succeeded"; fi
  grep -q -- "$pattern" err.txt || fail "meshinv $*: stderr lacks '$pattern': $(cat err.txt)"
  [ "$(ls | grep -v err.txt | sort)" = "$(echo "$before" | grep -v err.txt)" ] || fail "meshinv $* left files"
}

# make_sample_photo MODEL: inputs/ with a sample of MODEL (seed 3, class 2) as inputs/sample/,
# rendered from a known camera (inputs/camera.json) into inputs/photo.png + mask.png, and from a
# camera that puts it off-screen (inputs/far.json) into inputs/empty.png + empty_mask.png.
# Defines render ARGS...: render the sample.
make_sample_photo() {
  mkdir -p inputs
  "$meshinv" generate --model "$1" --seed 3 --class 2 -o inputs/sample > /dev/null || fail "generate"
  cat > inputs/camera.json <<'JSON'
{"scale": 0.6, "translation": [0.05, -0.03], "rotation": [0.6124, 0.3536, -0.6124, 0.3536]}
JSON
  cat > inputs/far.json <<'JSON'
{"scale": 0.6, "translation": [5, 5], "rotation": [1, 0, 0, 0]}
JSON
  render() { "$meshinv" render inputs/sample/sample.obj "$@" > /dev/null || fail "render $*"; }
  render --camera inputs/camera.json -o inputs/photo.png --mask-out inputs/mask.png
  render --camera inputs/far.json -o inputs/empty.png --mask-out inputs/empty_mask.png
}

# render_pseudogt_pictures SIZE DATA: cars/ with three cameras (c1-c3.json), the template sphere
# (cars/template.obj) photographed from each (t_c1.png … with masks) and the CC0 chicken of DATA
# from c1 (k_c1.png): the pictures of the pseudo-GT tests' manifests, SIZE² each. Sets $chicken.
render_pseudogt_pictures() {
  local size=$1 c
  chicken=$2/real/chicken/chicken.obj
  mkdir -p cars
  camera() {  # camera NAME SCALE QW QX QY QZ
    printf '{"scale": %s, "translation": [0.02, -0.01], "rotation": [%s, %s, %s, %s]}\n' \
      "$2" "$3" "$4" "$5" "$6" > "cars/$1.json"
  }
  camera c1 0.7 0.6124 0.3536 -0.6124 0.3536
  camera c2 0.6 0.9239 0.0 0.3827 0.0
  camera c3 0.65 0.7071 0.7071 0.0 0.0
  "$meshinv" template -o cars/template.obj > /dev/null || fail "template"
  for c in c1 c2 c3; do
    "$meshinv" render cars/template.obj --camera cars/$c.json --size "$size" -o cars/t_$c.png \
      --mask-out cars/t_${c}_mask.png > /dev/null || fail "render the sphere from $c"
  done
  "$meshinv" render "$chicken" --fit --camera cars/c1.json --size "$size" -o cars/k_c1.png \
    --mask-out cars/k_c1_mask.png > /dev/null || fail "render the chicken"
}
