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
    s.writePrecision = d.getOrDefault<int>("writePrecision", 6, Range::inRange(1, 17).meaning("(significant digits)"));
    s.timePrecision = d.getOrDefault<int>("timePrecision", 6, Range::inRange(1, 17).meaning("(significant digits)"));
    return s;
}

std::vector<TimeDirectory> Case::completeTimes(std::ostream& notes) const { return completeTimeDirectories(root_, notes); }

} // namespace periSlide
