#!/bin/sh
# keyVariants.sh SOURCE_DIR BUILD_DIR WORK_DIR: small cases that take the branches of the
# dictionaries the tutorials do not (a linear-elastic classic-correspondence block with a velocity
# condition and a polyline ground, 3D regions, a record file, the other random-field generators,
# slopeStability's own soil), each run for a few steps with PERISLIDE_DICTIONARY_KEYS set by the
# caller, so that tests/dictionaryKeys sees every documented key read somewhere.
set -eu
src=$1; build=$2; work=$3
export PERISLIDE_BUILD_DIR=$build PERISLIDE_DIR=$src
. "$src/etc/bashrc"
fail() { echo "keyVariants: $*" >&2; exit 1; }
[ -n "${PERISLIDE_DICTIONARY_KEYS:-}" ] || fail "PERISLIDE_DICTIONARY_KEYS is not set"
rm -rf "${work:?}" && mkdir -p "$work"
header() { printf 'FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n' "$1"; }
run() { # run LOG COMMAND...: the command's output in LOG, shown when it fails
    log=$1; shift
    "$@" > "$log" 2>&1 || { cat "$log" >&2; fail "$* failed (in $PWD)"; }
}

# A block of 12 x 4 particles: the classic correspondence model, linear elastic, a velocity
# condition and a polyline ground, two steps.
c=$work/block && mkdir -p "$c/system" "$c/constant" && cd "$c"
{ header blockParticlesDict; cat <<'EOF'
dx 0.5;
regions { block { type box; min (0 0); max (6 2); material soil; } }
sets
{
    bottom { type box; min (0 0); max (6 0.5); }
    top    { type halfSpace; point (0 1.5); normal (0 1); material soil; }
    corner { type nearestToPoint; point (6 2); count 2; }
    left   { type nearEdge; points ((0 0) (0 2)); distance 0.3; }
}
EOF
} > system/blockParticlesDict
{ header materialProperties; echo 'model linearElastic; rho 2000; E 2e7; nu 0.3;'; } > constant/materialProperties
{ header peridynamicProperties; echo 'horizonFactor 3; formulation correspondence; stabilisation { type silling2017; coefficient 0.1; }'; } > constant/peridynamicProperties
{ header g; echo 'dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);'; } > constant/g
{ header controlDict; cat <<'EOF'
deltaT 1e-4;
endTime 2e-4;
writeInterval 2;
boundaryConditions
{
    pushed { set top; type velocity; value (0.01 0 0); }
    base   { set bottom; type fixed; }
}
rigidGround { type polyline; points ((-1 0) (3 0) (7 -0.5)); friction 0.3; }
EOF
} > system/controlDict
run log.blockParticles blockParticles
run log.pdFoam pdFoam

# The same block in Drucker-Prager with the over-nonlocal softening, bond-associated, two steps.
n=$work/blockNonlocal && rm -rf "$n" && mkdir -p "$n/constant" && cp -r system "$n/" && cp -r constant/g constant/particles "$n/constant/" && cd "$n"
{ header materialProperties; echo 'model druckerPrager; rho 2000; E 2e7; nu 0.3; cohesion 1e4; frictionAngle 30; dilationAngle 0; cone planeStrain; softeningDisplacement 0.1; residualCohesion 5e3; nonlocalSoftening { averaging family; weight 2; }'; } > constant/materialProperties
{ header peridynamicProperties; echo 'horizon 1.5;'; } > constant/peridynamicProperties
run log.pdFoam pdFoam
cd "$c"

# slopeStability with the soil of its own dictionary (the block's material is linear elastic).
{ header slopeStabilityDict; echo 'soil { cohesion 1e4; frictionAngle 30; density 2000; g 9.81; } seismic { searchSeismicCircle true; newmarkCircle static; sliding downslope; shakingStart 0; }'; } > system/slopeStabilityDict
run log.slopeStability slopeStability

# The random-field generators the tutorials do not use, with a truncation and a second field.
for generator in cholesky KarhunenLoeve spectral; do
    { header setCohesionFieldDict; cat <<EOF
mode random; distribution logNormal; mean 1e4; CoV 0.3; seed 1;
truncation { lower 1e3; upper 1e5; }
correlation { model whittleMatern; scales (2 1); nu 1.5; }
generator $generator;
crossCorrelatedField { field frictionAngle; units deg; distribution normal; mean 30; CoV 0.1; coefficient -0.5; }
EOF
    } > system/setCohesionFieldDict
    run "log.setCohesionField.$generator" setCohesionField
done

# Regions in 3D: an extruded polygon by thickness and by z.
for extent in "thickness 1;" "z (0 1);"; do
    c=$work/block3D && rm -rf "$c" && mkdir -p "$c/system" && cd "$c"
    { header blockParticlesDict; echo "dx 0.5; dimension 3; regions { prism { type extrudedPolygon; vertices ((0 0) (2 0) (0 1)); $extent material soil; } }"; } > system/blockParticlesDict
    run log.blockParticles blockParticles
done

