#include "statistics/StudyStatistics.hpp"

#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/FoamFile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace periSlide {

namespace {

namespace fs = std::filesystem;

const std::string allGroup = "all";
// Keys of the statistics file's top level and of a group's dictionary: no group or scalar may
// take them.
const std::vector<std::string> reservedGroupNames{"FoamFile", "all", "scalar", "groups", "scalars", "definitions",
                                                  "bootstrapResamples", "bootstrapSeed", "confidenceLevel", "exceedanceAlpha"};
const std::vector<std::string> statisticKeys{"count", "mean", "standardDeviation", "CoV", "median", "min", "max",
                                             "quantile5", "quantile16", "quantile25", "quantile75", "quantile84",
                                             "quantile95", "meanConfidenceInterval", "confidenceLevel"};

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

std::string joined(const std::vector<std::string>& v)
{
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
    return s;
}

// Whether `name` reads back from a dictionary as exactly that keyword (the reader decides).
bool isKeyword(const std::string& name)
{
    if (name.empty() || name.find_first_of("$#\"'") != std::string::npos) return false;
    try {
        const Dictionary d = Dictionary::parse(name + " 0;");
        return d.keys() == std::vector<std::string>{name};
    } catch (const Error&) {
        return false;
    }
}

void checkName(const std::string& kind, const std::string& name, const std::string& member, const std::vector<std::string>& reserved)
{
    if (!isKeyword(name))
        throw Error("study statistics: " + kind + " '" + name + "' of member '" + member +
                    "' cannot be a dictionary keyword (use letters, digits, '_', '-', '.')");
    if (contains(reserved, name))
        throw Error("study statistics: " + kind + " '" + name + "' of member '" + member + "' is a reserved name (" + joined(reserved) + ")");
}

Dictionary scalarDictionary(const SampleStatistics& s)
{
    Dictionary d;
    d.setValue("count", static_cast<std::int64_t>(s.count));
    d.setValue("mean", s.mean);
    d.setValue("standardDeviation", s.standardDeviation);
    d.setValue("CoV", s.coefficientOfVariation);
    d.setValue("median", s.median);
    d.setValue("min", s.min);
    d.setValue("max", s.max);
    d.setValue("quantile5", s.quantile5);
    d.setValue("quantile16", s.quantile16);
    d.setValue("quantile25", s.quantile25);
    d.setValue("quantile75", s.quantile75);
    d.setValue("quantile84", s.quantile84);
    d.setValue("quantile95", s.quantile95);
    d.setValue("meanConfidenceInterval", std::vector<double>{s.meanConfidenceInterval.low, s.meanConfidenceInterval.high});
    d.setValue("confidenceLevel", s.meanConfidenceInterval.level);
    return d;
}

Value unsignedInteger(std::uint64_t n)
{
    Value v = Value::integer(0);
    v.text = std::to_string(n);
    return v;
}

} // namespace

std::string tableNumber(double x) { return std::isnan(x) ? "nan" : formatNumber(x); }

