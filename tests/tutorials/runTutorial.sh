#!/bin/sh
# runTutorial.sh SOURCE_DIR BUILD_DIR TUTORIAL WORK_DIR [END_TIME]: clone the tutorial, run its
# Allrun, and check the outputs every tutorial promises (particles, VTK series). With END_TIME the
# solver stops there (system/controlDict endTime) and a strength-reduction search stops at a coarse
# tolerance, so that the test suite runs every stage of a long tutorial in seconds (the studies, whose cases are clones, go through runStudy.sh).
set -eu
src=$1; build=$2; tutorial=$3; work=$4; endTime=${5:-}
name=$(basename "$tutorial")
export PERISLIDE_BUILD_DIR=$build PERISLIDE_DIR=$src
. "$src/etc/bashrc"
rm -rf "$work/$name"
mkdir -p "$work"
pdCloneCase "$src/tutorials/$tutorial" "$work/$name"
cd "$work/$name"
if [ -n "$endTime" ]; then
    . "$src/etc/RunFunctions"
    if pdDictionary system/controlDict -entry endTime > /dev/null 2>&1; then setEntry system/controlDict endTime "$endTime"; fi
    # A strength-reduction search bisects to a coarse tolerance (every step of it still runs).
    if [ -f system/strengthReductionDict ]; then setEntry system/strengthReductionDict tolerance 0.2; fi
fi
./Allrun
# Every shipped slope fits its lattice: blockParticles warns of a face that the cells miss.
for log in log.blockParticles*; do
    [ -f "$log" ] || continue
    if grep -q "^Warning: region" "$log"; then grep "^Warning: region" "$log" >&2; echo "runTutorial: $tutorial's lattice misses a face ($log)" >&2; exit 1; fi
done
for f in constant/particles/cloudProperties constant/particles/positions "VTK/$name.pvd" "VTK/${name}_reference.vtu"; do
    [ -s "$f" ] || { echo "runTutorial: $tutorial did not write $f" >&2; exit 1; }
done
# Allclean leaves only the inputs.
./Allclean
[ ! -e constant/particles ] || { echo "runTutorial: Allclean left constant/particles" >&2; exit 1; }
[ ! -e VTK ] || { echo "runTutorial: Allclean left VTK/" >&2; exit 1; }
echo "runTutorial: $tutorial OK"
