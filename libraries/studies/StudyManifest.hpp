#pragma once
// A study's members and exactly what made each of them (`<study>/studyManifest`, written by
// `pdStudy create`): the base case, the design, PeriSlide's version, and per member its index,
// name, group, the level of every factor, the entries it sets in its case and the factors' records
// (seeds, record files and their CRC-32, pulse classes). `run`, `status` and `collect` work from
// the manifest alone, so they see the members exactly as they were created.

#include "core/Dictionary.hpp"
#include "studies/StudyFactor.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace periSlide {

struct StudyMemberSpec {
    std::size_t index = 0;
    std::string name;
    std::string group;
    std::vector<std::pair<std::string, std::string>> factors; // factor name -> level value
    std::vector<EntryEdit> edits;                              // in the order they are applied
    Dictionary record;                                         // per factor: what made its level
};

struct StudyManifest {
    std::string studyName;
    std::filesystem::path baseCase;
    std::string design;
    std::string groupBy;                 // the factor whose levels are the groups ("" for none)
    std::string keep;                    // what a finished member keeps: summary | all
    std::vector<std::string> factorNames;
    std::vector<std::string> numericFactors; // entry factors whose levels are all numbers (sweeps)
    std::vector<StudyMemberSpec> members;

    static std::filesystem::path path(const std::filesystem::path& studyRoot) { return studyRoot / "studyManifest"; }
    void write(const std::filesystem::path& studyRoot) const;
    /// Read `<study>/studyManifest`; a missing one is an Error that says to run `pdStudy create`.
    static StudyManifest read(const std::filesystem::path& studyRoot);
    /// The member called `name`, or an Error listing a few names there are.
    const StudyMemberSpec& member(const std::string& name) const;
};

/// A member's inputs as a dictionary (what `system/studyMember` of its case holds): name, group,
/// factors, edits and the factors' records (record checksums, seeds; not its index: a study given more levels numbers its members anew, and a member
/// whose inputs are the same is kept).
Dictionary memberInputs(const StudyMemberSpec& m);

} // namespace periSlide
