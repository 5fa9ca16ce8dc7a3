#!/bin/sh
# startSlurm.sh DIR: a single-node Slurm cluster (slurmctld and slurmd of this machine, one
# partition) with its configuration, state, spool, pid files and logs under DIR, for tests.
# Prints SLURM_CONF=DIR/slurm.conf on stdout and writes the same line to DIR/slurm.env once the
# node is idle. Exit 0: the cluster is up; 77: this environment cannot host it (not root, Slurm or
# munge missing, munged does not start); 1: it should have come up and did not (the logs' last
# lines shown, the daemons left for a look). The node has PERISLIDE_SLURM_START_TIMEOUT seconds
# (30) to be idle. Daemons of an earlier run on DIR (even killed with -9, and their jobs) are
# stopped first, so it can be run again at any time; a munged already running is reused.
# stopSlurm.sh DIR stops it all.
# "a && b || skip": any step failing is the same failure.
# shellcheck disable=SC2015
set -u
script=startSlurm.sh
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=slurmCommon.sh
. "$here/slurmCommon.sh"

skip() { say "SKIP: $*"; exit 77; }
fail() { say "FAILED: $*"; tailLogs; exit 1; }

[ $# -eq 1 ] || { echo "usage: $script DIR" >&2; exit 2; }
start=$(date +%s%N)
mkdir -p "$1" || fail "cannot create $1"
dir=$(cd "$1" && pwd)
conf="$dir/slurm.conf"
timeoutS=${PERISLIDE_SLURM_START_TIMEOUT:-30}

# slurmd runs each job as its submitter and munged must read a root-managed key: only root can.
[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmctld, slurmd and munged (running as $(id -un))"
for c in slurmctld slurmd sbatch squeue sinfo scancel munged munge unmunge timeout; do
    command -v "$c" >/dev/null 2>&1 ||
        skip "$c is not installed (Debian: apt-get install slurmctld slurmd slurm-client munge)"
done
id munge >/dev/null 2>&1 || skip "there is no munge user (the munge package creates it)"

stopCluster || fail "the daemons of an earlier run on $dir do not stop"

# Munge: slurm's authentication, one daemon per machine, shared with any other cluster on it.
munging() { munge -n 2>/dev/null | unmunge >/dev/null 2>&1; }
if munging; then
    # A record of a munged that has exited since, and another one runs now: not ours to stop.
    [ "$(cat "$dir/munged.startedHere" 2>/dev/null)" = "$(cat /run/munge/munged.pid 2>/dev/null)" ] ||
        rm -f "$dir/munged.startedHere"
else
    key=/etc/munge/munge.key
    if [ ! -s "$key" ]; then
        say "creating $key"
        mkdir -p /etc/munge && chown munge:munge /etc/munge && chmod 700 /etc/munge &&
            (umask 077 && head -c 1024 /dev/urandom >"$key.tmp") &&
            chown munge:munge "$key.tmp" && chmod 400 "$key.tmp" && mv "$key.tmp" "$key" ||
            skip "cannot create $key"
    fi
    mkdir -p /run/munge /var/log/munge /var/lib/munge &&
        chown munge:munge /run/munge /var/log/munge /var/lib/munge && chmod 755 /run/munge ||
        skip "cannot prepare munge's folders /run/munge, /var/log/munge, /var/lib/munge"
    # A munged killed with -9 leaves its socket and pid file, on which a new one refuses to start.
    if [ -f /run/munge/munged.pid ] && ! alive "$(cat /run/munge/munged.pid)"; then
        rm -f /run/munge/munged.pid /run/munge/munge.socket.2 /run/munge/munge.socket.2.lock
    fi
    say "starting munged"
    if command -v runuser >/dev/null 2>&1; then
        runuser -u munge -- munged >"$dir/munged.out" 2>&1
    else
        su -s /bin/sh munge -c munged >"$dir/munged.out" 2>&1
    fi
    i=0
    while ! munging; do
        [ $i -ge 50 ] && { cat "$dir/munged.out" >&2; tail -n 5 /var/log/munge/munged.log >&2 2>/dev/null
                           skip "munged does not start (see above)"; }
        sleep 0.1
        i=$((i + 1))
    done
    # Recorded so that stopSlurm.sh stops only a munged that this script started.
    cat /run/munge/munged.pid >"$dir/munged.startedHere" 2>/dev/null
fi

# Ports: the first free pair from one that depends on DIR, so that two build trees' clusters on
# one machine do not meet.
listening() {
    hex=$(printf '%04X' "$1")
    cat /proc/net/tcp /proc/net/tcp6 2>/dev/null | awk -v p=":$hex" '$2 ~ p"$" && $4 == "0A"' | grep -q .
}
port=$((6817 + $(echo "$dir" | cksum | cut -d' ' -f1) % 400 * 2))
while listening $port || listening $((port + 1)); do port=$((port + 2)); done

host=$(hostname -s)
cpus=$(nproc)
# slurmd drains a node that has less memory than configured: a bit below what is available.
memory=$(awk '/^MemAvailable:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)

rm -rf "$dir/state" "$dir/spool" "$dir/log"
mkdir -p "$dir/state" "$dir/spool" "$dir/log" || fail "cannot create folders in $dir"
cat >"$conf.tmp" <<CONF
# Written by startSlurm.sh: a single-node test cluster whose files all lie in $dir.
ClusterName=perislidetest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MailProg=/bin/true
# Jobs started as soon as they are submitted or a slot frees (the default waits up to 3 s).
SchedulerParameters=batch_sched_delay=0
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
mv "$conf.tmp" "$conf" || fail "cannot write $conf"

slurmctld -f "$conf" -c >"$dir/log/slurmctld.out" 2>&1 || fail "slurmctld -f $conf exited with $?"
slurmd -f "$conf" >"$dir/log/slurmd.out" 2>&1 || fail "slurmd -f $conf exited with $?"

i=0
state=""
while [ $i -lt $((timeoutS * 10)) ]; do
    state=$(SLURM_CONF="$conf" timeout 5 sinfo -h -n "$host" -o %T 2>/dev/null)
    [ "$state" = idle ] && break
    # Every 2 s: a daemon that died will not come back.
    if [ $((i % 20)) -eq 19 ]; then
        [ -n "$(ourPids slurmctld)" ] || fail "slurmctld died"
        [ -n "$(ourPids slurmd)" ] || fail "slurmd died"
    fi
    sleep 0.1
    i=$((i + 1))
done
[ "$state" = idle ] ||
    fail "node $host is not idle after ${timeoutS} s (sinfo says '${state:-nothing}'); logs under $dir/log"

echo "SLURM_CONF=$conf" >"$dir/slurm.env.tmp" && mv "$dir/slurm.env.tmp" "$dir/slurm.env" ||
    fail "cannot write $dir/slurm.env"
elapsed=$((($(date +%s%N) - start) / 1000000))
say "node $host idle after $((elapsed / 1000)).$(printf '%03d' $((elapsed % 1000))) s (ports $port, $((port + 1)))"
echo "SLURM_CONF=$conf"
