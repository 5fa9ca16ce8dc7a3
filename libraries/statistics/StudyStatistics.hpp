#pragma once
// The statistics of a Monte Carlo study's results (the method paper's section 3: Table 4, the
// data of Figs. 9, 12 and 13), written to one folder:
//
//   statistics        dictionary (FoamFile header, object statistics): one sub-dictionary per
//                     group (in the order of first appearance, or the order the options list) and
//                     one named `all`; each holds the primary scalar's (finalRunout's) count,
//                     mean, standardDeviation, CoV, median, min, max at its top level, and one
//                     sub-dictionary per scalar that every member has (the primary first, then
//                     alphabetically) with count, mean, standardDeviation, CoV, median, min, max,
//                     quantile5, quantile16, quantile25, quantile75, quantile84, quantile95,
//                     meanConfidenceInterval (low high) and confidenceLevel. Undefined values
//                     (n = 1) are written nan.
//   members.dat       one row per member: index, name, group, its factors, its scalars
//   groupTable.dat    one row per group and `all` (the paper's Table 4)
//   convergence.dat   running mean, standard deviation and CoV against n, one block per group
//   exceedance.dat    P(X > x) with its DKW band, one block per group
//   histogram.dat     the histogram's bins (block 0) and the members' values (block 1)
//
// The tables are gnuplot-readable: `#` header lines, blocks separated by two blank lines
// (gnuplot's `index`), undefined values written nan. All files are written atomically.
//
// Input errors (no members, a member without the primary scalar, a listed group without members,
// a group name that cannot be a dictionary keyword or is a reserved name) are Errors naming the
// member or the group.

#include "statistics/SampleStatistics.hpp"
#include "statistics/StudyResults.hpp"

#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace periSlide {

struct StudyStatisticsOptions {
    std::string scalar = "finalRunout";  // the primary scalar: top-level entries, tables, figures
    BootstrapOptions bootstrap;
    double exceedanceAlpha = 0.05;       // of the DKW band (0.05: 95 %)
    std::size_t histogramBins = 0;       // 0: Sturges' rule, ceil(log2 n) + 1
    /// The groups in the order to report them; empty: the order of first appearance. Every listed
    /// group must have a member, and every member's group must be listed.
    std::vector<std::string> groups;
};

struct ScalarStatistics {
    std::string scalar;
    SampleStatistics statistics;
};

struct GroupStatistics {
    std::string name;                    // the group, or "all"
    std::vector<std::size_t> members;    // indices into StudyResults::members, in the study's order
    std::vector<ScalarStatistics> scalars; // in the order of StudyStatistics::scalars
    /// The statistics of one scalar; an Error naming the scalars there are if it is not there.
    const SampleStatistics& of(const std::string& scalar) const;
};

struct StudyStatistics {
    StudyStatisticsOptions options;
    std::vector<std::string> scalars;    // the primary first, then every other scalar all members have
    std::vector<std::string> partialScalars; // scalars only some members have (not summarised)
    std::vector<GroupStatistics> groups; // one per group, then "all" (the only one without groups)
    bool grouped() const { return groups.size() > 1; }
    const GroupStatistics& group(const std::string& name) const;
    const GroupStatistics& all() const { return groups.back(); }
};

StudyStatistics computeStudyStatistics(const StudyResults& results, const StudyStatisticsOptions& options = {});

/// The values of `scalar` of a group's members, in the study's order.
std::vector<double> groupValues(const StudyResults& results, const GroupStatistics& group, const std::string& scalar);

/// The bins of the histogram of the primary scalar over all members: equal widths from the
/// smallest value to the largest (the last bin closed); counts per group and in all.
struct Histogram {
    std::vector<double> edges;                   // bins + 1 edges
    std::vector<std::vector<std::size_t>> counts; // [group][bin], groups as in StudyStatistics::groups
};
Histogram computeHistogram(const StudyResults& results, const StudyStatistics& statistics);

/// Compute and write every file listed above into `dir` (created if needed); says what it wrote
/// on `log`.
StudyStatistics writeStudyStatistics(const std::filesystem::path& dir, const StudyResults& results,
                                     const StudyStatisticsOptions& options, std::ostream& log);
/// The same files for statistics computed already.
void writeStudyStatisticsFiles(const std::filesystem::path& dir, const StudyResults& results, const StudyStatistics& statistics,
                               std::ostream& log);

// The single files (writeStudyStatistics writes them all; the figures use the tables).
void writeStatisticsDictionary(const std::filesystem::path& file, const StudyStatistics& statistics);
void writeMembersTable(const std::filesystem::path& file, const StudyResults& results, const StudyStatistics& statistics);
void writeGroupTable(const std::filesystem::path& file, const StudyStatistics& statistics);
/// Columns: n, mean, standardDeviation, CoV; one block per group, then all.
void writeConvergenceTable(const std::filesystem::path& file, const StudyResults& results, const StudyStatistics& statistics);
/// Columns: x, P(X > x), lower, upper; one block per group, then all.
void writeExceedanceTable(const std::filesystem::path& file, const StudyResults& results, const StudyStatistics& statistics);
/// Block 0: low, high, centre, count and density of all, then the count of each group;
/// block 1: sample number, value, group number (from 1; 0 without groups), name.
void writeHistogramTable(const std::filesystem::path& file, const StudyResults& results, const StudyStatistics& statistics);

/// Text for a table cell: the shortest exact number, nan for undefined.
std::string tableNumber(double x);
/// Text for a table cell: the word, or "..." quoted where it has blanks; "-" for empty.
std::string tableWord(const std::string& s);

} // namespace periSlide
