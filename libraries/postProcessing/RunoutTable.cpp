#include "postProcessing/RunoutTable.hpp"

#include "core/AtomicFile.hpp"
#include "core/FoamFile.hpp"
#include "core/GnuplotFigure.hpp"

#include <algorithm>
#include <iomanip>
#include <set>
#include <sstream>

namespace periSlide {

namespace {

const std::string particleCountWord = "particleCount";

RunoutTableCase readCase(const Value& item, const std::string& context)
{
    // (folder value): a list of exactly two items, a word or string, then a number or particleCount.
    if (item.kind != Value::Kind::List || item.items.size() != 2)
        throw InputError(item.where, context + ": expected (folder value), e.g. (pga0.3 0.3) or (dx0.49 " + particleCountWord +
                                         "), found " + item.describe());
    const Value& folder = item.items[0];
    const Value& value = item.items[1];
    RunoutTableCase c;
    c.where = item.where;
    c.folder = ValueConverter<std::string>::from(folder, context + " (the case folder)");
    if (value.kind == Value::Kind::Word && value.text == particleCountWord) {
        c.valueIsParticleCount = true;
    } else if (value.kind == Value::Kind::Number) {
        c.value = ValueConverter<double>::from(value, context + " (the parameter value)");
    } else {
        throw InputError(value.where, context + " (the parameter value of case " + c.folder + "): expected a number or the word " +
                                          particleCountWord + ", found " + value.describe());
    }
    return c;
}

std::string quotedOrPlain(const std::string& s)
{
    return s.find_first_of(" \t") == std::string::npos ? s : "\"" + s + "\"";
}

} // namespace

RunoutTableSpec RunoutTableSpec::read(const Dictionary& dict)
{
    RunoutTableSpec spec;
    spec.parameter = dict.get<std::string>("parameter");
    spec.units = dict.getOrDefault<std::string>("units", "");
    const Entry& e = dict.entry("cases");
    const std::string context = "keyword 'cases' in '" + dict.name() + "'";
    if (e.isDictionary() || e.values.size() != 1 || !e.values.front().isList())
        throw InputError(e.where, context + ": expected a list of (folder value) pairs, e.g. cases ((pga0.2 0.2) (pga0.3 0.3));");
    const Value& list = e.values.front();
    if (list.items.empty()) throw InputError(list.where, context + ": the list of cases is empty");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < list.items.size(); ++i) {
        RunoutTableCase c = readCase(list.items[i], context + " (item " + std::to_string(i) + ")");
        if (!seen.insert(c.folder).second)
            throw InputError(c.where, context + ": case " + c.folder + " is listed twice");
        spec.cases.push_back(std::move(c));
    }
    return spec;
}

std::string RunoutTableSpec::axisLabel() const { return units.empty() ? parameter : parameter + " [" + units + "]"; }

RunoutTable collectRunoutTable(const std::filesystem::path& studyRoot, const RunoutTableSpec& spec, std::ostream& log)
{
    namespace fs = std::filesystem;
    RunoutTable table;
    table.parameter = spec.parameter;
    table.axisLabel = spec.axisLabel();
    std::string definitionCase;
    for (const RunoutTableCase& c : spec.cases) {
        const fs::path caseRoot = studyRoot / c.folder;
        const fs::path summaryFile = caseRoot / "postProcessing" / "runout" / "runoutSummary";
        if (!fs::exists(summaryFile))
            throw Error("tabulateRunout: case " + c.folder + " (listed at " + c.where.str() + ") has no run-out summary " +
                        summaryFile.string() + " (run its Allrun, or computeRunout -case " + caseRoot.string() + ")");
        log << "Reading " << summaryFile.string() << "\n";
        const Dictionary summary = readDictionaryFile(summaryFile);

        RunoutTableRow row;
        row.folder = c.folder;
        if (c.valueIsParticleCount) {
            const fs::path props = caseRoot / "constant" / "particles" / "cloudProperties";
            if (!fs::exists(props))
                throw Error("tabulateRunout: case " + c.folder + " (listed at " + c.where.str() + ") takes its parameter from " +
                            props.string() + ", which does not exist (run blockParticles in that case)");
            log << "Reading " << props.string() << "\n";
            row.parameter = static_cast<double>(readDictionaryFile(props).get<std::int64_t>("nParticles"));
        } else {
            row.parameter = c.value;
        }
        row.finalRunout = summary.get<double>("finalRunout");
        row.finalMaxHorizontalDisplacement = summary.get<double>("finalMaxHorizontalDisplacement");
        row.finalTime = summary.get<double>("finalTime");
        const std::string method = summary.get<std::string>("method");
        const std::string definition = summary.getOrDefault<std::string>("definition", method);
        if (definitionCase.empty()) {
            table.method = method;
            table.definition = definition;
            definitionCase = c.folder;
        } else if (definition != table.definition) {
            // One table, one definition: a toe advance and a maximum displacement are not comparable.
            throw Error("tabulateRunout: case " + c.folder + " measures run-out as '" + definition + "' (" + summaryFile.string() +
                        "), but case " + definitionCase + " as '" + table.definition +
                        "'; give every case the same system/computeRunoutDict");
        }
        table.rows.push_back(row);
    }
    return table;
}

