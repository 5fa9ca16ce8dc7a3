#!/bin/sh
# runStudyTutorial.sh SOURCE BUILD TUTORIAL WORK END_TIME SIZE MEMBERS [RECORDS]: run a study tutorial
# (tutorials/studies/*) in a copy as a user would, with PERISLIDE_STUDY_SIZE=SIZE members per group
# and every member cut at END_TIME s (PERISLIDE_END_TIME); with RECORDS (a folder of PEER .AT2
# files), the ground-motion suite is that folder's PEER records (RSN*.AT2) instead of the synthetic groups.
# Checks what the study promises: MEMBERS members made and finished, each a case that ran to
# END_TIME; the statistics dictionary counts them all; the tables and, where gnuplot is, the
# figures are there; running Allrun again runs no member again; Allclean removes what it made.
set -eu
src=$1; build=$2; tutorial=$3; work=$4; endTime=$5; size=$6; members=$7; records=${8:-}
name=$(basename "$tutorial")${records:+Records}
export PERISLIDE_BUILD_DIR=$build PERISLIDE_DIR=$src
. "$src/etc/bashrc"
fail() { echo "runStudyTutorial: $tutorial: $*" >&2; exit 1; }
rm -rf "${work:?}/$name"
mkdir -p "$work"
pdCloneCase "$src/tutorials/$tutorial" "$work/$name"
cd "$work/$name"
if [ -n "$records" ]; then
    [ -d "$records" ] || { echo "runStudyTutorial: no folder $records (../shared absent): the real-record study is skipped"; exit 77; }
    for group in $(pdDictionary system/studyDict -entry factors/motion/suite -keywords); do
        pdDictionary system/studyDict -entry "factors/motion/suite/$group" -remove
    done
    # The folder's PEER NGA-West2 records (RSN*.AT2; it holds files in other formats too).
    list=""
    for f in "$records"/RSN*.AT2; do list="$list \"$f\""; done
    pdDictionary system/studyDict -entry factors/motion/suite/records -add "($list )"
fi
export PERISLIDE_END_TIME=$endTime PERISLIDE_STUDY_SIZE=$size
./Allrun

count=$(pdDictionary studyManifest -entry nMembers -value)
[ "$count" = "$members" ] || fail "the study has $count members, expected $members"
[ "$(pdStudy status | tail -n 1)" = "$members members: $members finished, 0 running, 0 interrupted, 0 pending, 0 failed" ] ||
    fail "not every member finished: $(pdStudy status | tail -n 1)"
stats=postProcessing/study/statistics
[ "$(pdDictionary "$stats" -entry all/count -value)" = "$members" ] || fail "$stats does not count $members members"
for m in cases/*/; do
    t=$(pdDictionary "$m/postProcessing/runout/runoutSummary" -entry finalTime -value)
    awk -v t="$t" -v e="$endTime" 'BEGIN { d = t - e; if (d < 0) d = -d; exit !(d < 1e-6 * e) }' || fail "$m ends at $t s, not $endTime s (times land on those asked for)"
done
for table in members.dat groupTable.dat; do [ -s "postProcessing/study/$table" ] || fail "no postProcessing/study/$table"; done
if command -v gnuplot > /dev/null 2>&1; then
    ls postProcessing/study/*.png > /dev/null 2>&1 || fail "no figure in postProcessing/study (gnuplot is installed)"
fi
if [ -n "$records" ]; then
    crc=$(pdDictionary studyManifest -entry "members/$(ls cases | head -n 1)/inputs/motion/crc32" -value)
    [ -n "$crc" ] || fail "the manifest has no checksum of the record"
fi
./Allrun > log.again 2>&1 || fail "Allrun again failed"
grep -q "Running 0 of $members members" log.pdStudy.run || fail "Allrun again ran members again: $(head -n 20 log.pdStudy.run)"
./Allclean
for f in cases studyManifest postProcessing; do [ ! -e "$f" ] || fail "Allclean left $f"; done
echo "runStudyTutorial: $tutorial OK ($members members)"
