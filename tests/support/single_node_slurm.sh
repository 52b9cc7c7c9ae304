# A single-node Slurm cluster in a scratch folder, for tests (sourced): munged with its own key
# and socket, slurmctld and slurmd on free ports, the node named by `hostname -s` at 127.0.0.1,
# proctrack/linuxproc and task/none (no cgroups: containers have none to give). Everything lives
# in the folder and the daemons are stopped by stop_single_node_slurm (call it from a trap).
#
# start_single_node_slurm DIR: exports SLURM_CONF; returns non-zero, with the reason on stderr,
# when the cluster does not come up (the caller skips then).

free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

start_single_node_slurm() {
  local dir=$1 host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  mkdir -p "$dir/state" "$dir/spool" && chmod 700 "$dir" || return 1
  head -c 1024 /dev/urandom > "$dir/munge.key" && chmod 400 "$dir/munge.key"
  munged --key-file="$dir/munge.key" --socket="$dir/munge.socket" --pid-file="$dir/munged.pid" \
    --log-file="$dir/munged.log" --seed-file="$dir/munge.seed" --force 2> "$dir/munged.err" || {
    echo "munged did not start: $(cat "$dir/munged.err" "$dir/munged.log" 2> /dev/null)" >&2
    return 1
  }
  cat > "$dir/slurm.conf" <<CONF
ClusterName=meshinvtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -c 2> "$dir/slurmctld.err" && slurmd 2> "$dir/slurmd.err" || {
    echo "slurmctld or slurmd did not start: $(cat "$dir"/slurm*.err "$dir"/slurm*.log 2> /dev/null | tail -5)" >&2
    return 1
  }
  local tries
  for tries in $(seq 40); do
    sinfo -h -o %t 2> /dev/null | grep -q '^idle' && return 0
    sleep 0.5
  done
  echo "the node did not become idle: $(sinfo 2>&1; tail -5 "$dir/slurmctld.log" "$dir/slurmd.log")" >&2
  return 1
}

stop_single_node_slurm() {
  local dir=$1 pid
  scontrol shutdown > /dev/null 2>&1
  for pid in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munged.pid"; do
    [ -s "$pid" ] && kill "$(cat "$pid")" 2> /dev/null
  done
  sleep 1
}
