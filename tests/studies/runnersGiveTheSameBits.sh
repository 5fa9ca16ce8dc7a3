#!/bin/sh
# runnersGiveTheSameBits.sh SOURCE BUILD WORK: one small study of the seismic slope (4 members cut
# at t = 1.2 s, 0.7 s of it shaking) run three ways: one member at a time on two threads, two
# members at once on one thread each, and under mpirun with two ranks; every member's results and
# the study's statistics must be the same bits. The statistics' mean is also checked against the
# members' own summaries with python3's statistics module, an implementation independent of ours.
set -eu
testName=runnersGiveTheSameBits
. "$(dirname "$0")/studySupport.sh"
studySetUp "$1" "$2"
work=$3/sameBits
makeSmallStudies "$work" 1.2 "" oneWorker twoWorkers mpi

runStudyAs()  # NAME RUN-COMMAND...
{
    _dir=$work/$1; shift
    (cd "$_dir" && "$@" > log.run 2>&1 && pdStudy collect > log.collect) || { tail -n 30 "$_dir"/log.* >&2; fail "$_dir failed"; }
}
runStudyAs oneWorker pdStudy run -workers 1 -threads 2
runStudyAs twoWorkers pdStudy run -workers 2 -threads 1
runStudyAs mpi mpirun -np 2 pdStudy run -parallel -threads 1
grep -q "to rank 1" "$work/mpi/log.run" || fail "no member went to rank 1 (log.run: $(cat "$work/mpi/log.run"))"
sameResults "$work/oneWorker" "$work/twoWorkers"
sameResults "$work/oneWorker" "$work/mpi"

all=$(pdDictionary "$work/oneWorker/postProcessing/study/statistics" -entry all/mean -value)
values=$(for s in "$work"/oneWorker/cases/*/postProcessing/runout/runoutSummary; do pdDictionary "$s" -entry finalRunout -value; done)
if command -v python3 > /dev/null 2>&1; then
    python3 - "$all" $values <<'PY' || fail "statistics/all/mean is not the mean of the members' final run-outs ($values)"
import statistics, sys
mean, values = float(sys.argv[1]), [float(v) for v in sys.argv[2:]]
assert len(values) == 4, values
assert abs(mean - statistics.mean(values)) <= 1e-12 * abs(mean), (mean, statistics.mean(values))
assert max(values) > min(values), values
PY
else
    echo "$testName: python3 is missing: the mean is not checked against its statistics module"
fi
echo "$testName: OK (mean final run-out $all m)"
