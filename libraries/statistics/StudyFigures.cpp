#include "statistics/StudyFigures.hpp"

#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/FieldUnits.hpp"
#include "core/GnuplotFigure.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

namespace periSlide {

namespace {

namespace fs = std::filesystem;

const std::size_t manyMembers = 10; // from here on a running mean and an exceedance curve say something

std::optional<double> numberOf(const std::string& text)
{
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+') ++first;
    double x = 0;
    const auto [ptr, ec] = std::from_chars(first, last, x);
    if (first == last || ec != std::errc() || ptr != last || !std::isfinite(x)) return std::nullopt;
    return x;
}

std::string joined(const std::vector<std::string>& v)
{
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
    return s;
}

/// Each member's level of `factor`; an Error naming the first member without it.
std::vector<std::string> levelsOf(const StudyResults& results, const std::string& factor, const std::string& purpose)
{
    std::vector<std::string> levels;
    for (const StudyMember& m : results.members) {
        const auto it = m.factors.find(factor);
        if (it == m.factors.end()) {
            std::vector<std::string> names;
            for (const auto& [k, v] : m.factors) names.push_back(k);
            throw Error("study figures: the factor '" + factor + "' named for " + purpose + " is not a factor of member '" + m.name +
                        "' (its factors: " + (names.empty() ? std::string("none") : joined(names)) + ")");
        }
        levels.push_back(it->second);
    }
    return levels;
}

/// The distinct levels: ascending where all are numbers, else in the order of first appearance.
std::vector<std::string> distinctLevels(const std::vector<std::string>& levels)
{
    std::vector<std::string> distinct;
    for (const auto& l : levels)
        if (std::find(distinct.begin(), distinct.end(), l) == distinct.end()) distinct.push_back(l);
    if (std::all_of(distinct.begin(), distinct.end(), [](const std::string& l) { return numberOf(l).has_value(); }))
        std::stable_sort(distinct.begin(), distinct.end(), [](const std::string& a, const std::string& b) { return *numberOf(a) < *numberOf(b); });
    return distinct;
}

bool allNumeric(const std::vector<std::string>& levels)
{
    return std::all_of(levels.begin(), levels.end(), [](const std::string& l) { return numberOf(l).has_value(); });
}

/// A string in a gnuplot script (single quotes, '' for a quote).
std::string gp(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
    return q + "'";
}

std::string fileNamePart(const std::string& s)
{
    std::string out;
    for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.') ? c : '_';
    if (!out.empty()) out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
    return out;
}

/// Four significant digits, for labels.
std::string shortNumber(double x)
{
    std::ostringstream os;
    os.precision(4);
    os << x;
    return os.str();
}

// Colours: groups take gnuplot's line types 1, 2, ...; all members are black.
std::string colour(const StudyStatistics& st, std::size_t gi)
{
    return st.groups[gi].name == "all" && gi + 1 == st.groups.size() ? "lc rgb 'black'" : "lc " + std::to_string(gi + 1);
}

struct Writer {
    fs::path dir;
    const StudyResults& results;
    const StudyStatistics& st;
    const FigureOptions& options;
    std::ostream& log;
    FiguresWritten written;

    std::string scalar() const { return st.options.scalar; }

    void table(const fs::path& file)
    {
        written.tables.push_back(file);
        log << "Wrote " << file.string() << "\n";
    }

    void figure(const std::string& name, const std::string& commands, int height = 0)
    {
        const fs::path png = dir / name;
        std::string why;
        if (renderGnuplotPng(png, "set termoption noenhanced\n" + commands, why, options.width, height > 0 ? height : options.height)) {
            written.figures.push_back(png);
            log << "Wrote " << png.string() << "\n";
        } else {
            written.notMade.push_back(name + ": " + why);
            log << "No figure " << name << ": " << why << "\n";
        }
    }