std::string tableWord(const std::string& s)
{
    if (s.empty()) return "-";
    if (s.find_first_of(" \t\"") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? '\'' : c;
    return q + "\"";
}

const SampleStatistics& GroupStatistics::of(const std::string& scalar) const
{
    std::vector<std::string> names;
    for (const auto& s : scalars) {
        if (s.scalar == scalar) return s.statistics;
        names.push_back(s.scalar);
    }
    throw Error("study statistics: group '" + name + "' has no statistics of '" + scalar + "'; there are: " + joined(names));
}

const GroupStatistics& StudyStatistics::group(const std::string& name) const
{
    std::vector<std::string> names;
    for (const auto& g : groups) {
        if (g.name == name) return g;
        names.push_back(g.name);
    }
    throw Error("study statistics: no group '" + name + "'; there are: " + joined(names));
}

std::vector<double> groupValues(const StudyResults& results, const GroupStatistics& group, const std::string& scalar)
{
    std::vector<double> values;
    values.reserve(group.members.size());
    for (std::size_t i : group.members) {
        const StudyMember& m = results.members.at(i);
        const auto it = m.scalars.find(scalar);
        if (it == m.scalars.end()) throw Error("study statistics: member '" + m.name + "' has no scalar '" + scalar + "'");
        values.push_back(it->second);
    }
    return values;
}

StudyStatistics computeStudyStatistics(const StudyResults& results, const StudyStatisticsOptions& options)
{
    StudyStatistics st;
    st.options = options;
    const auto& members = results.members;
    if (members.empty()) throw Error("study statistics: the study has no finished members (n = 0); nothing to summarise");
    if (!isKeyword(options.scalar) || contains(statisticKeys, options.scalar))
        throw Error("study statistics: the scalar '" + options.scalar + "' cannot be a key of the statistics file");

    // Groups: all members have one, or none has.
    const auto firstGrouped = std::find_if(members.begin(), members.end(), [](const StudyMember& m) { return !m.group.empty(); });
    const bool grouped = firstGrouped != members.end() || !options.groups.empty();
    std::vector<std::string> order;
    for (const StudyMember& m : members) {
        if (grouped && m.group.empty())
            throw Error("study statistics: member '" + m.name + "' has no group, but " +
                        (firstGrouped != members.end() ? "member '" + firstGrouped->name + "' has group '" + firstGrouped->group + "'"
                                                       : "the study lists groups (" + joined(options.groups) + ")") +
                        "; give every member a group, or none");
        if (grouped && !contains(order, m.group)) {
            checkName("group", m.group, m.name, reservedGroupNames);
            order.push_back(m.group);
        }
    }
    if (!options.groups.empty()) {
        for (const std::string& g : order)
            if (!contains(options.groups, g))
                throw Error("study statistics: group '" + g + "' is not among the study's groups (" + joined(options.groups) + ")");
        for (std::size_t i = 0; i < options.groups.size(); ++i) {
            const std::string& g = options.groups[i];
            if (std::find(options.groups.begin(), options.groups.begin() + static_cast<std::ptrdiff_t>(i), g) != options.groups.begin() + static_cast<std::ptrdiff_t>(i))
                throw Error("study statistics: group '" + g + "' is listed twice in the study's groups (" + joined(options.groups) + ")");
            if (!contains(order, g))
                throw Error("study statistics: group '" + g + "' has no finished members (n = 0); every group needs at least one");
            checkName("group", g, "(the options)", reservedGroupNames);
        }
        order = options.groups;
    }

    // Scalars: the primary one every member must have; the others where every member has them.
    std::map<std::string, std::size_t> seen;
    for (const StudyMember& m : members) {
        if (!m.scalars.count(options.scalar))
            throw Error("study statistics: member '" + m.name + "' has no scalar '" + options.scalar + "' (it has: " + [&] {
                std::vector<std::string> names;
                for (const auto& [k, v] : m.scalars) names.push_back(k);
                return names.empty() ? std::string("none") : joined(names);
            }() + ")");
        for (const auto& [k, v] : m.scalars) ++seen[k];
    }
    st.scalars.push_back(options.scalar);
    for (const auto& [k, n] : seen) {
        if (k == options.scalar) continue;
        if (n == members.size()) {
            if (!isKeyword(k) || contains(statisticKeys, k))
                throw Error("study statistics: scalar '" + k + "' cannot be a key of the statistics file (reserved: " + joined(statisticKeys) + ")");
            st.scalars.push_back(k);
        } else {
            st.partialScalars.push_back(k);
        }
    }

    for (const std::string& g : order) st.groups.push_back(GroupStatistics{g, {}, {}});
    st.groups.push_back(GroupStatistics{allGroup, {}, {}});
    for (std::size_t i = 0; i < members.size(); ++i) {
        if (grouped) {
            const auto it = std::find(order.begin(), order.end(), members[i].group);
            st.groups[static_cast<std::size_t>(it - order.begin())].members.push_back(i);
        }
        st.groups.back().members.push_back(i);
    }
    for (GroupStatistics& g : st.groups)
        for (const std::string& s : st.scalars)
            g.scalars.push_back({s, computeSampleStatistics(groupValues(results, g, s), s + " of group '" + g.name + "'", options.bootstrap)});
    return st;
}

Histogram computeHistogram(const StudyResults& results, const StudyStatistics& st)
{
    const SampleStatistics& all = st.all().of(st.options.scalar);
    std::size_t bins = st.options.histogramBins;
    if (bins == 0) bins = static_cast<std::size_t>(std::ceil(std::log2(static_cast<double>(all.count)))) + 1;
    double lo = all.min, hi = all.max;
    if (hi == lo) {
        // One value: a single bin around it, a tenth of it wide (1 wide for 0).
        const double half = lo == 0 ? 0.5 : 0.05 * std::abs(lo);
        lo -= half;
        hi += half;
        bins = 1;
    }
    Histogram h;
    const double width = (hi - lo) / static_cast<double>(bins);
    for (std::size_t b = 0; b <= bins; ++b) h.edges.push_back(b == bins ? hi : lo + width * static_cast<double>(b));
    for (const GroupStatistics& g : st.groups) {
        std::vector<std::size_t> counts(bins, 0);
        for (double x : groupValues(results, g, st.options.scalar)) {
            auto b = static_cast<std::size_t>(std::floor((x - lo) / width));
            b = std::min(b, bins - 1);
            // The computed index may be one off where x lies on an edge; the edges decide.
            while (b > 0 && x < h.edges[b]) --b;
            while (b + 1 < bins && x >= h.edges[b + 1]) ++b;
            ++counts[b];
        }
        h.counts.push_back(std::move(counts));
    }
    return h;
}

void writeStatisticsDictionary(const fs::path& file, const StudyStatistics& st)
{
    Dictionary d("statistics");
    d.setValue("scalar", st.options.scalar);
    std::vector<std::string> groups;
    for (const auto& g : st.groups)
        if (st.grouped() && g.name != allGroup) groups.push_back(g.name);
    d.setValue("groups", groups);
    d.setValue("scalars", st.scalars);
    d.setValue("confidenceLevel", st.options.bootstrap.level);
    d.setValue("bootstrapResamples", static_cast<std::int64_t>(st.options.bootstrap.resamples));
    d.set("bootstrapSeed", unsignedInteger(st.options.bootstrap.seed));
    d.setValue("exceedanceAlpha", st.options.exceedanceAlpha);
    Dictionary defs;
    defs.set("standardDeviation", Value::string("sample standard deviation, n - 1 in the denominator"));
    defs.set("CoV", Value::string("standardDeviation / mean"));
    defs.set("quantile", Value::string("Hyndman & Fan (1996) type 7, linear interpolation (R's and numpy's default, python "
                                       "statistics.quantiles method='inclusive'); median = quantile 0.5"));
    defs.set("meanConfidenceInterval",
             Value::string("bootstrap percentile interval of the mean: " + std::to_string(st.options.bootstrap.resamples) +
                           " resamples with replacement, std::mt19937_64 seeded with bootstrapSeed, type-7 quantiles of the resample means"));
    defs.set("nan", Value::string("undefined: the standard deviation, CoV and interval of a single member; the CoV where the mean is 0"));
    d.addSubDict("definitions", std::move(defs));
    for (const GroupStatistics& g : st.groups) {
        Dictionary gd;
        const SampleStatistics& p = g.of(st.options.scalar);
        gd.setValue("count", static_cast<std::int64_t>(p.count));
        gd.setValue("mean", p.mean);
        gd.setValue("standardDeviation", p.standardDeviation);
        gd.setValue("CoV", p.coefficientOfVariation);
        gd.setValue("median", p.median);
        gd.setValue("min", p.min);
        gd.setValue("max", p.max);
        for (const ScalarStatistics& s : g.scalars) gd.addSubDict(s.scalar, scalarDictionary(s.statistics));
        d.addSubDict(g.name, std::move(gd));
    }
    FoamFileHeader header;
    header.object = "statistics";
    writeDictionaryFile(file, d, header);
}

void writeMembersTable(const fs::path& file, const StudyResults& results, const StudyStatistics& st)
{
    std::set<std::string> factorSet, scalarSet;
    for (const StudyMember& m : results.members) {
        for (const auto& [k, v] : m.factors) factorSet.insert(k);
        for (const auto& [k, v] : m.scalars) scalarSet.insert(k);
    }
    writeFileAtomically(file, [&](std::ostream& os) {
        os << "# Members of the study (finished ones), in the study's order; missing factor: -, missing scalar: nan\n"
           << "# primary scalar: " << st.options.scalar << "\n# columns:";
        int column = 1;
        for (const std::string& c : {std::string("index"), std::string("name"), std::string("group")}) os << ' ' << column++ << ':' << c;
        for (const auto& f : factorSet) os << ' ' << column++ << ':' << f;
        for (const auto& s : scalarSet) os << ' ' << column++ << ':' << s;
        os << "\n";
        for (std::size_t i = 0; i < results.members.size(); ++i) {
            const StudyMember& m = results.members[i];
            os << i + 1 << ' ' << tableWord(m.name) << ' ' << tableWord(m.group);
            for (const auto& f : factorSet) {
                const auto it = m.factors.find(f);
                os << ' ' << tableWord(it == m.factors.end() ? "" : it->second);
            }
            for (const auto& s : scalarSet) {
                const auto it = m.scalars.find(s);
                os << ' ' << tableNumber(it == m.scalars.end() ? std::numeric_limits<double>::quiet_NaN() : it->second);
            }
            os << '\n';
        }
    });
}

void writeGroupTable(const fs::path& file, const StudyStatistics& st)
{
    writeFileAtomically(file, [&](std::ostream& os) {
        os << "# Statistics of " << st.options.scalar << " per group (standard deviation with n - 1; quantiles type 7;\n"
           << "# meanLow meanHigh: bootstrap percentile interval of the mean at level " << formatNumber(st.options.bootstrap.level) << ")\n"
           << "# group count mean standardDeviation CoV min max median quantile25 quantile75 meanLow meanHigh\n";
        for (const GroupStatistics& g : st.groups) {
            const SampleStatistics& s = g.of(st.options.scalar);
            os << tableWord(g.name) << ' ' << s.count;
            for (double x : {s.mean, s.standardDeviation, s.coefficientOfVariation, s.min, s.max, s.median, s.quantile25, s.quantile75,
                             s.meanConfidenceInterval.low, s.meanConfidenceInterval.high})
                os << ' ' << tableNumber(x);
            os << '\n';
        }
    });
}

void writeConvergenceTable(const fs::path& file, const StudyResults& results, const StudyStatistics& st)
{
    writeFileAtomically(file, [&](std::ostream& os) {
        os << "# Running statistics of " << st.options.scalar << " against the number of members n, in the study's order\n"
           << "# one block per group (gnuplot index 0, 1, ...), the last one all members\n";
        for (std::size_t gi = 0; gi < st.groups.size(); ++gi) {
            const GroupStatistics& g = st.groups[gi];
            const RunningStatistics r = runningStatistics(groupValues(results, g, st.options.scalar), g.name);
            if (gi > 0) os << "\n\n";
            os << "# index " << gi << ": group " << g.name << "\n# n mean standardDeviation CoV\n";
            for (std::size_t k = 0; k < r.mean.size(); ++k)
                os << k + 1 << ' ' << tableNumber(r.mean[k]) << ' ' << tableNumber(r.standardDeviation[k]) << ' '
                   << tableNumber(r.coefficientOfVariation[k]) << '\n';
        }
    });
}

void writeExceedanceTable(const fs::path& file, const StudyResults& results, const StudyStatistics& st)
{
    writeFileAtomically(file, [&](std::ostream& os) {
        os << "# Empirical exceedance probability P(X > x) of " << st.options.scalar << " at each distinct value, with the\n"
           << "# Dvoretzky-Kiefer-Wolfowitz band P +- sqrt(ln(2/alpha)/(2n)), alpha = " << formatNumber(st.options.exceedanceAlpha)
           << ", clipped to [0, 1]\n# one block per group (gnuplot index 0, 1, ...), the last one all members\n";
        for (std::size_t gi = 0; gi < st.groups.size(); ++gi) {
            const GroupStatistics& g = st.groups[gi];
            const auto curve = exceedanceCurve(groupValues(results, g, st.options.scalar), st.options.exceedanceAlpha, g.name);
            if (gi > 0) os << "\n\n";
            os << "# index " << gi << ": group " << g.name << ", n = " << g.members.size() << ", epsilon = "
               << tableNumber(dkwEpsilon(g.members.size(), st.options.exceedanceAlpha)) << "\n# x P lower upper\n";
            for (const auto& p : curve)
                os << tableNumber(p.x) << ' ' << tableNumber(p.probability) << ' ' << tableNumber(p.lower) << ' ' << tableNumber(p.upper) << '\n';
        }
    });
}

void writeHistogramTable(const fs::path& file, const StudyResults& results, const StudyStatistics& st)
{
    const Histogram h = computeHistogram(results, st);
    writeFileAtomically(file, [&](std::ostream& os) {
        const std::size_t n = st.all().members.size();
        os << "# Histogram of " << st.options.scalar << " over all members: " << h.edges.size() - 1
           << " bins of equal width (the last closed)\n# index 0: low high centre count density";
        for (const GroupStatistics& g : st.groups)
            if (st.grouped() && g.name != allGroup) os << " count:" << g.name;
        os << "\n";
        for (std::size_t b = 0; b + 1 < h.edges.size(); ++b) {
            const double width = h.edges[b + 1] - h.edges[b];
            const std::size_t count = h.counts.back()[b];
            os << tableNumber(h.edges[b]) << ' ' << tableNumber(h.edges[b + 1]) << ' ' << tableNumber(0.5 * (h.edges[b] + h.edges[b + 1]))
               << ' ' << count << ' ' << tableNumber(static_cast<double>(count) / (static_cast<double>(n) * width));
            if (st.grouped())
                for (std::size_t gi = 0; gi + 1 < st.groups.size(); ++gi) os << ' ' << h.counts[gi][b];
            os << '\n';
        }
        os << "\n\n# index 1: the members' values: sample value group name (group numbered from 1 in the order above; 0 without groups)\n";
        for (std::size_t i = 0; i < results.members.size(); ++i) {
            const StudyMember& m = results.members[i];
            std::size_t group = 0;
            if (st.grouped())
                for (std::size_t gi = 0; gi + 1 < st.groups.size(); ++gi)
                    if (st.groups[gi].name == m.group) group = gi + 1;
            os << i + 1 << ' ' << tableNumber(m.scalars.at(st.options.scalar)) << ' ' << group << ' ' << tableWord(m.name) << '\n';
        }
    });
}

void writeStudyStatisticsFiles(const fs::path& dir, const StudyResults& results, const StudyStatistics& st, std::ostream& log)
{
    fs::create_directories(dir);
    const auto wrote = [&](const fs::path& p) { log << "Wrote " << p.string() << "\n"; };
    writeStatisticsDictionary(dir / "statistics", st);
    wrote(dir / "statistics");
    writeMembersTable(dir / "members.dat", results, st);
    wrote(dir / "members.dat");
    writeGroupTable(dir / "groupTable.dat", st);
    wrote(dir / "groupTable.dat");
    writeConvergenceTable(dir / "convergence.dat", results, st);
    wrote(dir / "convergence.dat");
    writeExceedanceTable(dir / "exceedance.dat", results, st);
    wrote(dir / "exceedance.dat");
    writeHistogramTable(dir / "histogram.dat", results, st);
    wrote(dir / "histogram.dat");
    if (!st.partialScalars.empty())
        log << "Not summarised (only some members have them): " << joined(st.partialScalars) << "\n";
}

StudyStatistics writeStudyStatistics(const fs::path& dir, const StudyResults& results, const StudyStatisticsOptions& options,
                                     std::ostream& log)
{
    StudyStatistics st = computeStudyStatistics(results, options);
    writeStudyStatisticsFiles(dir, results, st, log);
    return st;
}

} // namespace periSlide
