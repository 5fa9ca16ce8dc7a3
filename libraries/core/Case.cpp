#include "core/Case.hpp"

#include "core/CompleteTimes.hpp"

namespace periSlide {

Case::Case(std::filesystem::path root) : root_(std::move(root)) {}

bool Case::hasControlDict() const { return std::filesystem::exists(system() / "controlDict"); }

const Dictionary& Case::controlDict() const
{
    if (!controlDict_) controlDict_ = std::make_unique<Dictionary>(readDictionaryFile(system() / "controlDict", "dictionary"));
    return *controlDict_;
}

OutputSettings Case::outputSettings() const
{
    OutputSettings s;
    if (!hasControlDict()) return s;
    const Dictionary& d = controlDict();
    s.format = parseWriteFormat(d.getWordOrDefault("writeFormat", "ascii", {"ascii", "binary"}), d.where());
    s.writePrecision = d.getOrDefault<int>("writePrecision", 6);
    s.timePrecision = d.getOrDefault<int>("timePrecision", 6);
    if (s.writePrecision < 1 || s.writePrecision > 17)
        throw InputError(d.entry("writePrecision").where, "writePrecision must be between 1 and 17");
    if (s.timePrecision < 1 || s.timePrecision > 17)
        throw InputError(d.entry("timePrecision").where, "timePrecision must be between 1 and 17");
    return s;
}

std::vector<TimeDirectory> Case::completeTimes(std::ostream& notes) const { return completeTimeDirectories(root_, notes); }

} // namespace periSlide
