#!/bin/sh
# stopSlurm.sh DIR: stops the cluster that startSlurm.sh DIR started (its jobs cancelled, slurmd
# and slurmctld ended, by SIGKILL after 20 s if need be). munged is stopped only if startSlurm.sh
# started it and no other slurm daemon of this machine still needs it. Exit 0 when nothing of the
# cluster is left running (also when there was nothing to stop), 1 otherwise.
set -u
script=stopSlurm.sh
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=slurmCommon.sh
. "$here/slurmCommon.sh"

[ $# -eq 1 ] || { echo "usage: $script DIR" >&2; exit 2; }
[ -d "$1" ] || exit 0
dir=$(cd "$1" && pwd)

ok=0
stopCluster || ok=1

record="$dir/munged.startedHere"
if [ -f "$record" ]; then
    pid=$(cat "$record")
    others=$(for p in /proc/[0-9]*; do
                 case $(cat "$p/comm" 2>/dev/null) in slurmctld|slurmd) alive "${p#/proc/}" && echo "${p#/proc/}" ;; esac
             done)
    if [ -n "$pid" ] && alive "$pid" && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = munged ]; then
        if [ -n "$others" ]; then
            # shellcheck disable=SC2086,SC2116
            say "leaving munged (pid $pid) running: other slurm daemons use it (pid $(echo $others))"
        else
            say "stopping munged (pid $pid), which startSlurm.sh started"
            kill -TERM "$pid" 2>/dev/null
            waitGone 10 "$pid" || { say "munged (pid $pid) does not exit"; ok=1; }
        fi
    fi
    rm -f "$record"
fi
exit $ok