    void histogram()
    {
        const fs::path dat = dir / "histogram.dat";
        writeHistogramTable(dat, results, st);
        table(dat);
        const SampleStatistics& all = st.all().of(scalar());
        const Histogram bins = computeHistogram(results, st);
        const auto& counts = bins.counts.back();
        const std::size_t tallest = *std::max_element(counts.begin(), counts.end());
        std::ostringstream os;
        os << "set title " << gp("Histogram of " + scalar() + " (" + std::to_string(all.count) + " members)") << "\n"
           << "set xlabel " << gp(labelWithUnit(scalar())) << "\nset ylabel 'members per bin'\nset y2label 'sample number'\n"
           << "set ytics nomirror\nset y2tics\nset yrange [0:" << 1.15 * static_cast<double>(tallest) << "]\nset y2range [0:"
           << all.count + 1 << "]\nset grid\nset offsets graph 0.02, graph 0.02, 0, 0\n"
           << "set style fill transparent solid 0.35 border\nset key outside top center horizontal\n"
           << "set arrow 1 from " << tableNumber(all.mean) << ", graph 0 to " << tableNumber(all.mean)
           << ", graph 1 nohead lw 2 dt 2 lc rgb 'black'\n"
           << "plot " << gnuplotQuoted(dat) << " index 0 using 3:4:($2-$1) with boxes lc rgb '#4477aa' title 'members per bin'";
        if (st.grouped()) {
            for (std::size_t gi = 0; gi + 1 < st.groups.size(); ++gi)
                os << ", \\\n     '' index 1 using 2:($3 == " << gi + 1 << " ? $1 : NaN) axes x1y2 with points pt 7 ps 0.8 " << colour(st, gi)
                   << " title " << gp(st.groups[gi].name);
        } else {
            os << ", \\\n     '' index 1 using 2:1 axes x1y2 with points pt 7 ps 0.8 lc rgb '#aa3377' title 'members (sample number)'";
        }
        os << ", \\\n     NaN with lines lw 2 dt 2 lc rgb 'black' title " << gp("mean " + shortNumber(all.mean)) << "\n";
        figure("histogram.png", os.str());
    }

    // The groups drawn as boxes: each group, then all; without groups only all.
    std::vector<std::size_t> boxGroups() const
    {
        std::vector<std::size_t> out;
        for (std::size_t gi = 0; gi < st.groups.size(); ++gi) out.push_back(gi);
        return out;
    }

    void boxPlots()
    {
        const fs::path dat = dir / "boxPlots.dat";
        const auto groups = boxGroups();
        writeFileAtomically(dat, [&](std::ostream& os) {
            os << "# Box plots of " << scalar() << ": index k (k = 0 .. " << groups.size() - 1
               << ") one group's values (value member); index " << groups.size() << " the means (position mean group)\n"
               << "# The boxes are gnuplot's (its quartile rule, whiskers to 1.5 IQR); type-7 quartiles: groupTable.dat\n";
            for (std::size_t k = 0; k < groups.size(); ++k) {
                const GroupStatistics& g = st.groups[groups[k]];
                os << (k > 0 ? "\n\n" : "") << "# index " << k << ": group " << g.name << "\n";
                const auto values = groupValues(results, g, scalar());
                for (std::size_t i = 0; i < values.size(); ++i) os << tableNumber(values[i]) << ' ' << tableWord(results.members[g.members[i]].name) << '\n';
            }
            os << "\n\n# index " << groups.size() << ": the mean of each group\n";
            for (std::size_t k = 0; k < groups.size(); ++k)
                os << k + 1 << ' ' << tableNumber(st.groups[groups[k]].of(scalar()).mean) << ' ' << tableWord(st.groups[groups[k]].name) << '\n';
        });
        table(dat);
        std::ostringstream os;
        os << "set title " << gp(scalar() + " per group") << "\nset ylabel " << gp(labelWithUnit(scalar())) << "\nset grid ytics\n"
           << "set style fill solid 0.3 border\nset style boxplot outliers pointtype 6\nset boxwidth 0.5\n"
           << "set xrange [0.4:" << groups.size() + 0.6 << "]\nset xtics (";
        for (std::size_t k = 0; k < groups.size(); ++k) os << (k ? ", " : "") << gp(st.groups[groups[k]].name) << ' ' << k + 1;
        os << ")\nset key outside top center horizontal\nset offsets 0, 0, graph 0.05, graph 0.05\nplot ";
        for (std::size_t k = 0; k < groups.size(); ++k)
            os << (k ? ", \\\n     " : "") << gnuplotQuoted(dat) << " index " << k << " using (" << k + 1 << "):1 with boxplot "
               << colour(st, groups[k]) << " notitle";
        os << ", \\\n     " << gnuplotQuoted(dat) << " index " << groups.size() << " using 1:2 with points pt 5 ps 1.3 lc rgb 'black' title 'mean'\n";
        figure("boxPlots.png", os.str());
    }

