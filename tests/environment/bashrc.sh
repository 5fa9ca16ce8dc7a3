#!/bin/bash
# etc/bashrc in a clean shell: it puts the applications (build/bin) and the tools (bin/) on PATH,
# and no test executable (build/tests/bin); it keeps an OMP_NUM_THREADS the user set and sets none
# itself; etc/bash_completion completes every executable of build/bin and bin/.
#   bashrc.sh SOURCE_DIR BUILD_DIR "APPLICATION;APPLICATION;..."
set -u
src=$1 build=$2
IFS=';' read -r -a apps <<< "$3"
fail=0
no() { echo "FAIL: $*"; fail=1; }

# A shell as a user's: nothing of this build's environment.
clean() { env -i HOME="$HOME" PATH=/usr/bin:/bin PERISLIDE_BUILD_DIR="$build" "$@"; }

# OMP_NUM_THREADS: kept when set (also when set but not exported), not set otherwise.
got=$(clean OMP_NUM_THREADS=3 bash -c ". '$src/etc/bashrc' && echo \$OMP_NUM_THREADS")
[ "$got" = 3 ] || no "OMP_NUM_THREADS=3 became '$got' after etc/bashrc"
got=$(clean bash -c "OMP_NUM_THREADS=5; . '$src/etc/bashrc' && echo \$OMP_NUM_THREADS")
[ "$got" = 5 ] || no "a shell variable OMP_NUM_THREADS=5 became '$got' after etc/bashrc"
got=$(clean bash -c ". '$src/etc/bashrc' && echo \${OMP_NUM_THREADS-unset}")
[ "$got" = unset ] || no "etc/bashrc set OMP_NUM_THREADS=$got (the OpenMP runtime's default, the cores the process may use, is meant)"

# The applications on PATH, from this build; the tools of bin/ too (not those of bin/tools/, the
# developers' scripts, run by their path).
for app in "${apps[@]}"; do
    got=$(clean bash -c ". '$src/etc/bashrc' && command -v $app")
    [ "$got" = "$build/bin/$app" ] || no "$app on PATH is '$got', expected $build/bin/$app"
done
for tool in "$src"/bin/*; do
    [ -f "$tool" ] || continue
    got=$(clean bash -c ". '$src/etc/bashrc' && command -v $(basename "$tool")")
    [ "$got" = "$tool" ] || no "$(basename "$tool") on PATH is '$got', expected $tool"
done

# No test executable on PATH: they are in build/tests/bin, and build/bin holds none.
suites=$(ls "$build/tests/bin" 2>/dev/null)
[ -n "$suites" ] || no "no test executables in $build/tests/bin"
for t in $suites; do
    got=$(clean bash -c ". '$src/etc/bashrc' && command -v $t")
    [ -z "$got" ] || no "the test executable $t is on PATH ($got)"
done
for f in "$build"/bin/*; do
    case $(basename "$f") in *Tests|*Benchmark) [ "$(basename "$f")" = pdBenchmark ] || no "$f: a test executable in the applications' bin" ;; esac
done

# Completion: every executable of build/bin and bin/ is completed, with its options from -help.
for f in "$build"/bin/* "$src"/bin/*; do
    [ -f "$f" ] && [ -x "$f" ] || continue
    name=$(basename "$f")
    got=$(clean bash -c ". '$src/etc/bashrc' && . '$src/etc/bash_completion' && complete -p $name" 2>&1)
    case $got in *_periSlide_complete*) ;; *) no "bash completion does not complete $name ($got)" ;; esac
done
complete_words() { # COMMAND WORD...: the completions of the last word
    clean bash -c ". '$src/etc/bashrc' && . '$src/etc/bash_completion' && COMP_WORDS=($*) && COMP_CWORD=$(($# - 1)) &&
                   _periSlide_complete && echo \${COMPREPLY[*]}"
}
got=$(complete_words pdToVTK -ref)
[ "$got" = "-reference" ] || no "pdToVTK -ref completes to '$got', expected -reference"
got=$(complete_words plotParticles -component ma)
[ "$got" = "magnitude" ] || no "plotParticles -component ma completes to '$got', expected magnitude"
got=$(complete_words pdStudy co)
[ "$got" = "collect" ] || no "pdStudy co completes to '$got', expected collect"

[ $fail = 0 ] && echo "environment: PATH, OMP_NUM_THREADS and completion as expected"
exit $fail
