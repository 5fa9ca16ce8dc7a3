#pragma once
// The figures of a Monte Carlo study (the method paper's section 3), as PNGs made with gnuplot
// (core/GnuplotFigure: skipped with a message where gnuplot is missing), each beside the text
// table that holds its numbers and the gnuplot script that draws it:
//
//   histogram.png    histogram of the primary scalar with the members' values as a scatter
//                    against their sample number (Fig. 12)               <- histogram.dat
//   boxPlots.png     one box per group (gnuplot's `with boxplot`: its own quartile rule, whiskers
//                    to 1.5 IQR; the type-7 quartiles are in groupTable.dat), group means as
//                    points (Fig. 9)                                     <- boxPlots.dat
//   convergence.png  running mean and CoV against the number of members (Fig. 13) <- convergence.dat
//   exceedance.png   P(X > x) per group, the DKW band of all members     <- exceedance.dat
//   coupled.png      a coupled design (K fields x M records): x one position per level of the
//                    record factor, one series per level of the series factor, the mean of each
//                    record as a line (Fig. 14b)                         <- coupled.dat
//   <scalar>Against<factor>.png  the scalar against a numeric swept factor, or against a member
//                    scalar such as nParticles, one line per group (Figs. 8, 15) <- the .dat beside
//
// The y of every figure is the primary scalar (StudyStatisticsOptions::scalar, finalRunout).

#include "statistics/StudyStatistics.hpp"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace periSlide {

struct FigureOptions {
    StudyStatisticsOptions statistics;   // the primary scalar, bootstrap, bins, group order
    std::string sweptFactor;             // Fig. 8: a factor with numeric levels on x ("" : none)
    std::string sweptScalar;             // Fig. 15: a member scalar on x, e.g. nParticles ("" : none)
    std::string recordFactor;            // Fig. 14b: the factor on x, e.g. groundMotion ("" : none)
    std::string seriesFactor;            // Fig. 14b: one series per level, e.g. cohesionField
    /// Unset: chosen from the data (histogram from 2 members; box plots when the study has groups;
    /// convergence and exceedance from 10 members).
    std::optional<bool> histogram, boxPlots, convergence, exceedance;
    /// Where no factor is named: a single varying factor with at least 3 numeric levels is swept;
    /// two varying factors that form a full crossed design (every pair of levels once) make the
    /// coupled figure, with the non-numeric one on x (else the one with fewer levels).
    bool chooseFromData = true;
    int width = 900, height = 600;       // pixels
};

/// What writeStudyFigures draws: the switches and factors decided, with a line per decision.
struct FigurePlan {
    bool histogram = false, boxPlots = false, convergence = false, exceedance = false;
    std::string sweptFactor, sweptScalar, recordFactor, seriesFactor; // "" : not drawn
    std::vector<std::string> reasons;
};

/// Decide the figures. A named factor or scalar that a member lacks, a swept factor with a level
/// that is not a number, and a record factor without a series factor (or the same for both) are
/// Errors naming the member and the value.
FigurePlan chooseStudyFigures(const StudyResults& results, const FigureOptions& options = {});

struct FiguresWritten {
    std::vector<std::filesystem::path> tables;   // every table written (the figure's numbers)
    std::vector<std::filesystem::path> figures;  // every PNG made
    std::vector<std::string> notMade;            // why a planned PNG was not made (no gnuplot, ...)
};

/// Write the planned figures and their tables into `dir` (created if needed); says on `log` what
/// it chose, wrote, and skipped.
FiguresWritten writeStudyFigures(const std::filesystem::path& dir, const StudyResults& results, const FigureOptions& options,
                                 std::ostream& log);

} // namespace periSlide
