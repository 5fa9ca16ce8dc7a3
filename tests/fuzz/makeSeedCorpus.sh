#!/bin/sh
# makeSeedCorpus.sh DIR: the seed corpus of the fuzz targets, one folder per target under DIR.
#   dictionaryFuzzer       every dictionary of tutorials/ (system/, constant/)
#   fieldFuzzer            small fields of each class, ascii and binary (restart arrays included),
#                          and any field the tutorials have written (after ./Allrun)
#   timeSeriesTableFuzzer  small tables, and the tutorials' constant/groundMotion when written
#   recordFuzzer           the PEER records of $PERISLIDE_SHARED_DIR/data/ground-motions (default:
#                          ../shared beside the source tree), linked, never copied into the
#                          repository, plus two-column and value-list examples
# The reproducers of tests/fuzz/regressions/ are not seeds: the suites test them, and mutating
# them (a second of copying each, under the sanitizers) would slow the search down.
set -eu
[ $# -eq 1 ] || { echo "Usage: makeSeedCorpus.sh DIR" >&2; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
shared=${PERISLIDE_SHARED_DIR:-$root/../shared}
out=$1
mkdir -p "$out/dictionaryFuzzer" "$out/fieldFuzzer" "$out/timeSeriesTableFuzzer" "$out/recordFuzzer"

# Dictionaries: the tutorials' inputs (file names made unique by their path).
find "$root/tutorials" -type f \( -path '*/system/*' -o -path '*/constant/*' \) ! -path '*/constant/particles/*' \
    ! -name groundMotion ! -name '*.AT2' | while read -r f; do
    if head -c 2000 "$f" | grep -q 'FoamFile'; then
        rel=${f#"$root/tutorials/"}
        cp "$f" "$out/dictionaryFuzzer/$(echo "$rel" | tr '/' '_')"
    fi
done

# Fields and tables written by the tutorials, when they have been run.
find "$root/tutorials" -type f \( -path '*/constant/particles/*' -o -path '*/0/*' -o -path '*/restart/*' \) 2>/dev/null |
    head -200 | while read -r f; do
    rel=${f#"$root/tutorials/"}
    cp "$f" "$out/fieldFuzzer/$(echo "$rel" | tr '/' '_')"
done
find "$root/tutorials" -type f -path '*/constant/groundMotion' 2>/dev/null | while read -r f; do
    rel=${f#"$root/tutorials/"}
    cp "$f" "$out/timeSeriesTableFuzzer/$(echo "$rel" | tr '/' '_')"
done

# Generated fields (as core/Field writes them) and tables.
python3 - "$out" <<'PY'
import struct, sys, os
out = sys.argv[1]
banner = ("/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "  PeriSlide: earthquake-triggered landslides with peridynamics\n"
          "\\*---------------------------------------------------------------------------*/\n")
def header(cls, fmt, obj, dims=None):
    h = banner + "FoamFile\n{\n    version     2.0;\n    format      %s;\n" % fmt
    if fmt == "binary": h += '    arch        "LSB;label=64;scalar=64";\n'
    h += "    class       %s;\n    location    \"0\";\n    object      %s;\n" % (cls, obj)
    if dims: h += "    dimensions  %s;\n" % dims
    return h + "}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n"
footer = "\n// ************************************************************************* //\n"
kinds = {"scalarField": (1, "d", "volume", "[0 3 0 0 0 0 0]"), "labelField": (1, "q", "bondIntact", None),
         "vectorField": (3, "d", "x", "[0 1 0 0 0 0 0]"), "symmTensorField": (6, "d", "bondStress", "[1 -1 -2 0 0 0 0]")}
for cls, (nc, code, obj, dims) in kinds.items():
    for n in (0, 1, 3):
        vals = [[(i * nc + k) * (1 if code == "q" else 0.25) for k in range(nc)] for i in range(n)]
        fmt = (lambda x: str(int(x))) if code == "q" else repr
        item = (lambda v: fmt(v[0])) if nc == 1 else (lambda v: "(" + " ".join(fmt(x) for x in v) + ")")
        text = header(cls, "ascii", obj, dims) + "%d\n(\n" % n + "".join(item(v) + "\n" for v in vals) + ")\n" + footer
        open(os.path.join(out, "fieldFuzzer", "%s_ascii_%d" % (cls, n)), "w").write(text)
        raw = b"".join(struct.pack("<" + code * nc, *[int(x) if code == "q" else x for x in v]) for v in vals)
        data = header(cls, "binary", obj, dims).encode() + b"%d\n(" % n + raw + b")\n" + footer.encode()
        open(os.path.join(out, "fieldFuzzer", "%s_binary_%d" % (cls, n)), "wb").write(data)
    one = "1" if nc == 1 else "(" + " ".join(["1"] * nc) + ")"
    open(os.path.join(out, "fieldFuzzer", "%s_uniform" % cls), "w").write(header(cls, "ascii", obj, dims) + "4{%s}\n" % one + footer)
table = (banner + "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       timeSeriesTable;\n"
         "    object      groundMotion;\n}\n\ndirection       (1 0 0);\nunits           \"m/s^2\";\n"
         "description     \"RSN6 scaled to PGA 0.3 g\";\nvalues\n5\n(\n(0 0)\n(0.01 0.5)\n(0.02 -1.25e-1)\n(0.03 2)\n(0.04 0)\n);\n" + footer)
open(os.path.join(out, "timeSeriesTableFuzzer", "table5"), "w").write(table)
open(os.path.join(out, "timeSeriesTableFuzzer", "table1"), "w").write(
    "direction (0.6 0.8 0);\nunits \"m/s^2\";\nvalues 1((0 1));\n")
open(os.path.join(out, "recordFuzzer", "twoColumn.txt"), "w").write(
    "# time (s)  acceleration (cm/s^2)\n0 0\n0.01 1.5\n0.02 -2.25\n0.03 0.5\n// end\n0.04 0\n")
open(os.path.join(out, "recordFuzzer", "valueList.txt"), "w").write(
    "El Centro, 1940\nvalues in g\n0.001 0.002\n-0.003, 0.004 .5E-02 .1D-01\n")
PY

# PEER records from the shared data (links: they are not the project's to ship).
if [ -d "$shared/data/ground-motions" ]; then
    for f in "$shared/data/ground-motions"/*; do
        [ -f "$f" ] && ln -sf "$(cd "$(dirname "$f")" && pwd)/$(basename "$f")" "$out/recordFuzzer/$(basename "$f")"
    done
else
    echo "makeSeedCorpus.sh: no $shared/data/ground-motions; recordFuzzer seeds without PEER records" >&2
fi

for t in dictionaryFuzzer fieldFuzzer timeSeriesTableFuzzer recordFuzzer; do
    echo "makeSeedCorpus.sh: $t: $(ls "$out/$t" | wc -l) seeds"
done