void writeRunoutTable(const std::filesystem::path& studyRoot, const RunoutTable& table, std::ostream& log)
{
    namespace fs = std::filesystem;
    const fs::path dir = studyRoot / "postProcessing" / "runoutTable";
    const fs::path dat = dir / "runoutTable.dat";
    writeFileAtomically(dat, [&](std::ostream& os) {
        os << "# Final run-out of each case of the study, written by tabulateRunout\n"
           << "# run-out definition: " << table.definition << "\n"
           << "# parameter: " << table.axisLabel << "\n"
           << "# " << quotedOrPlain(table.parameter) << "    finalRunout [m]    finalMaxHorizontalDisplacement [m]    finalTime [s]    case\n"
           << std::setprecision(10);
        for (const auto& r : table.rows)
            os << r.parameter << ' ' << r.finalRunout << ' ' << r.finalMaxHorizontalDisplacement << ' ' << r.finalTime << ' '
               << r.folder << '\n';
    });
    log << "Wrote " << dat.string() << "\n";

    const fs::path png = dir / "runoutTable.png";
    std::string title = table.parameter;
    for (char& ch : title)
        if (ch == '\'') ch = '"';
    std::string label = table.axisLabel;
    for (char& ch : label)
        if (ch == '\'') ch = '"';
    // Run-out from zero (or below, for a toe that moved back), so that small differences between
    // the cases do not look like large ones.
    double lo = 0, hi = 0;
    for (const auto& r : table.rows) {
        lo = std::min({lo, r.finalRunout, r.finalMaxHorizontalDisplacement});
        hi = std::max({hi, r.finalRunout, r.finalMaxHorizontalDisplacement});
    }
    if (hi <= lo) hi = lo + 1;
    std::ostringstream range;
    range << std::setprecision(10) << "set yrange [" << lo - 0.05 * (hi - lo) * (lo < 0) << ":" << hi + 0.15 * (hi - lo) << "]\n";
    // The maximum horizontal displacement is drawn too unless it is the definition itself.
    const bool both = table.method != "maxHorizontalDisplacement";
    const std::string commands = "set title 'Final run-out against " + title + " (" + table.method + ")'\n"
                                 "set xlabel '" + label + "'\nset ylabel 'run-out [m]'\nset grid\nset key bottom right\n"
                                 "set offsets graph 0.05, graph 0.05, 0, 0\n" + range.str() +
                                 "plot " + gnuplotQuoted(dat) + " using 1:2 with linespoints lw 2 pt 7 ps 1.2 title 'final run-out'" +
                                 (both ? ", \\\n     '' using 1:3 with linespoints lw 1 dt 2 pt 6 title 'final max horizontal displacement'\n"
                                       : std::string("\n"));
    std::string why;
    if (renderGnuplotPng(png, commands, why)) log << "Wrote " << png.string() << "\n";
    else log << "No figure: " << why << "\n";
}

void printRunoutTable(std::ostream& os, const RunoutTable& table)
{
    os << "Run-out (" << table.definition << ")\n";
    const std::string head = table.axisLabel;
    const int w0 = std::max<int>(12, static_cast<int>(head.size()) + 2);
    os << std::left << std::setw(w0) << head << std::right << std::setw(16) << "runout [m]" << std::setw(22) << "maxHorizontalD [m]"
       << std::setw(14) << "finalTime [s]" << "  case\n";
    const auto old = os.precision(6);
    for (const auto& r : table.rows)
        os << std::left << std::setw(w0) << r.parameter << std::right << std::setw(16) << r.finalRunout << std::setw(22)
           << r.finalMaxHorizontalDisplacement << std::setw(14) << r.finalTime << "  " << r.folder << "\n";
    os.precision(old);
}

} // namespace periSlide
