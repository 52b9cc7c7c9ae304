#!/usr/bin/env bash
# meshinv template: writes the files it names, and fails cleanly (message, non-zero exit, no
# files) on bad input. Usage: template_command.sh MESHINV_BINARY SCRATCH_DIR
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/template_command
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1

"$meshinv" template -o sphere.obj > out.txt || fail "template -o sphere.obj exited $?"
for f in sphere.obj sphere.mtl sphere.png; do [ -s "$f" ] || fail "$f missing"; done
grep -q "482 vertices, 960 faces" out.txt || fail "summary line: $(cat out.txt)"
[ "$(grep -c '^v ' sphere.obj)" = 482 ] || fail "sphere.obj vertex count"
[ "$(grep -c '^vt ' sphere.obj)" = 559 ] || fail "sphere.obj distinct UV count"
grep -q '^map_Kd sphere.png$' sphere.mtl || fail "sphere.mtl has no map_Kd sphere.png"

"$meshinv" template --rings 31 --texture-size 64 -o cars.ply > /dev/null || fail "31-ring PLY"
head -c 300 cars.ply | grep -q "element vertex 962" || fail "cars.ply vertex count"

expect_error "unknown option --ringz" template --ringz 3 -o bad.obj
expect_error "expects an integer" template --rings many -o bad.obj
expect_error "needs 2 to 1024 rings" template --rings 1 -o bad.obj
expect_error "missing required option --output" template
expect_error "no/such/folder" template -o no/such/folder/s.obj
expect_error "unsupported mesh format" template -o sphere.stl
expect_error "unknown command" frobnicate

[ "$failures" = 0 ] && echo "template command: all checks passed"
exit "$failures"
