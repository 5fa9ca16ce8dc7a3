// Readers skip the time directories a killed run left partial, with a note: where the case has
// the solver's marker (uniform/time) those without it; in a case written before the marker, the
// empty ones and those with the temporary copy of an unfinished write. 0/ is always read.

#include "core/Case.hpp"
#include "core/CompleteTimes.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace periSlide;

namespace {

std::vector<std::string> names(const std::vector<TimeDirectory>& times)
{
    std::vector<std::string> out;
    for (const auto& t : times) out.push_back(t.name);
    return out;
}

} // namespace

TEST(CompleteTimes, MarkedCaseSkipsTheUnmarkedDirectory)
{
    test::TemporaryDirectory dir;
    const auto& root = dir.path();
    std::filesystem::create_directories(root / "0"); // the inputs only (here none): still a time
    for (const std::string t : {"0.5", "1"}) {
        dir.write(t + "/D", "a field");
        writeTimeMarker(root / t, std::stod(t), t);
    }
    dir.write("1.5/D", "killed before the other fields and the marker");
    std::filesystem::create_directories(root / "2"); // killed right after creating it

    std::ostringstream notes;
    EXPECT_EQ(names(Case(root).completeTimes(notes)), (std::vector<std::string>{"0", "0.5", "1"}));
    const std::string n = notes.str();
    EXPECT_NE(n.find((root / "1.5").string() + ": partial"), std::string::npos) << n;
    EXPECT_NE(n.find((root / "2").string() + ": partial"), std::string::npos) << n;
    EXPECT_EQ(n.find((root / "1").string() + ":"), std::string::npos) << n;
    // Every time directory is still there for those that need them all (the restart search).
    EXPECT_EQ(Case(root).times().size(), 5u);

    // The marker is OpenFOAM's uniform/time: the time's value and name.
    const Dictionary marker = readDictionaryFile(timeMarkerPath(root / "0.5"));
    EXPECT_EQ(marker.get<double>("value"), 0.5);
    EXPECT_EQ(marker.get<std::string>("name"), "0.5");
}

TEST(CompleteTimes, UnmarkedCaseSkipsEmptyAndUnfinishedDirectories)
{
    test::TemporaryDirectory dir;
    dir.write("0/cohesion", "an input");
    dir.write("0.5/D", "a field");
    dir.write("0.5/sigma", "a field");
    std::filesystem::create_directories(dir.path() / "1");
    dir.write("1.5/D", "a field");
    dir.write("1.5/.sigma.tmp4242-3", "half of a field");
    dir.write("2/restart/x", "a restart without any field beside it");

    std::ostringstream notes;
    EXPECT_EQ(names(completeTimeDirectories(dir.path(), notes)), (std::vector<std::string>{"0", "0.5"}));
    const std::string n = notes.str();
    EXPECT_NE(n.find("1: partial (holds no field"), std::string::npos) << n;
    EXPECT_NE(n.find(".sigma.tmp4242-3, the temporary copy of a write that did not finish"), std::string::npos) << n;
    EXPECT_NE(n.find("2: partial (holds no field"), std::string::npos) << n;
}