    void convergence()
    {
        const fs::path dat = dir / "convergence.dat";
        writeConvergenceTable(dat, results, st);
        table(dat);
        std::ostringstream os;
        const auto plot = [&](int column) {
            os << "plot ";
            for (std::size_t gi = 0; gi < st.groups.size(); ++gi)
                os << (gi ? ", \\\n     " : "") << gnuplotQuoted(dat) << " index " << gi << " using 1:" << column << " with lines "
                   << (gi + 1 == st.groups.size() ? "lw 2.5 " : "lw 1.5 ") << colour(st, gi) << " title " << gp(st.groups[gi].name);
            os << "\n";
        };
        os << "set multiplot layout 2,1\nset grid\nset key outside right\nset xlabel 'number of members n'\n"
           << "set title " << gp("Running mean of " + scalar()) << "\nset ylabel " << gp(fieldQuantity(scalar()) ? "mean [" + fieldQuantity(scalar())->unit + "]" : std::string("mean")) << "\n";
        plot(2);
        os << "set title " << gp("Running coefficient of variation of " + scalar()) << "\nset ylabel 'CoV [-]'\n";
        plot(4);
        os << "unset multiplot\n";
        figure("convergence.png", os.str(), options.height * 4 / 3);
    }

    void exceedance()
    {
        const fs::path dat = dir / "exceedance.dat";
        writeExceedanceTable(dat, results, st);
        table(dat);
        const std::size_t all = st.groups.size() - 1;
        const std::string level = formatNumber(100 * (1 - st.options.exceedanceAlpha));
        std::ostringstream os;
        os << "set title " << gp("Exceedance probability of " + scalar()) << "\nset xlabel " << gp(labelWithUnit(scalar()))
           << "\nset ylabel 'P(X > x)'\nset yrange [0:1.02]\nset grid\nset key top right\nset offsets graph 0.03, graph 0.03, 0, 0\n"
           << "plot " << gnuplotQuoted(dat) << " index " << all << " using 1:3 with steps dt 2 lc rgb 'gray40' title "
           << gp("DKW " + level + " % band (all)") << ", \\\n     '' index " << all << " using 1:4 with steps dt 2 lc rgb 'gray40' notitle";
        for (std::size_t gi = 0; gi < st.groups.size(); ++gi)
            os << ", \\\n     '' index " << gi << " using 1:2 with steps " << (gi == all ? "lw 2.5 " : "lw 1.5 ") << colour(st, gi)
               << " title " << gp(st.groups[gi].name);
        os << "\n";
        figure("exceedance.png", os.str());
    }

