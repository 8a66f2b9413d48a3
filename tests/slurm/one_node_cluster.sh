#!/bin/bash
# A real one-node Slurm cluster on localhost for the tests, as root and without systemd or
# cgroups: munged as the munge user, then slurmctld and slurmd from a slurm.conf generated into
# DIR (state, spool, logs and pid files there too).
#   one_node_cluster.sh start DIR    # prints nothing; DIR/slurm.conf is the SLURM_CONF to use
#   one_node_cluster.sh stop DIR
set -euo pipefail
cmd=${1:?start|stop} dir=${2:?folder}
conf=$dir/slurm.conf
node=$(hostname -s)  # slurmctld only runs on the host its SlurmctldHost names

start() {
    for tool in munged slurmctld slurmd sbatch sinfo; do
        command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || {
            echo "one_node_cluster: $tool not found: install slurm-wlm and munge (make deps does)" >&2
            exit 1
        }
    done
    mkdir -p "$dir"/{state,spool,log,run}
    # munge: its key, its folders owned by it, and the daemon running as it.
    [ -s /etc/munge/munge.key ] || /usr/sbin/mungekey --create --keyfile=/etc/munge/munge.key
    mkdir -p /run/munge /var/lib/munge /var/log/munge
    chown munge:munge /etc/munge /etc/munge/munge.key /run/munge /var/lib/munge /var/log/munge
    chmod 0700 /etc/munge /var/lib/munge /var/log/munge
    chmod 0600 /etc/munge/munge.key
    if ! pgrep -x munged >/dev/null; then
        runuser -u munge -- /usr/sbin/munged
        touch "$dir/run/munged.ours"
    fi
    cat >"$conf" <<CONF
ClusterName=ov9dtest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1024 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
    /usr/sbin/slurmctld -f "$conf"
    # slurmd's "can not load PMIx library" error is harmless here.
    /usr/sbin/slurmd -f "$conf"
    for _ in $(seq 1 60); do
        state=$(SLURM_CONF=$conf sinfo -h -n "$node" -o %T 2>/dev/null || true)
        [ "$state" = idle ] && return 0
        sleep 1
    done
    echo "one_node_cluster: the node did not come up (state '$state'); logs in $dir/log" >&2
    tail -n 20 "$dir"/log/*.log >&2 || true
    exit 1
}

stop() {
    for daemon in slurmd slurmctld; do
        pidfile=$dir/run/$daemon.pid
        [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
    done
    sleep 1
    if [ -e "$dir/run/munged.ours" ] && [ -s /run/munge/munged.pid ]; then
        kill "$(cat /run/munge/munged.pid)" 2>/dev/null || true
        rm -f "$dir/run/munged.ours"
    fi
}

"$cmd"
