#!/usr/bin/env bash
# F16's staged-name messages (OUT06, OUT08, OUT29, OUT35): when the temporary file an output is
# written under cannot be written, the error names the user's path, never the temporary one.
# Usage: f16_temporary_names.sh MESHINV SCRATCH
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../cli/cli_checks.sh"
source "$here/fault_checks.sh"
meshinv=$1
scratch=$2/faults_f16
rm -rf "$scratch" && mkdir -p "$scratch/views" && cd "$scratch" || exit 1
"$meshinv" template -o sphere.obj > /dev/null 2> err.txt || fail "template: $(cat err.txt)"
echo '{"scale": 0.8, "translation": [0, 0], "rotation": [1, 0, 0, 0]}' > camera.json

# The temporary name of views/v.png for the process about to run (its pid survives the exec) is
# taken by a folder, so writing it fails.
"$py" -c 'import os, re, socket, sys
host = re.sub(r"[^A-Za-z0-9._]", "_", socket.gethostname())
os.mkdir("views/.v-0.partial-%s-%d.png" % (host, os.getpid()))
os.mkdir("views/.v.partial-%d-0.png" % os.getpid())  # the name before host+pid names
os.execvp(sys.argv[1], sys.argv[1:])' "$meshinv" render sphere.obj --camera camera.json --size 32 \
  -o views/v.png > /dev/null 2> err.txt && fail "render into a blocked temporary name succeeded"
grep -q "views/v.png" err.txt || fail "the error does not name views/v.png: $(cat err.txt)"
grep -q "partial" err.txt && fail "the error names a temporary file: $(cat err.txt)"
[ ! -e views/v.png ] || fail "views/v.png written"

[ "$failures" = 0 ] || exit 1
echo "f16 temporary names: all checks passed"
