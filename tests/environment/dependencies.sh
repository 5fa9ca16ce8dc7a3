#!/bin/sh
# bin/installDependencies installs what the code uses, and only that: each optional library
# package is listed exactly when the code includes or calls it. And where Debian 12's
# python3-paraview blocks libvtk9-dev, it explains and installs or removes nothing (dpkg-query
# and apt-get faked on PATH).
#   dependencies.sh SOURCE_DIR
set -u
src=$1
fail=0
no() { echo "FAIL: $*"; fail=1; }
listed() { sed -n '/^packages="/,/"$/p' "$src/bin/installDependencies" | tr ' "' '\n\n' | grep -qx "$1"; }
used() { grep -rqE "$1" "$src/libraries" "$src/applications" "$src/tests" --include=*.cpp --include=*.hpp --include=CMakeLists.txt; }

check() { # PACKAGE PATTERN: listed if and only if the code matches PATTERN
    if used "$2"; then listed "$1" || no "$1 is used ($2) but not installed"
    else listed "$1" && no "$1 is installed but nothing uses it ($2)"; fi
}
check libboost-dev '#include <boost/'
check libboost-program-options-dev 'boost/program_options'
check libgmock-dev '#include <gmock/|GTest::gmock'
check libomp-dev 'omp\.h.*llvm|libomp'            # LLVM's OpenMP; g++ brings libgomp
check libopenmpi-dev 'MPI_Init'
check libgsl-dev '#include <gsl/'
check libvtk9-dev '#include <vtk'
check libbenchmark-dev '#include <benchmark/'
check libeigen3-dev '#include <Eigen/'
check libgtest-dev '#include <gtest/'

# python3-paraview installed, libvtk9-dev missing: an explanation, exit 1, no apt-get.
fake=$(mktemp -d)
trap 'rm -rf "$fake"' EXIT
cat > "$fake/dpkg-query" <<'SH'
#!/bin/sh
for p; do :; done
case $p in libvtk9-dev) echo "unknown ok not-installed" ;; *) echo "install ok installed" ;; esac
SH
printf '#!/bin/sh\necho "$0 $*" >> "%s/calls"\n' "$fake" > "$fake/apt-get"
cp "$fake/apt-get" "$fake/sudo"
chmod +x "$fake/dpkg-query" "$fake/apt-get" "$fake/sudo"
out=$(PATH="$fake:$PATH" sh "$src/bin/installDependencies" 2>&1); rc=$?
[ $rc = 1 ] || no "installDependencies with python3-paraview exited $rc, expected 1"
echo "$out" | grep -q "conflicts with python3-vtk9" || no "installDependencies did not explain the python3-paraview conflict: $out"
[ -e "$fake/calls" ] && no "installDependencies called $(cat "$fake/calls")"

[ $fail = 0 ] && echo "dependencies: installDependencies lists what the code uses"
exit $fail
