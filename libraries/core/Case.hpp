#pragma once
// A case directory: system/ (run control and utility dictionaries), constant/ (properties and
// the reference configuration), 0/ and the time directories, postProcessing/, VTK/.

#include "core/Field.hpp"
#include "core/TimeDirectories.hpp"

#include <filesystem>
#include <memory>
#include <ostream>

namespace periSlide {

/// Output settings from system/controlDict (writeFormat, writePrecision, timePrecision).
struct OutputSettings {
    WriteFormat format = WriteFormat::ascii;
    int writePrecision = 6;
    int timePrecision = 6;
    FieldWriteOptions fieldOptions(const std::string& location) const { return {format, writePrecision, location}; }
};

class Case {
public:
    explicit Case(std::filesystem::path root);

    const std::filesystem::path& root() const { return root_; }
    std::filesystem::path system() const { return root_ / "system"; }
    std::filesystem::path constant() const { return root_ / "constant"; }
    std::filesystem::path particlesPath() const { return constant() / "particles"; }
    std::filesystem::path timePath(const std::string& timeName) const { return root_ / timeName; }
    std::filesystem::path postProcessing(const std::string& utility) const { return root_ / "postProcessing" / utility; }

    /// system/controlDict, read once; a missing controlDict is an error naming the file.
    const Dictionary& controlDict() const;
    bool hasControlDict() const;
    /// The output settings of controlDict; the defaults (ascii, 6, 6) where controlDict has none.
    OutputSettings outputSettings() const;

    /// Every time directory (the solver's restart search, renumberParticles' check).
    std::vector<TimeDirectory> times() const { return listTimeDirectories(root_); }
    /// The time directories of complete write times, for the readers of results: a partial one
    /// (a killed run's) is skipped with a note to `notes` (core/CompleteTimes).
    std::vector<TimeDirectory> completeTimes(std::ostream& notes) const;

private:
    std::filesystem::path root_;
    mutable std::unique_ptr<Dictionary> controlDict_;
};

} // namespace periSlide
