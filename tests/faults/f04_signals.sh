#!/usr/bin/env bash
# F4: SIGINT/SIGTERM mid-inversion leave nothing (no output folder, no staging folder) and exit
# 130/143 after "cancelled"; an earlier run in the folder stays intact; the staging folder a dead
# process of this host left is swept by the next run, another host's and a live process's kept.
# Usage: f04_signals.sh MESHINV SCRATCH MODEL
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../cli/cli_checks.sh"
source "$here/fault_checks.sh"
meshinv=$1
scratch=$2/faults_f04
model=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
make_sample_photo "$model"

# interrupt SIGNAL FOLDER: a long reconstruction into FOLDER, sent SIGNAL once it is optimising;
# sets rc.
interrupt() {
  local signal=$1 out=$2
  rm -f progress.txt
  "${default_signals[@]}" "$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png \
    --model "$model" --class 2 --init-samples 4 --init-finalists 2 --iterations 5000,5000,5000,5000 \
    --threads 1 --json-progress -o "$out" > progress.txt 2> err.txt &
  local pid=$!
  for _ in $(seq 1 600); do
    grep -q '"stage 1"' progress.txt 2> /dev/null && break
    sleep 0.1
  done
  kill -"$signal" "$pid"
  wait "$pid"
  rc=$?
}

interrupt INT n1/n2/out
[ "$rc" = 130 ] || fail "SIGINT: exit $rc, not 130: $(cat err.txt)"
grep -q "meshinv reconstruct: cancelled" err.txt || fail "SIGINT: no 'cancelled': $(cat err.txt)"
[ ! -e n1 ] || fail "SIGINT left $(find n1)"

reconstruct_into kept || fail "reconstruct into kept: $(cat err.txt)"
before=$(tree kept)
interrupt TERM kept
[ "$rc" = 143 ] || fail "SIGTERM: exit $rc, not 143: $(cat err.txt)"
grep -q "meshinv reconstruct: cancelled" err.txt || fail "SIGTERM: no 'cancelled': $(cat err.txt)"
[ "$(tree kept)" = "$before" ] || fail "SIGTERM changed the earlier run in kept/"
[ -z "$(ls -A | grep partial)" ] || fail "SIGTERM left $(ls -A | grep partial)"

# Staging folders of processes that died without unwinding (SIGKILL, libgomp's exit).
host=$(host_tag)
dead=$(dead_pid)
mkdir -p ".out.reconstruct-partial-$host-$dead" "out/.reconstruct-partial-$host-$dead" \
  ".other.reconstruct-partial-$host-$dead" ".out.reconstruct-partial-$host-$$" \
  ".out.reconstruct-partial-othernode-$dead"
echo half > ".out.reconstruct-partial-$host-$dead/mesh.obj"
echo half > "inputs/.photo_copy.partial-$host-$dead.png"
echo live > "inputs/.photo_copy.partial-$host-$$.png"
reconstruct_into out || fail "reconstruct after a dead run: $(cat err.txt)"
[ -s out/report.json ] || fail "out/report.json missing"
for gone in ".out.reconstruct-partial-$host-$dead" "out/.reconstruct-partial-$host-$dead" \
  ".other.reconstruct-partial-$host-$dead"; do
  [ ! -e "$gone" ] || fail "the dead process's $gone was not swept"
done
for kept in ".out.reconstruct-partial-$host-$$" ".out.reconstruct-partial-othernode-$dead"; do
  [ -d "$kept" ] || fail "$kept (a live process's or another host's) was removed"
done

# StagedOutput's temporary files: a render into inputs/ sweeps the dead one, keeps the live one.
"$meshinv" render inputs/sample/sample.obj --camera inputs/camera.json --size 32 \
  -o inputs/photo_copy.png > /dev/null 2> err.txt || fail "render: $(cat err.txt)"
[ ! -e "inputs/.photo_copy.partial-$host-$dead.png" ] || fail "render kept a dead temporary"
[ -e "inputs/.photo_copy.partial-$host-$$.png" ] || fail "render removed a live temporary"

[ "$failures" = 0 ] || exit 1
echo "f04 signals: all checks passed"
