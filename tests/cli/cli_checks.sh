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
