#pragma once
// A suite of ground motions (for ensembles): the records of a folder or a list, and groups of
// synthetic motions, each member classified after Baker (2007) as it is loaded.
//
//     suite
//     {
//         recordFolder    "records";                  // every .AT2 file in it (sorted), and/or
//         records         ("records/A.AT2" "B.AT2");  // relative to the case
//         // each sub-dictionary is a group of synthetic members named <group>-seed<N>:
//         pulseLike { model pulse; count 30; firstSeed 1; frequency (0.3 1.2); gamma (1.5 3); }
//         nonPulse  { model stochastic; count 30; firstSeed 1; dominantFrequency (1.5 4); }
//     }
//
// A synthetic member's class (as generated) is checked against its group's `expectedClass`
// (pulse-like for model pulse, non-pulse for stochastic, or any); `classMismatch` says what a
// member of another class does: flag (the default: kept, with a note), skip, or replace (the next
// unused seed instead; at most 10 x count seeds are tried). Records keep the class they have.
// Prepared (prepareGroundMotion), member <name> goes to constant/groundMotions/<name> and
// postProcessing/groundMotion/<name>/, with one line per member in postProcessing/groundMotion/suiteSummary.

#include "core/Case.hpp"
#include "groundMotion/GroundMotionPreparer.hpp"
#include "groundMotion/GroundMotionSource.hpp"
#include "groundMotion/PulseClassifier.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace periSlide {

class Dictionary;

struct SuiteMember {
    LoadedMotion motion;
    std::string group;                  // the synthetic group's name, or "records"
    std::filesystem::path recordFile;   // records: the file (absolute)
    std::optional<std::uint64_t> seed;  // synthetic: the seed
    const Dictionary* syntheticGroup = nullptr; // synthetic: the group's dictionary (in the suite)
    PulseClassification classification; // Baker (2007), of the motion as read or generated
    std::string note;                   // a class mismatch, when flagged
};

/// The record files of a suite (records, then recordFolder's .AT2 files in sorted order), made
/// absolute from `root`.
std::vector<std::filesystem::path> suiteRecordFiles(const Dictionary& suite, const std::filesystem::path& root);

/// Load and classify every member of `suite`, records first, then the synthetic groups in order
/// (records are classified only with `classifyRecords`: a caller that analyses each motion anyway
/// need not do it twice). Prints a line per class mismatch to `log`. The caller checks for unused keys.
std::vector<SuiteMember> loadGroundMotionSuite(const Dictionary& suite, const std::filesystem::path& root, std::ostream& log,
                                               bool classifyRecords = true);

/// Prepare every member with `preparer`: its table into <case>/constant/groundMotions/<name>, its
/// outputs into <case>/postProcessing/groundMotion/<name>/, and the members' info lines (a class
/// mismatch noted) into postProcessing/groundMotion/suiteSummary; reported on `log`.
void prepareGroundMotionSuite(std::vector<SuiteMember> members, const GroundMotionPreparer& preparer, const Case& c,
                              std::ostream& log);

} // namespace periSlide
