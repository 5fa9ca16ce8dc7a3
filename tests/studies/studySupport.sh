# Shared by the study test scripts (sourced): the environment of the build, a small study of the
# seismic slope, and the comparison of two studies' results bit for bit.
#   studySetUp SOURCE BUILD            PeriSlide of this build on PATH; MPI allowed as root
#   writeSmallStudy DIR SETTINGS       DIR/system/studyDict: PGA (0.3 0.5) x 2 cohesion fields, with
#                                      SETTINGS added to its settings
#   makeSmallStudies WORK END SETTINGS NAME...   a small study WORK/NAME for each NAME, made with
#                                      every member's run cut at END s
#   runAndCollect DIR                  run the study DIR here (1 member at a time, 1 thread) and collect it
#   sameResults A B                    every finished member's final fields, run-out history and
#                                      summary, and the study's statistics, identical byte for byte
#   killGroupWhen CONDITION PID WHAT   wait (up to 5 min) until the shell test CONDITION holds, then
#                                      kill -9 the process group PID and reap it; fail naming WHAT (expanded then)

studySetUp()
{
    export PERISLIDE_DIR=$1 PERISLIDE_BUILD_DIR=$2
    . "$1/etc/bashrc"
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
}

writeSmallStudy()
{
    mkdir -p "$1/system"
    cat > "$1/system/studyDict" <<EOF
baseCase        "\$PERISLIDE_TUTORIALS/landslide/seismicSlope";
memberAllrun    "\$PERISLIDE_DIR/etc/templates/studyMember/Allrun";
keep            summary;
groupBy         PGA;
settings { fields { file "system/controlDict"; entry writeFields; value (D); } $2 }
factors
{
    PGA   { type entry; file "system/prepareGroundMotionDict"; entry processing/targetPGA; values (0.3 0.5); }
    field { type cohesionField; first 0; count 2; }
}
EOF
}

fail() { echo "$testName: $*" >&2; exit 1; }

killGroupWhen()
{
    _waited=0
    until eval "$1"; do
        sleep 0.2
        _waited=$((_waited + 1))
        [ "$_waited" -lt 1500 ] || fail "$(eval "echo \"$3\"")" # WHAT expanded now: e.g. a log's tail
    done
    /bin/kill -s KILL -- "-$2"
    wait "$2" 2>/dev/null || true
}

makeSmallStudies()
{
    _work=$1 _end=$2 _settings=$3
    shift 3
    rm -rf "$_work"
    for _name in "$@"; do
        writeSmallStudy "$_work/$_name" "$_settings"
        (cd "$_work/$_name" && pdStudy create -endTime "$_end" > log.create) || fail "pdStudy create of $_name failed"
    done
}

runAndCollect()
{
    (cd "$1" && pdStudy run -workers 1 -threads 1 > log.run 2>&1 && pdStudy collect > log.collect) ||
        { tail -n 30 "$1"/log.* >&2; fail "the run of $1 failed"; }
}

sameResults()
{
    [ "$(ls "$1/cases")" = "$(ls "$2/cases")" ] || fail "$1 and $2 have other members: $(ls "$1/cases") / $(ls "$2/cases")"
    _n=0
    for _m in "$1"/cases/*/; do
        _m=$(basename "$_m")
        [ -f "$1/cases/$_m/postProcessing/study/memberSummary" ] || fail "$1: member $_m did not finish"
        _last=$(ls "$1/cases/$_m" | grep -E '^[0-9.eE+-]+$' | sort -g | tail -n 1)
        for _f in "$1/cases/$_m/$_last"/* "$1/cases/$_m/$_last/uniform/time" "$1/cases/$_m/postProcessing/runout/runout.dat" \
                  "$1/cases/$_m/postProcessing/runout/runoutSummary"; do
            [ -d "$_f" ] && continue # (uniform/: its time, the marker of a complete write time, is compared)
            _g=$2/cases/$_m/${_f#"$1/cases/$_m/"}
            cmp -s "$_f" "$_g" || fail "$_f and $_g differ"
        done
        _n=$((_n + 1))
    done
    [ "$_n" -gt 0 ] || fail "$1 has no members"
    cmp -s "$1/postProcessing/study/statistics" "$2/postProcessing/study/statistics" ||
        fail "$1 and $2: the statistics differ"
    echo "$testName: $1 and $2 give the same bits ($_n members)"
}
