#include "core/CompleteTimes.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/FoamFile.hpp"

#include <algorithm>

namespace periSlide {

namespace fs = std::filesystem;

fs::path timeMarkerPath(const fs::path& timeDir) { return timeDir / "uniform" / "time"; }

void removeTimeMarker(const fs::path& timeDir)
{
    std::error_code ec;
    fs::remove(timeMarkerPath(timeDir), ec);
    if (ec) throw IOError(timeMarkerPath(timeDir).string(), "cannot remove the old marker of a complete write time: " + ec.message());
}

void writeTimeMarker(const fs::path& timeDir, double value, const std::string& name)
{
    fs::create_directories(timeDir / "uniform");
    Dictionary d;
    d.setValue("value", value);
    d.set("name", Value::string(name));
    writeDictionaryFile(timeMarkerPath(timeDir), d, {"dictionary", "time", name + "/uniform"});
}

bool holdsOnlyItsMarker(const fs::path& timeDir)
{
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(timeDir, ec)) {
        if (e.path().filename() != "uniform") return false;
        for (const auto& f : fs::directory_iterator(e.path(), ec))
            if (f.path().filename() != "time") return false;
    }
    return !ec;
}

namespace {

/// Why a directory written before the marker existed is partial ("" when it is not).
std::string unmarkedDefect(const fs::path& dir)
{
    bool anyFile = false;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (!e.is_regular_file()) continue;
        if (name[0] == '.' && name.find(".tmp") != std::string::npos)
            return "holds " + name + ", the temporary copy of a write that did not finish";
        if (name[0] != '.') anyFile = true;
    }
    if (ec) return "cannot be listed: " + ec.message();
    return anyFile ? "" : "holds no field";
}

} // namespace

std::vector<TimeDirectory> completeTimeDirectories(const fs::path& caseDir, std::ostream& notes)
{
    const auto all = listTimeDirectories(caseDir);
    const bool marked = std::any_of(all.begin(), all.end(), [&](const TimeDirectory& t) {
        return t.value != 0.0 && fs::exists(timeMarkerPath(caseDir / t.name));
    });
    std::vector<TimeDirectory> out;
    for (const auto& t : all) {
        std::string defect;
        if (t.value == 0.0) {
        } else if (marked) {
            if (!fs::exists(timeMarkerPath(caseDir / t.name)))
                defect = "no uniform/time, which the solver writes after the last field of a write time";
        } else {
            defect = unmarkedDefect(caseDir / t.name);
        }
        if (defect.empty()) {
            out.push_back(t);
        } else {
            notes << "Note: skipping the time directory " << (caseDir / t.name).string() << ": partial (" << defect
                  << "; left by a run that was killed while writing it?)\n";
        }
    }
    return out;
}

} // namespace periSlide
