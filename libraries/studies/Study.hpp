#pragma once
// A study: to a case what a case is to a run. Its folder holds
//
//     system/studyDict        the base case, the factors that vary, the design (below)
//     studyManifest           every member's exact inputs (written by `pdStudy create`)
//     cases/<member>/         the members: each a complete case that runs alone with its Allrun
//     postProcessing/study/   statistics, tables and figures (`pdStudy collect`)
//
// system/studyDict:
//
//     baseCase      "$PERISLIDE_TUTORIALS/landslide/seismicSlope";  // a case folder (relative to
//                             // the study; $NAME of the environment expanded, as in OpenFOAM)
//     memberAllrun  "$PERISLIDE_DIR/etc/templates/studyMember/Allrun"; // optional: the script each
//                             // member runs as its Allrun (default: the base case's Allrun)
//     keep          summary;  // what a finished member keeps: summary (its run-out history and
//                             // summary, logs, pictures, the final time's fields) | all
//     groupBy       motion;   // optional: the factor whose levels are the statistics' groups
//     design        full;     // full | zip | sample (sampleCoeffs { count N; seed S; }): StudyDesign.hpp
//     settings                // optional: entries set in every member, e.g. what the solver writes
//     {
//         fieldsWritten { file "system/controlDict"; entry writeFields; value (D); }
//     }
//     factors                 // each a sub-dictionary with a type: StudyFactor.hpp
//     {
//         PGA   { type entry; file "system/prepareGroundMotionDict"; entry processing/targetPGA; values (0.2 0.3); }
//         field { type cohesionField; first 0; count 20; }
//     }
//
// Members are named after their factors' levels (PGA0.2_field007) and numbered in the order of
// the design; a member case is made in a temporary folder and renamed into place, and one that
// exists already is kept when its inputs are the same (an error otherwise: nothing is overwritten).

#include "core/Dictionary.hpp"
#include "studies/StudyFactor.hpp"
#include "studies/StudyManifest.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

namespace periSlide {

struct StudyCreateOptions {
    std::optional<double> endTime;  // every member's controlDict endTime (PERISLIDE_END_TIME)
};

class Study {
public:
    /// Read `<root>/system/studyDict` and make the factors and members (loads and classifies
    /// ground-motion suites). Errors name the dictionary's file and line.
    static Study read(const std::filesystem::path& root, const StudyCreateOptions& options, std::ostream& log);

    const StudyManifest& manifest() const { return manifest_; }
    /// Make every member case that is missing under cases/, check those that exist, write the
    /// manifest. Returns the number of cases made.
    std::size_t createMembers(std::ostream& log) const;

private:
    std::filesystem::path root_;
    std::filesystem::path allrun_;
    StudyManifest manifest_;
};

/// The folder of a study's member.
inline std::filesystem::path memberPath(const std::filesystem::path& studyRoot, const std::string& member)
{
    return studyRoot / "cases" / member;
}

} // namespace periSlide