# A record read from files: two columns in cm/s^2 with a header, its orthogonal partner (PEER), scaled to
# a PGV; then the same motion as a value list of velocities.
c=$work/record && mkdir -p "$c/system" && cd "$c"
awk 'BEGIN { print "# time (s)  acceleration (cm/s^2)"; for (i = 0; i < 400; i++) printf "%.3f %.6f\n", i * 0.01, 50 * sin(6.283 * 1.5 * i * 0.01) }' > motion.txt
mkdir -p peer
awk 'BEGIN { print "PEER NGA STRONG MOTION DATABASE RECORD"; print "a test record"; print "ACCELERATION TIME SERIES IN UNITS OF G"
             print "NPTS=  400, DT=   .0100 SEC"; for (i = 0; i < 400; i++) printf "%.6E\n", 0.05 * sin(6.283 * 2 * i * 0.01) }' > peer/RSN1_TEST.AT2
{ header prepareGroundMotionDict; cat <<'EOF'
motion record;
record { file "motion.txt"; format twoColumn; units "cm/s^2"; quantity acceleration; headerLines 1; orientationPartner "peer/RSN1_TEST.AT2"; }
direction (1 0 0);
processing { scaleTo PGV; targetPGV 0.1; }
analysis { plot false; }
EOF
} > system/prepareGroundMotionDict
run log.prepareGroundMotion prepareGroundMotion
awk 'NR > 1 { print $2 / 100 / 6.283 }' motion.txt > values.txt
{ header prepareGroundMotionDict; cat <<'EOF'
motion record;
record { file "values.txt"; format valueList; dt 0.01; units "m/s"; quantity velocity; }
direction (1 0 0);
analysis { plot false; pulseIdentification false; }
EOF
} > system/prepareGroundMotionDict
run log.prepareGroundMotion.valueList prepareGroundMotion
{ header prepareGroundMotionDict; cat <<'EOF'
motion synthetic;
synthetic { model pulse; seed 4; deltaT 0.01; duration 6; amplitude 0.4; frequency 1; gamma 2; phase 10; peakTime 3; background 0.1; }
direction (1 0 0);
analysis { plot false; }
EOF
} > system/prepareGroundMotionDict
run log.prepareGroundMotion.pulse prepareGroundMotion

# A suite: PEER records by list and by folder, and synthetic groups of both models.
{ header prepareGroundMotionDict; cat <<'EOF'
direction (1 0 0);
suite
{
    records ("peer/RSN1_TEST.AT2");
    recordFolder "peer";
    noise  { model stochastic; count 1; firstSeed 3; seed 9; expectedClass any; classMismatch flag; deltaT 0.01; duration 4;
             PGA 0.2; dominantFrequency 3; groundDamping 0.5; filterFrequency 1; filterDamping 0.5;
             envelopePeakFraction 0.3; envelopeEndAmplitude 0.1; highPassFrequency 0.2; }
    pulses { model pulse; count 1; expectedClass any; classMismatch skip; deltaT 0.01; duration 4; amplitude 0.4; frequency 1;
             gamma 2; phase 0; peakTime 2; background 0.1; }
}
analysis { plot false; }
EOF
} > system/prepareGroundMotionDict
run log.prepareGroundMotion.suite prepareGroundMotion

# strengthReduction's moving criterion: its keys are read before the block's linear-elastic soil
# is refused (the method needs a Drucker-Prager soil).
cd "$work/block"
{ header strengthReductionDict; echo 'factors (1 2); tolerance 0.1; criterion { type moving; rate 0.01; window 1; } keepTrials summary;'; } > system/strengthReductionDict
if strengthReduction > log.strengthReduction 2>&1; then fail "strengthReduction took a linear-elastic soil"; fi

# A study of the block, its members a few steps long: the design by sampling, a setting, an entry
# factor, random fields, and a ground-motion suite of records and a synthetic group.
{ header prepareGroundMotionDict; echo 'motion synthetic; synthetic { model stochastic; duration 2; deltaT 0.01; } direction (1 0 0);'; } > "$work/block/system/prepareGroundMotionDict"
c=$work/study && mkdir -p "$c/system" && cd "$c"
{ header studyDict; cat <<'EOF'
baseCase "../block";
memberAllrun "$PERISLIDE_DIR/etc/templates/studyMember/Allrun";
keep summary;
groupBy E;
design sample;
sampleCoeffs { count 2; seed 3; }
settings { short { file "system/controlDict"; entry endTime; value 1e-4; } }
factors
{
    E { type entry; file "constant/materialProperties"; entry E; values (2e7 3e7); inMemberName true; }
    field { type cohesionField; first 0; count 2; set { CoV 0.2; } }
    motion { type groundMotion; groupBy group; suite { records ("../record/peer/RSN1_TEST.AT2"); recordFolder "../record/peer";
                                                       noise { model stochastic; count 1; duration 2; deltaT 0.01; } } }
}
collect { sweep E; against nParticles; coupled (motion E); bootstrapResamples 100; confidenceLevel 0.9; }
EOF
} > system/studyDict
run log.pdStudy.create pdStudy create
run log.pdStudy.run pdStudy run
run log.pdStudy.collect pdStudy collect
echo "keyVariants: OK"
