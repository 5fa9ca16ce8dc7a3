#pragma once
// One factor of a study: what varies from member to member, as a list of levels. A level is a
// name (for the member's folder), the value a table shows, the group it belongs to when the study
// is grouped by this factor, the dictionary entries it sets in a member case, and what the
// manifest records of it (seeds, record files and their checksums, pulse classes).
//
// Factors are chosen by `type` in system/studyDict's `factors` (a new type is one new file that
// registers itself):
//     entry          any entry of the base case's dictionaries: a list of values
//     cohesionField  realisations of the base case's setCohesionFieldDict (or `uniform`)
//     groundMotion   the members of a ground-motion suite, classified (Baker 2007)

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace periSlide {

/// One entry set in a member case: `entry` (a key path a/b/c) of `file` (relative to the case)
/// gets the value text `value` (OpenFOAM syntax; created when missing).
struct EntryEdit {
    std::string file;
    std::string entry;
    std::string value;
    bool operator==(const EntryEdit&) const = default;
};

struct FactorLevel {
    std::string name;   // part of the member's name: letters, digits, '.', '-', '+'
    std::string value;  // as a table shows it (a number, a record name, a realisation index)
    std::string group;  // the group when the study is grouped by this factor
    std::vector<EntryEdit> edits;
    Dictionary record;  // what the manifest keeps of this level
};

/// What a factor needs to know of the study.
struct StudyContext {
    std::filesystem::path studyRoot;  // the study folder
    std::filesystem::path baseCase;   // the base case folder
    std::vector<EntryEdit> settings;  // the study's settings, set in every member before the factors
};

class StudyFactor {
public:
    virtual ~StudyFactor() = default;
    const std::string& name() const { return name_; }
    const std::vector<FactorLevel>& levels() const { return levels_; }
    /// Whether the level names go into the member names (false for a factor zipped with another).
    bool inMemberName() const { return inMemberName_; }
    /// What a level's value is, for tables and figures ("realisation", "record", "value").
    virtual std::string valueKind() const { return "value"; }
    /// Whether the values are numbers (a sweep that figures can plot against).
    bool numeric() const;

protected:
    StudyFactor(const std::string& name, const Dictionary& dict);
    std::string name_;
    std::vector<FactorLevel> levels_;
    bool inMemberName_ = true;
};

using StudyFactorRegistry = Registry<StudyFactor, const std::string&, const Dictionary&, const StudyContext&>;

/// The factor `name` from its dictionary (its `type` picks the kind).
std::unique_ptr<StudyFactor> makeStudyFactor(const std::string& name, const Dictionary& dict, const StudyContext& context);

/// A name made safe for a folder: characters other than letters, digits, '.', '-', '+' become '_'.
std::string folderSafeName(const std::string& text);

/// The text of one value as OpenFOAM syntax writes it ("0.3", "(0 -9.81 0)", "word").
std::string valueText(const Value& v);
/// The values of one entry (`key v1 v2 ...;`) in OpenFOAM syntax, written together so that they
/// read back as the same values (core writeValues: a list after a number is not a sized list).
std::string valueText(const std::vector<Value>& values);

} // namespace periSlide
