#pragma once
// Run-out of a parametric study in one table: a study case lists its sub-cases and the value of
// the parameter each one has (system/tabulateRunoutDict); each sub-case's computeRunout summary
// (postProcessing/runout/runoutSummary) gives its final run-out. The table is written to the study
// case's postProcessing/runoutTable/{runoutTable.dat, runoutTable.png}, in the order the
// dictionary gives. Used for the PGA sweep (Fig. 8 of the method paper) and the particle-number
// convergence study (its Appendix, Fig. 15).
//
//   parameter   "PGA";            // name of the parameter (axis label and table header)
//   units       "g";              // optional
//   cases       ( (pga0.2 0.2) (pga0.3 0.3) );   // folder (relative to the study case) and value
//
// A value may be the word `particleCount`: the number of particles of that sub-case, read from its
// constant/particles/cloudProperties (nParticles), so that a convergence study need not know the
// counts its spacings give.

#include "core/Dictionary.hpp"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace periSlide {

struct RunoutTableCase {
    std::string folder;             // relative to the study case
    bool valueIsParticleCount = false;
    double value = 0;               // the parameter, unless valueIsParticleCount
    SourceLocation where;           // of the entry in the dictionary, for messages
};

struct RunoutTableSpec {
    std::string parameter;
    std::string units;
    std::vector<RunoutTableCase> cases;

    /// Read from tabulateRunoutDict; errors name file:line of the offending entry. The caller
    /// checks for unused keys.
    static RunoutTableSpec read(const Dictionary& dict);
    /// "PGA [g]", or "PGA" without units.
    std::string axisLabel() const;
};

struct RunoutTableRow {
    std::string folder;
    double parameter = 0;
    double finalRunout = 0;
    double finalMaxHorizontalDisplacement = 0;
    double finalTime = 0;
};

struct RunoutTable {
    std::string parameter, axisLabel;
    std::string method;             // of the run-out, as computeRunout wrote it (the same for all rows)
    std::string definition;
    std::vector<RunoutTableRow> rows;
};

/// Read the summary of every case of `spec` under `studyRoot`. A missing summary (or missing
/// particles, for particleCount) is an Error naming the case and the file; sub-cases whose run-out
/// definitions differ cannot share one table and are an Error too.
RunoutTable collectRunoutTable(const std::filesystem::path& studyRoot, const RunoutTableSpec& spec, std::ostream& log);

/// postProcessing/runoutTable/runoutTable.dat and runoutTable.png of the study case (atomically);
/// says what it wrote (or why there is no figure) on `log`.
void writeRunoutTable(const std::filesystem::path& studyRoot, const RunoutTable& table, std::ostream& log);

/// The table as aligned text, for the terminal.
void printRunoutTable(std::ostream& os, const RunoutTable& table);

} // namespace periSlide
