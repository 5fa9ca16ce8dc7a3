#!/bin/sh
# runStudy.sh SOURCE_DIR BUILD_DIR TUTORIAL WORK_DIR END_TIME: run a study tutorial (a case whose
# Allrun clones another case several times and tabulates their run-out, e.g. landslide/pgaSweep)
# in a copy, with every sub-case cut at END_TIME seconds of simulated time (PERISLIDE_END_TIME).
# Checks what a study promises instead of runTutorial.sh's particles and VTK of the case itself:
# postProcessing/runoutTable/runoutTable.dat has one row per case of system/tabulateRunoutDict, in
# its order, each naming a sub-case that ran to END_TIME and wrote its run-out summary and VTK
# series; the figure is there where gnuplot is; Allclean removes the sub-cases and the table.
set -eu
src=$1; build=$2; tutorial=$3; work=$4; endTime=$5
name=$(basename "$tutorial")
export PERISLIDE_BUILD_DIR=$build PERISLIDE_DIR=$src
. "$src/etc/bashrc"
rm -rf "${work:?}/$name"
mkdir -p "$work"
pdCloneCase "$src/tutorials/$tutorial" "$work/$name"
cd "$work/$name"
export PERISLIDE_END_TIME=$endTime
./Allrun

fail() { echo "runStudy: $tutorial: $*" >&2; exit 1; }
table=postProcessing/runoutTable/runoutTable.dat
[ -s "$table" ] || fail "did not write $table"
# The case folders the dictionary lists, in order: the first word of each "(folder value)" line.
expected=$(sed -n 's|^[[:space:]]*([[:space:]]*\([^[:space:]()]*\)[[:space:]].*|\1|p' system/tabulateRunoutDict)
[ -n "$expected" ] || fail "no (folder value) lines in system/tabulateRunoutDict"
found=$(awk '!/^#/ && NF { print $5 }' "$table")
[ "$expected" = "$found" ] || fail "$table lists the cases '$(echo $found)', expected '$(echo $expected)'"
# Each row's parameter value is the dictionary's for that case (the second word of its line), or,
# for `particleCount`, the number of particles the sub-case was built with (constant/particles).
values=$(sed -n 's|^[[:space:]]*([[:space:]]*[^[:space:]()]*[[:space:]][[:space:]]*\([^[:space:]()]*\)[[:space:]]*).*|\1|p' system/tabulateRunoutDict)
wanted=""
set -- $values
for folder in $expected; do
    value=$1; shift
    if [ "$value" = particleCount ]; then
        value=$(sed -n '/^[0-9][0-9]*$/{p;q}' "$folder/constant/particles/positions")
    fi
    wanted="$wanted $value"
done
foundValues=$(awk '!/^#/ && NF { print $1 }' "$table")
awk -v a="$wanted" -v b="$(echo $foundValues)" 'BEGIN { n = split(a, x); m = split(b, y); if (n != m) exit 1;
    for (i = 1; i <= n; ++i) if (x[i] + 0 != y[i] + 0) exit 1 }' ||
    fail "$table has the parameter values '$(echo $foundValues)', expected '$(echo $wanted)'"
for folder in $expected; do
    [ -s "$folder/postProcessing/runout/runoutSummary" ] || fail "$folder has no run-out summary"
    ls "$folder"/VTK/*.pvd > /dev/null 2>&1 || fail "$folder has no VTK series"
done
# Every sub-case honoured PERISLIDE_END_TIME: its final time is END_TIME, to within one time step
# (the solver runs round(END_TIME / deltaT) steps; the studies' deltaT are 1.1e-3 to 2.4e-3 s,
# their full runs end at 12 s or later).
awk -v t="$endTime" '!/^#/ && NF { d = $4 - t; if (d < 0) d = -d; if (d > 0.005) { print "runStudy: " $5 " ends at t = " $4 " s, not " t " s"; bad = 1 } } END { exit bad }' "$table" >&2 \
    || fail "a sub-case did not stop at PERISLIDE_END_TIME"
if command -v gnuplot > /dev/null 2>&1; then
    [ -s postProcessing/runoutTable/runoutTable.png ] || fail "no runoutTable.png (gnuplot is installed)"
fi
cat "$table"

./Allclean
for folder in $expected; do [ ! -e "$folder" ] || fail "Allclean left $folder"; done
[ ! -e postProcessing ] || fail "Allclean left postProcessing/"
echo "runStudy: $tutorial OK"
