# Functions shared by startSlurm.sh and stopSlurm.sh (POSIX sh, sourced). The cluster of folder
# $dir is the slurmctld and slurmd started with "-f $dir/slurm.conf": a process is recognised by
# that argument, not only by its pid file, since a pid file may outlive its daemon (kill -9) and
# its pid be reused by another process.
# Lists of pids are split on purpose ($pids), and joined on one line by $(echo $pids); $script
# and $dir are the sourcing script's.
# shellcheck disable=SC2086,SC2116,SC2154

# The daemons live in /usr/sbin, which a non-login shell's PATH may lack.
PATH="/usr/sbin:/sbin:$PATH"
export PATH

say() { echo "$script: $*" >&2; }

# alive PID: the process exists and is not a zombie.
alive() {
    [ -r "/proc/$1/stat" ] || return 1
    state=$(sed 's/^.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f1)
    [ -n "$state" ] && [ "$state" != Z ]
}

# ourPids NAME: the pids of the processes NAME (slurmctld, slurmd) of this cluster.
ourPids() {
    for p in /proc/[0-9]*; do
        pid=${p#/proc/}
        [ "$(cat "$p/comm" 2>/dev/null)" = "$1" ] || continue
        tr '\0' '\n' <"$p/cmdline" 2>/dev/null | grep -qxF "$dir/slurm.conf" || continue
        alive "$pid" && echo "$pid"
    done
}

# waitGone SECONDS PIDS...: true when every pid has exited within SECONDS.
waitGone() {
    limit=$(($1 * 10)); shift
    i=0
    while [ $i -lt $limit ]; do
        left=""
        for pid in "$@"; do alive "$pid" && left="$left $pid"; done
        [ -z "$left" ] && return 0
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}

# stopDaemon NAME: SIGTERM, then SIGKILL after 20 s; false if it survives even that.
stopDaemon() {
    pids=$(ourPids "$1")
    [ -z "$pids" ] && return 0
    say "stopping $1 (pid $(echo $pids))"
    kill -TERM $pids 2>/dev/null
    waitGone 20 $pids && return 0
    say "$1 ignored SIGTERM for 20 s; SIGKILL"
    kill -KILL $pids 2>/dev/null
    waitGone 5 $pids && return 0
    say "$1 (pid $(echo $pids)) does not exit"
    return 1
}

# stopCluster: this cluster's jobs cancelled (slurmd leaves running jobs' slurmstepd behind when
# it stops), then its slurmd and slurmctld stopped. False if a daemon could not be stopped.
stopCluster() {
    rm -f "$dir/slurm.env"
    if [ -n "$(ourPids slurmctld)" ] && [ -f "$dir/slurm.conf" ]; then
        jobs=$(SLURM_CONF="$dir/slurm.conf" timeout 10 squeue -h -o %A 2>/dev/null | sort -u)
        if [ -n "$jobs" ]; then
                    SLURM_CONF="$dir/slurm.conf" timeout 10 scancel $jobs 2>/dev/null
            i=0
            while [ $i -lt 20 ] && [ -n "$(SLURM_CONF="$dir/slurm.conf" timeout 10 squeue -h -o %A 2>/dev/null)" ]; do
                sleep 0.5
                i=$((i + 1))
            done
        fi
    fi
    ok=0
    stopDaemon slurmd || ok=1
    stopDaemon slurmctld || ok=1
    stopSteps || ok=1
    return $ok
}

# stopSteps: the job steps whose slurmd died before they ended (slurm sets SLURM_CONF in a step's
# environment) killed with the processes they run.
stopSteps() {
    steps=$(for p in /proc/[0-9]*; do
                [ "$(cat "$p/comm" 2>/dev/null)" = slurmstepd ] || continue
                tr '\0' '\n' <"$p/environ" 2>/dev/null | grep -qxF "SLURM_CONF=$dir/slurm.conf" &&
                    echo "${p#/proc/}"
            done)
    [ -z "$steps" ] && return 0
    tree=$(ps -eo pid=,ppid= | awk -v roots="$steps" '
        BEGIN { n = split(roots, r); for (i = 1; i <= n; i++) keep[r[i]] = 1 }
        { parent[$1] = $2 }
        END {
            for (grown = 1; grown;) {
                grown = 0
                for (p in parent) if (!(p in keep) && (parent[p] in keep)) { keep[p] = 1; grown = 1 }
            }
            for (p in keep) print p
        }')
    say "killing the job steps an earlier slurmd left (pid $(echo $tree))"
    kill -KILL $tree 2>/dev/null
    waitGone 5 $tree || { say "job steps (pid $(echo $tree)) do not exit"; return 1; }
}

tailLogs() {
    for f in "$dir"/log/*; do
        [ -s "$f" ] || continue
        echo "----- last lines of $f" >&2
        tail -n 15 "$f" >&2
    done
}
