#!/bin/sh
# runsAJobArray.sh ENVFILE WORKDIR: on the cluster of the slurmCluster fixture (its SLURM_CONF in
# ENVFILE), a job array of 4 tasks, at most 2 at a time, each writing its task id to a file of its
# own; passes when sbatch --wait succeeds and the 4 files hold 0, 1, 2 and 3, and nothing else.
set -u
[ $# -eq 2 ] || { echo "usage: runsAJobArray.sh ENVFILE WORKDIR" >&2; exit 2; }
fail() { echo "runsAJobArray.sh: FAILED: $*" >&2; exit 1; }
# ctest runs a fixture's tests also when its setup was skipped: skip too, as it did.
[ -f "$1" ] || { echo "runsAJobArray.sh: SKIP: no cluster ($1 absent: Slurm_clusterStart skipped)" >&2; exit 77; }
# shellcheck disable=SC1090
. "$1"
export SLURM_CONF

work=$2
rm -rf "$work"
mkdir -p "$work" || fail "cannot create $work"
cat >"$work/task.sh" <<'JOB'
#!/bin/sh
echo "$SLURM_ARRAY_TASK_ID" >"task_$SLURM_ARRAY_TASK_ID.tmp" && mv "task_$SLURM_ARRAY_TASK_ID.tmp" "task_$SLURM_ARRAY_TASK_ID"
JOB
timeout 120 sbatch --array=0-3%2 --wait --chdir="$work" --output="$work/slurm-%A_%a.out" \
    --job-name=harnessArray "$work/task.sh" || fail "sbatch --wait exited with $?"

files=$(cd "$work" && for f in task_*; do [ -e "$f" ] && printf '%s ' "$f"; done)
[ "$files" = "task_0 task_1 task_2 task_3 " ] || fail "the tasks wrote '$files', not 'task_0 task_1 task_2 task_3 '"
for i in 0 1 2 3; do
    [ "$(cat "$work/task_$i")" = "$i" ] || fail "task_$i holds '$(cat "$work/task_$i")', not $i"
done
echo "runsAJobArray.sh: the 4 tasks of the array wrote their ids"
