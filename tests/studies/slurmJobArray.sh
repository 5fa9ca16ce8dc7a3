#!/bin/sh
# slurmJobArray.sh SOURCE BUILD WORK SLURM_ENV: the small study of runnersGiveTheSameBits.sh run as
# a Slurm job array on the real single-node cluster of the slurmCluster fixture (sbatch --array,
# one member per task, waited for), then collected; its results must be the same bits as a local
# run's. A second submission after the array is done submits nothing. Skips (77) without the cluster.
set -eu
testName=slurmJobArray
[ -f "$4" ] || { echo "$testName: no Slurm cluster ($4 is missing: the slurmCluster fixture skipped)"; exit 77; }
. "$4"
export SLURM_CONF
. "$(dirname "$0")/studySupport.sh"
studySetUp "$1" "$2"
work=$3/slurmJobArray
makeSmallStudies "$work" 1.2 "" local slurm
runAndCollect "$work/local"

cd "$work/slurm"
# --export=NONE: the script must set up its own environment (as on clusters that start jobs clean).
pdStudy run -slurm -submit -wait -threads 1 -maxConcurrent 2 -timeLimit 00:10:00 -sbatchOptions --export=NONE > log.run 2>&1 ||
    fail "the job array failed: $(cat log.run; tail -n 20 slurm/*.out 2>/dev/null)"
grep -q "^#SBATCH --array=0-3%2$" slurm/pdStudy.sbatch || fail "the script's array is not 0-3%2: $(grep array slurm/pdStudy.sbatch)"
grep -q "Submitted job array [0-9]" log.run || fail "no job id in log.run"
for i in 0 1 2 3; do [ -s "slurm/member-$i.out" ] || fail "no output of array task $i"; done
pdStudy collect > log.collect || fail "collect failed: $(cat log.collect)"
sameResults "$work/local" "$work/slurm"
pdStudy run -slurm -submit -threads 1 > log.again 2>&1 || fail "the second submission failed"
grep -q "nothing to submit" log.again || fail "a finished study submitted again: $(cat log.again)"
echo "$testName: OK"
