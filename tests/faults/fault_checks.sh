# Shared by the fault test scripts (sourced, after tests/cli/cli_checks.sh).
py=/usr/bin/python3
fast=(--init-samples 4 --init-finalists 2 --iterations 2,2,2,2 --threads 1)

# "${default_signals[@]}" CMD...: execs CMD with SIGINT and SIGTERM at their default actions (a
# non-interactive shell starts background jobs with SIGINT ignored); in the background, $! is then
# CMD's pid.
default_signals=("$py" -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL); signal.signal(signal.SIGTERM, signal.SIG_DFL)
os.execvp(sys.argv[1], sys.argv[1:])')

# The `<host>` of geometry/process_tag.h's `<host>-<pid>` names for this machine.
host_tag() {
  "$py" -c 'import re, socket; print(re.sub(r"[^A-Za-z0-9._]", "_", socket.gethostname()))'
}

# A pid of this host that no longer runs.
dead_pid() { sh -c 'exit 0' & local pid=$!; wait "$pid"; echo "$pid"; }

# tree FOLDER: every path under FOLDER (hidden ones too) with each file's checksum, sorted.
tree() { (cd "$1" && find . -type f -exec md5sum {} + | sort -k2; find . | sort); }

# reconstruct_into FOLDER [ARGS...]: a fast reconstruction of inputs/photo.png into FOLDER.
reconstruct_into() {
  local out=$1; shift
  "$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png --model "$model" --class 2 \
    "${fast[@]}" --quiet "$@" -o "$out" 2> err.txt
}