    void coupled(const std::string& recordFactor, const std::string& seriesFactor)
    {
        const auto records = levelsOf(results, recordFactor, "the coupled figure's x");
        const auto series = levelsOf(results, seriesFactor, "the coupled figure's series");
        const auto recordLevels = distinctLevels(records), seriesLevels = distinctLevels(series);
        const auto position = [&](const std::string& r) {
            return static_cast<std::size_t>(std::find(recordLevels.begin(), recordLevels.end(), r) - recordLevels.begin()) + 1;
        };
        const double S = static_cast<double>(seriesLevels.size());
        const fs::path dat = dir / "coupled.dat";
        writeFileAtomically(dat, [&](std::ostream& os) {
            os << "# Coupled design: " << scalar() << " per level of " << recordFactor << " (x) and of " << seriesFactor << " (series)\n"
               << "# x positions:";
            for (std::size_t r = 0; r < recordLevels.size(); ++r) os << ' ' << r + 1 << ':' << tableWord(recordLevels[r]);
            os << "\n# index s (s = 0 .. " << seriesLevels.size() - 1 << "): one level of " << seriesFactor
               << ": plotPosition position value member (plotPosition: shifted by series so that points do not overlap)\n"
               << "# index " << seriesLevels.size() << ": per level of " << recordFactor << ": position mean min max count level\n";
            for (std::size_t s = 0; s < seriesLevels.size(); ++s) {
                os << (s ? "\n\n" : "") << "# index " << s << ": " << seriesFactor << " " << seriesLevels[s] << "\n";
                const double shift = (static_cast<double>(s) - (S - 1) / 2) * 0.5 / S;
                for (std::size_t i = 0; i < results.members.size(); ++i)
                    if (series[i] == seriesLevels[s])
                        os << tableNumber(static_cast<double>(position(records[i])) + shift) << ' ' << position(records[i]) << ' '
                           << tableNumber(results.members[i].scalars.at(scalar())) << ' ' << tableWord(results.members[i].name) << '\n';
            }
            os << "\n\n# index " << seriesLevels.size() << ": the statistics of each level of " << recordFactor << "\n";
            for (std::size_t r = 0; r < recordLevels.size(); ++r) {
                std::vector<double> v;
                for (std::size_t i = 0; i < results.members.size(); ++i)
                    if (records[i] == recordLevels[r]) v.push_back(results.members[i].scalars.at(scalar()));
                os << r + 1 << ' ' << tableNumber(sampleMean(v)) << ' ' << tableNumber(*std::min_element(v.begin(), v.end())) << ' '
                   << tableNumber(*std::max_element(v.begin(), v.end())) << ' ' << v.size() << ' ' << tableWord(recordLevels[r]) << '\n';
            }
        });
        table(dat);
        std::ostringstream os;
        os << "set title " << gp(scalar() + " per " + recordFactor + ", one series per " + seriesFactor) << "\nset xlabel " << gp(recordFactor)
           << "\nset ylabel " << gp(labelWithUnit(scalar())) << "\nset grid ytics\nset key outside right\nset offsets 0, 0, graph 0.05, graph 0.05\n"
           << "set xrange [0.5:" << recordLevels.size() + 0.5 << "]\nset xtics (";
        for (std::size_t r = 0; r < recordLevels.size(); ++r) os << (r ? ", " : "") << gp(recordLevels[r]) << ' ' << r + 1;
        os << ")" << (recordLevels.size() > 6 ? " rotate by -30" : "") << "\nplot ";
        for (std::size_t s = 0; s < seriesLevels.size(); ++s)
            os << (s ? ", \\\n     " : "") << gnuplotQuoted(dat) << " index " << s << " using 1:3 with points pt " << 5 + 2 * (s % 4)
               << " ps 1.1 lc " << s + 1 << " title " << gp(seriesFactor + " " + seriesLevels[s]);
        os << ", \\\n     " << gnuplotQuoted(dat) << " index " << seriesLevels.size()
           << " using 1:2:(0.35) with xerrorbars lw 2 pt 0 lc rgb 'black' title " << gp("mean per " + recordFactor) << "\n";
        figure("coupled.png", os.str());
    }

