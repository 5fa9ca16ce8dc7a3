#!/bin/sh
# checkDictionaryKeys.sh SOURCE_DIR LOG_DIR: the keys of every input dictionary as documented
# against the keys the code reads.
#
# LOG_DIR holds the key logs of the runs (core/Dictionary writes them with
# PERISLIDE_DICTIONARY_KEYS=LOG_DIR: one line "<dictionary name>\t<key>" per key looked up, present
# or not). The references are the tables of README.md, doc/*.md and the applications' README.md
# that follow a line
#     <!-- keys: FILE [SUBDICTIONARY] -->
# FILE as in a case (system/controlDict, constant/materialProperties), SUBDICTIONARY a path of
# sub-dictionaries in it (stages/*: any name at that level); the table's rows start with
# | `key ...` | (the key is the first word; `key { a 1; b 2; }` documents a and b of the
# sub-dictionary key as well), and a row | `<name>` | stands for the names a user chooses.
#
# Fails when
#   - a key read by the code in an input dictionary (one of a case's system/ or constant/, but
#     not constant/particles/ or the records system/studyMember, system/strengthReductionTrial
#     that pdStudy and strengthReduction write) is in no table for its file and sub-dictionary;
#   - a documented key was read by none of the runs (documented but not read by the code).
set -eu
src=$1; logs=$2
[ -d "$logs" ] && ls "$logs"/keys.* > /dev/null 2>&1 || { echo "checkDictionaryKeys: no key logs in $logs" >&2; exit 1; }

tables=$(mktemp); trap 'rm -f "$tables"' EXIT
# FILE \t SUBPATH \t KEY \t where, one line per documented key.
find "$src/README.md" "$src/doc" "$src/applications" -name '*.md' | sort | while read -r md; do
    awk -v md="${md#"$src"/}" '
        /^<!-- keys: / {
            n = split($0, w, " "); file = w[3]; subPath = (n >= 5 && w[4] != "-->") ? w[4] : "."
            inTable = 1; seenRow = 0; next
        }
        inTable && /^\|/ {
            seenRow = 1
            if (match($0, /^\| *`[^`]+`/)) {
                span = substr($0, RSTART, RLENGTH); sub(/^\| *`/, "", span); sub(/`$/, "", span)
                # The key: the first word (or <name>); `key { a ...; b ...; }` documents a and b
                # of the sub-dictionary key too.
                key = span; sub(/[ ({].*/, "", key)
                printf "%s\t%s\t%s\t%s:%d\n", file, subPath, key, md, NR
                if ((open = index(span, "{")) > 0) {
                    inner = substr(span, open + 1); sub(/}[^}]*$/, "", inner)
                    n = split(inner, statement, ";")
                    for (i = 1; i <= n; i++) {
                        word = statement[i]; sub(/^[ \t]+/, "", word)
                        if (match(word, /^[A-Za-z0-9_]+/))
                            printf "%s\t%s\t%s\t%s:%d\n", file, (subPath == "." ? "" : subPath "/") key, substr(word, 1, RLENGTH), md, NR
                    }
                }
            }
            next
        }
        inTable && seenRow { inTable = 0 }
    ' "$md"
done > "$tables"

cat "$logs"/keys.* | sort -u | awk -F '\t' -v tablesFile="$tables" '
    # A documented sub-dictionary pattern as a regular expression: * is one level of any name.
    function toRegex(p,    r) {
        r = p; gsub(/[.{}()+?^$|\[\]]/, "\\\\&", r); gsub(/\*/, "[^/]+", r); return "^" r "$"
    }
    BEGIN {
        while ((getline line < tablesFile) > 0) {
            split(line, f, "\t")
            n++; tFile[n] = f[1]; tSub[n] = f[2]; tKey[n] = f[3]; tWhere[n] = f[4]
            tRegex[n] = toRegex(f[2]); documentedFile[f[1]] = 1
        }
    }
    {
        name = $1; key = $2
        # The case-relative file: from the last system/ or constant/ on; the rest is the
        # sub-dictionary path.
        m = split(name, part, "/"); j = 0
        for (i = 1; i < m; i++) if (part[i] == "system" || part[i] == "constant") j = i
        if (j == 0) next
        file = part[j] "/" part[j + 1]; rest = ""
        for (i = j + 2; i <= m; i++) rest = rest (rest == "" ? "" : "/") part[i]
        if (rest == "") rest = "."
        # Not inputs: the cloud blockParticles writes, and the records pdStudy and strengthReduction
        # write into the cases they make (and read back).
        if (file ~ /^constant\/particles$/ || file == "system/studyMember" || file == "system/strengthReductionTrial") next
        if (rest ~ /^FoamFile(\/|$)/) next
        found = 0
        for (i = 1; i <= n; i++)
            if (tFile[i] == file && rest ~ tRegex[i]) {
                if (tKey[i] == key) { found = 1; read[i] = 1 } else if (tKey[i] ~ /^<.*>$/) { found = 1; read[i] = 1 }
            }
        if (!found) {
            if (!(file in documentedFile)) missingFile[file] = 1
            else { undocumented[file " " (rest == "." ? "" : rest "/") key] = 1 }
        }
    }
    END {
        bad = 0
        for (mf in missingFile) { print "no key table for " mf " (its keys are read by the code)"; bad++ }
        for (k in undocumented) { print "read by the code, in no key table: " k; bad++ }
        for (i = 1; i <= n; i++)
            if (!(i in read)) { print tWhere[i] ": documents " tFile[i] " " (tSub[i] == "." ? "" : tSub[i] "/") tKey[i] ", which no run read"; bad++ }
        if (bad) { print bad " offence(s)" > "/dev/stderr"; exit 1 }
        print "checkDictionaryKeys: " n " documented keys, every key read documented and every documented key read"
    }
'
