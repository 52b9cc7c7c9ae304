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
