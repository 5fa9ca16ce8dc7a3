#!/bin/sh
# A typo in a dictionary: blockParticles must exit non-zero, name file:line and the key, and leave
# the particles already written untouched.
set -u
src=$1; build=$2; work=$3
export PERISLIDE_BUILD_DIR=$build PERISLIDE_DIR=$src
. "$src/etc/bashrc"
case=$work/badInput
rm -rf "$case"
pdCloneCase "$src/tutorials/landslide/seismicSlope" "$case" >/dev/null
cd "$case"
blockParticles > log.good 2>&1 || { echo "the tutorial dictionary itself failed"; cat log.good; exit 1; }
before=$(cksum constant/particles/positions)

latticeLine=$(grep -n '^lattice square;' system/blockParticlesDict | cut -d: -f1)
dxLine=$(grep -n '^dx      0.5;' system/blockParticlesDict | cut -d: -f1)
sed -i 's/^lattice square;/latice  square;/' system/blockParticlesDict
if blockParticles > log.bad 2>&1; then echo "blockParticles accepted the typo 'latice'"; exit 1; fi
grep -q "system/blockParticlesDict:$latticeLine:1: .*'latice'" log.bad || { echo "no file:line:column for the typo:"; cat log.bad; exit 1; }
grep -q "did you mean 'lattice'" log.bad || { echo "no suggestion for the typo:"; cat log.bad; exit 1; }

sed -i 's/^latice  square;/lattice square;/; s/^dx      0.5;/dx      0.4x9;/' system/blockParticlesDict
if blockParticles > log.bad 2>&1; then echo "blockParticles accepted dx 0.4x9"; exit 1; fi
grep -q "blockParticlesDict:$dxLine:9: keyword 'dx' .*expected a number, found word '0.4x9'" log.bad || { echo "bad number not reported:"; cat log.bad; exit 1; }

[ "$(cksum constant/particles/positions)" = "$before" ] || { echo "a failed run changed constant/particles"; exit 1; }
echo "badInput: OK"
