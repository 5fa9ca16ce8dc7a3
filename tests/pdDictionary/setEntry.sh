#!/bin/sh
# setEntry.sh SOURCE_DIR BUILD_DIR WORK_DIR: etc/RunFunctions' setEntry, sourced by sh as the Allrun
# scripts do. It sets a top-level key, a key path and a plain key found at any depth, keeping the
# rest of the file byte for byte (the file is compared with the text written out here); on failure
# it returns 1, with a message and the file unchanged, and the sourcing shell goes on.
set -u
src=$1; build=$2; work=$3
export PERISLIDE_BUILD_DIR=$build PERISLIDE_DIR=$src
. "$src/etc/bashrc"
. "$src/etc/RunFunctions"
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
fail() { echo "setEntry test: $*" >&2; exit 1; }

cat > dict <<'END'
endTime         38;         // s
processing
{
    filter { type bandPass; order 4; }   // Butterworth
    targetPGA   0.3;            // g
}
END
cat > expected <<'END'
endTime         4;         // s
processing
{
    filter { type bandPass; order 2; }   // Butterworth
    targetPGA   0.45;            // g
}
END
setEntry dict endTime 4 || fail "setEntry dict endTime 4 returned $?"
setEntry dict processing/filter/order 2 || fail "setEntry with a key path returned $?"
setEntry dict targetPGA 0.45 || fail "setEntry with a key at depth 2 returned $?"
cmp dict expected || { diff expected dict >&2; fail "the file differs from the expected text"; }

# Failures return 1 (not exit: this shell is still here), say why, and leave the file.
cp dict before
setEntry dict procesing/filter/order 3 2> err
status=$?
[ "$status" = 1 ] || fail "a missing key returned $status, expected 1"
grep -q "dict:1:1: missing keyword 'procesing'.*did you mean 'processing'" err || { cat err >&2; fail "no file:line and suggestion for a missing key"; }
setEntry dict order "1; x 2" 2> err && fail "a value holding ';' was accepted"
grep -q "dict:4:29: the value '1; x 2'" err || { cat err >&2; fail "no file:line for a bad value"; }
setEntry dict endTime 2> err && fail "setEntry with two arguments succeeded"
grep -q "Usage: setEntry FILE KEYPATH VALUE" err || fail "no usage line for a wrong call"
cmp dict before || fail "a failed setEntry changed the file"

# A shell that sources RunFunctions survives a failed setEntry (the old one called exit).
out=$(sh -c ". '$src/etc/RunFunctions'; setEntry dict noSuchKey 1 2>/dev/null; echo \"alive \$?\"")
[ "$out" = "alive 1" ] || fail "the sourcing shell printed '$out', expected 'alive 1'"
# ... and one without pdDictionary on PATH is told so.
out=$(PATH=/usr/bin:/bin sh -c ". '$src/etc/RunFunctions'; setEntry dict endTime 5 2>&1; echo \"status \$?\"")
case $out in
    *"pdDictionary is not on PATH"*"status 1") ;;
    *) fail "without pdDictionary on PATH: '$out'" ;;
esac
echo "setEntry: OK"
