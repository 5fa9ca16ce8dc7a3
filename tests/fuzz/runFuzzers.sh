#!/bin/sh
# runFuzzers.sh SECONDS [TARGET...]: build the libFuzzer targets (Clang, -DPERISLIDE_FUZZ=ON) in a
# build folder of their own and run each for SECONDS, one after the other on one core, at nice 10.
# Targets: dictionaryFuzzer fieldFuzzer recordFuzzer timeSeriesTableFuzzer (default: all).
#   FUZZ_BUILD_DIR     the build folder (default: <PeriSlide>/build-fuzz)
#   FUZZ_WORK_DIR      corpus, crash reproducers and logs (default: $FUZZ_BUILD_DIR/fuzz); the
#                      corpus grows from run to run
#   JOBS               compile jobs (default: 2)
#   FUZZ_TIMEOUT       seconds one input may take (default: 30, for a loaded machine; CPU time
#                      is far less: the slowest seeds take about 1 s under the sanitizers)
#   FUZZ_FLAGS         more libFuzzer flags, e.g. "-max_len=65536"
# A crash, leak, timeout or out-of-memory leaves its input in $FUZZ_WORK_DIR/artifacts/<target>/
# (crash-*, leak-*, timeout-*, oom-*); reproduce it with  <build>/fuzz/bin/<target> FILE.  Fixed,
# it belongs in tests/fuzz/regressions/<target>/ (read back by the GoogleTest suites, see
# doc/testing.md). Exit status 1 when any target found something.
set -eu
usage="Usage: runFuzzers.sh SECONDS [dictionaryFuzzer|fieldFuzzer|recordFuzzer|timeSeriesTableFuzzer ...]"
case "${1:-}" in -help|--help|-h) echo "$usage"; sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
[ $# -ge 1 ] || { echo "$usage" >&2; exit 1; }
seconds=$1; shift
targets=${*:-dictionaryFuzzer fieldFuzzer recordFuzzer timeSeriesTableFuzzer}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
work=${FUZZ_WORK_DIR:-$build/fuzz}

cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="${CXX:-clang++}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPERISLIDE_FUZZ=ON -DPERISLIDE_BUILD_TESTS=OFF -DPERISLIDE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" --target fuzzers -j "${JOBS:-2}"

"$here/makeSeedCorpus.sh" "$work/seeds" >/dev/null
status=0
for t in $targets; do
    case $t in
        dictionaryFuzzer|timeSeriesTableFuzzer) dict=dictionary.dict ;;
        fieldFuzzer) dict=field.dict ;;
        recordFuzzer) dict=record.dict ;;
        *) echo "runFuzzers.sh: unknown target $t" >&2; exit 1 ;;
    esac
    mkdir -p "$work/corpus/$t" "$work/artifacts/$t"
    log=$work/$t.log
    echo "runFuzzers.sh: $t for $seconds s (log $log)"
    # One process, 2 GB; the first folder is the corpus it adds to.
    # Leaks are checked (-detect_leaks=1 is the default with ASan).
    if ! nice -n 10 "$build/fuzz/bin/$t" "$work/corpus/$t" "$work/seeds/$t" -dict="$here/$dict" \
        -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-30}" -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$work/artifacts/$t/" ${FUZZ_FLAGS:-} >"$log" 2>&1; then
        status=1
        echo "runFuzzers.sh: $t FOUND SOMETHING: $(ls "$work/artifacts/$t")"
        grep -m 3 -E 'ERROR|SUMMARY|runtime error|uncaught|deadly' "$log" || true
    fi
    grep -E '^#[0-9]+.*(DONE|pulse|NEW)' "$log" | tail -1 || true
    grep -E 'stat::number_of_executed_units|stat::peak_rss_mb' "$log" || true
done
exit $status