    /// x of each member: a factor's numeric level, or a member scalar.
    void sweep(const std::string& name, const std::vector<double>& x)
    {
        const std::string base = scalar() + "Against" + fileNamePart(name);
        const fs::path dat = dir / (base + ".dat");
        const std::size_t first = st.grouped() ? 0 : st.groups.size() - 1; // without groups: all only
        const std::size_t G = st.groups.size() - first;
        bool repeated = false;
        writeFileAtomically(dat, [&](std::ostream& os) {
            os << "# " << scalar() << " against " << name << "\n# index g (g = 0 .. " << G - 1
               << "): one group, one row per distinct " << name << ": x mean min max count\n"
               << "# index " << G << " + g: the members of group g: x value member\n";
            for (std::size_t k = 0; k < G; ++k) {
                const GroupStatistics& g = st.groups[first + k];
                std::map<double, std::vector<double>> byX;
                for (std::size_t i : g.members) byX[x[i]].push_back(results.members[i].scalars.at(scalar()));
                os << (k ? "\n\n" : "") << "# index " << k << ": group " << g.name << "\n";
                for (const auto& [xv, v] : byX) {
                    repeated = repeated || v.size() > 1;
                    os << tableNumber(xv) << ' ' << tableNumber(sampleMean(v)) << ' ' << tableNumber(*std::min_element(v.begin(), v.end()))
                       << ' ' << tableNumber(*std::max_element(v.begin(), v.end())) << ' ' << v.size() << '\n';
                }
            }
            for (std::size_t k = 0; k < G; ++k) {
                const GroupStatistics& g = st.groups[first + k];
                os << "\n\n# index " << G + k << ": the members of group " << g.name << "\n";
                for (std::size_t i : g.members)
                    os << tableNumber(x[i]) << ' ' << tableNumber(results.members[i].scalars.at(scalar())) << ' '
                       << tableWord(results.members[i].name) << '\n';
            }
        });
        table(dat);
        std::ostringstream os;
        os << "set title " << gp(scalar() + " against " + name) << "\nset xlabel " << gp(labelWithUnit(name)) << "\nset ylabel " << gp(labelWithUnit(scalar()))
           << "\nset grid\nset key top left\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nplot ";
        for (std::size_t k = 0; k < G; ++k) {
            const std::size_t gi = first + k;
            os << (k ? ", \\\n     " : "") << gnuplotQuoted(dat) << " index " << k << " using 1:2 with linespoints lw 2 pt 7 "
               << colour(st, gi) << " title " << gp(repeated ? st.groups[gi].name + " (mean)" : st.groups[gi].name);
            if (repeated && !(st.grouped() && gi + 1 == st.groups.size())) // all's points are the groups' ones
                os << ", \\\n     " << gnuplotQuoted(dat) << " index " << G + k << " using 1:2 with points pt 6 ps 0.8 " << colour(st, gi)
                   << " notitle";
        }
        os << "\n";
        figure(base + ".png", os.str());
    }
};

/// Factors present in every member with at least two levels, in name order.
std::vector<std::string> varyingFactors(const StudyResults& results)
{
    std::map<std::string, std::vector<std::string>> levels;
    for (const StudyMember& m : results.members)
        for (const auto& [k, v] : m.factors) levels[k].push_back(v);
    std::vector<std::string> out;
    for (const auto& [k, v] : levels)
        if (v.size() == results.members.size() && distinctLevels(v).size() > 1) out.push_back(k);
    return out;
}

bool fullyCrossed(const std::vector<std::string>& a, const std::vector<std::string>& b)
{
    std::map<std::pair<std::string, std::string>, int> cells;
    for (std::size_t i = 0; i < a.size(); ++i) ++cells[{a[i], b[i]}];
    if (cells.size() != distinctLevels(a).size() * distinctLevels(b).size()) return false;
    return std::all_of(cells.begin(), cells.end(), [](const auto& c) { return c.second == 1; });
}

} // namespace

FigurePlan chooseStudyFigures(const StudyResults& results, const FigureOptions& options)
{
    const StudyStatistics st = computeStudyStatistics(results, options.statistics);
    const std::size_t n = st.all().members.size();
    FigurePlan plan;
    const auto decide = [&](const std::optional<bool>& given, bool fromData, const std::string& what, const std::string& rule) {
        const bool on = given.value_or(fromData);
        plan.reasons.push_back(what + (on ? ": drawn" : ": not drawn") + (given ? " (as asked)" : " (" + rule + ")"));
        return on;
    };
    plan.histogram = decide(options.histogram, n >= 2, "histogram", "from 2 members; " + std::to_string(n) + " here");
    plan.boxPlots = decide(options.boxPlots, st.grouped(), "box plots", st.grouped() ? "the study has groups" : "the study has no groups");
    plan.convergence = decide(options.convergence, n >= manyMembers, "convergence",
                              "from " + std::to_string(manyMembers) + " members; " + std::to_string(n) + " here");
    plan.exceedance = decide(options.exceedance, n >= manyMembers, "exceedance",
                             "from " + std::to_string(manyMembers) + " members; " + std::to_string(n) + " here");

    if (!options.sweptFactor.empty()) {
        const auto levels = levelsOf(results, options.sweptFactor, "the sweep");
        for (std::size_t i = 0; i < levels.size(); ++i)
            if (!numberOf(levels[i]))
                throw Error("study figures: the swept factor '" + options.sweptFactor + "' of member '" + results.members[i].name + "' is '" +
                            levels[i] + "', not a number; only a factor with numeric levels can be on the x axis");
        plan.sweptFactor = options.sweptFactor;
        plan.reasons.push_back("sweep against " + plan.sweptFactor + ": drawn (as asked)");
    }
    if (!options.sweptScalar.empty()) {
        for (const StudyMember& m : results.members)
            if (!m.scalars.count(options.sweptScalar))
                throw Error("study figures: the scalar '" + options.sweptScalar + "' named for the x axis is not a scalar of member '" + m.name + "'");
        plan.sweptScalar = options.sweptScalar;
        plan.reasons.push_back("sweep against " + plan.sweptScalar + ": drawn (as asked)");
    }
    if (options.recordFactor.empty() != options.seriesFactor.empty())
        throw Error("study figures: the coupled figure needs both a record factor (x) and a series factor; given: " +
                    (options.recordFactor.empty() ? "series '" + options.seriesFactor + "'" : "record '" + options.recordFactor + "'"));
    if (!options.recordFactor.empty()) {
        if (options.recordFactor == options.seriesFactor)
            throw Error("study figures: the coupled figure's record and series factors are both '" + options.recordFactor + "'");
        levelsOf(results, options.recordFactor, "the coupled figure's x");
        levelsOf(results, options.seriesFactor, "the coupled figure's series");
        plan.recordFactor = options.recordFactor;
        plan.seriesFactor = options.seriesFactor;
        plan.reasons.push_back("coupled design " + plan.recordFactor + " x " + plan.seriesFactor + ": drawn (as asked)");
    }

    const bool named = !options.sweptFactor.empty() || !options.sweptScalar.empty() || !options.recordFactor.empty();
    if (options.chooseFromData && !named) {
        const auto varying = varyingFactors(results);
        if (varying.size() == 1) {
            const auto levels = levelsOf(results, varying[0], "the sweep");
            if (allNumeric(levels) && distinctLevels(levels).size() >= 3) {
                plan.sweptFactor = varying[0];
                plan.reasons.push_back("sweep against " + varying[0] + ": drawn (the one varying factor, numeric)");
            }
        } else if (varying.size() == 2) {
            const auto a = levelsOf(results, varying[0], ""), b = levelsOf(results, varying[1], "");
            if (fullyCrossed(a, b)) {
                const bool aNumeric = allNumeric(a), bNumeric = allNumeric(b);
                bool aOnX = distinctLevels(a).size() <= distinctLevels(b).size();
                if (aNumeric != bNumeric) aOnX = !aNumeric;
                plan.recordFactor = aOnX ? varying[0] : varying[1];
                plan.seriesFactor = aOnX ? varying[1] : varying[0];
                plan.reasons.push_back("coupled design " + plan.recordFactor + " x " + plan.seriesFactor +
                                       ": drawn (two varying factors, every pair of levels once)");
            }
        }
    }
    return plan;
}

FiguresWritten writeStudyFigures(const fs::path& dir, const StudyResults& results, const FigureOptions& options, std::ostream& log)
{
    const FigurePlan plan = chooseStudyFigures(results, options);
    const StudyStatistics st = computeStudyStatistics(results, options.statistics);
    fs::create_directories(dir);
    for (const auto& r : plan.reasons) log << "Figure " << r << "\n";
    Writer w{dir, results, st, options, log, {}};
    if (plan.histogram) w.histogram();
    if (plan.boxPlots) w.boxPlots();
    if (plan.convergence) w.convergence();
    if (plan.exceedance) w.exceedance();
    if (!plan.recordFactor.empty()) w.coupled(plan.recordFactor, plan.seriesFactor);
    if (!plan.sweptFactor.empty()) {
        const auto levels = levelsOf(results, plan.sweptFactor, "the sweep");
        std::vector<double> x;
        for (const auto& l : levels) x.push_back(*numberOf(l));
        w.sweep(plan.sweptFactor, x);
    }
    if (!plan.sweptScalar.empty()) {
        std::vector<double> x;
        for (const StudyMember& m : results.members) x.push_back(m.scalars.at(plan.sweptScalar));
        w.sweep(plan.sweptScalar, x);
    }
    return w.written;
}

} // namespace periSlide
