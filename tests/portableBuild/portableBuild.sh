#!/bin/sh
# The build targets the build host's CPU by default (PERISLIDE_ARCH=native). Cluster users build
# for their nodes instead, and the time loop has other code paths there (one vector of 8 doubles
# per pass instead of four, the Drucker-Prager batch without AVX-512 gathers). This test builds the
# physics libraries and their tests for another target in a nested build and runs them:
# x86-64-v3 (AVX2 + FMA, the common cluster target) on a host with AVX-512, else the compiler's
# generic target.
#   portableBuild.sh SOURCE_DIR BUILD_DIR CXX_COMPILER (the outer build's, so that both use the same)
set -e
src=$1
out=$2
cxx=$3
arch=""
if grep -qw avx512f /proc/cpuinfo && grep -qw avx2 /proc/cpuinfo; then arch=x86-64-v3; fi
echo "portableBuild: PERISLIDE_ARCH='$arch' in $out"
cmake -S "$src" -B "$out" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=$cxx" "-DPERISLIDE_ARCH=$arch" \
    -DPERISLIDE_BUILD_BENCHMARKS=OFF > "$out.configure.log" 2>&1 || { cat "$out.configure.log"; exit 1; }
# A target the compiler refuses falls back to the generic one with a warning: that would test
# another target than the one named here.
if grep -q "PERISLIDE_ARCH: the compiler does not take" "$out.configure.log"; then
    grep -A2 "PERISLIDE_ARCH" "$out.configure.log"; exit 1
fi
cmake --build "$out" -j2 --target peridynamicsTests druckerPragerTests constitutiveTests > "$out.build.log" 2>&1 ||
    { tail -50 "$out.build.log"; exit 1; }
if grep -q "warning:" "$out.build.log"; then grep "warning:" "$out.build.log" | head; exit 1; fi
for suite in constitutiveTests druckerPragerTests peridynamicsTests; do
    "$out/tests/bin/$suite" --gtest_brief=1
done
echo "portableBuild: all suites pass for PERISLIDE_ARCH='$arch'"
