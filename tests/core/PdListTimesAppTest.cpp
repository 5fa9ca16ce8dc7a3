// pdListTimes, the built executable on a case in a temporary folder: the time directories listed
// in time order (0 only with -withZero, other folders never), -latestTime, -time, and -rm removing
// exactly what it lists, never 0, constant or system; an empty selection is an error that lists
// the times and removes nothing.

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct ListedCase {
    periSlide::test::TemporaryDirectory dir;
    ListedCase()
    {
        for (auto n : {"0", "0.5", "1", "1.5", "10", "2", "constant", "system", "VTK", "postProcessing"})
            fs::create_directories(dir.path() / n);
        dir.write("1/D", "a field");
        dir.write("3", "a file named as a time, not a folder");
    }
    // Exit status, stdout and stderr of pdListTimes with `options` on this case.
    struct Result {
        int status;
        std::string out, err;
    };
    Result run(const std::string& options) const
    {
        const fs::path out = dir.path() / "stdout.txt", err = dir.path() / "stderr.txt";
        const std::string cmd = (periSlide::test::binaryDir() / "bin" / "pdListTimes").string() + " -case '" + dir.path().string() +
                                "' " + options + " > '" + out.string() + "' 2> '" + err.string() + "'";
        const int status = std::system(cmd.c_str());
        auto read = [](const fs::path& p) {
            std::ifstream in(p);
            std::stringstream s;
            s << in.rdbuf();
            return s.str();
        };
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(out), read(err)};
    }
    std::vector<std::string> folders() const
    {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir.path()))
            if (e.is_directory()) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
};

using Names = std::vector<std::string>;

} // namespace

TEST(PdListTimes, ListsTheTimesInOrderWithoutZero)
{
    ListedCase c;
    EXPECT_EQ(c.run("").out, "0.5\n1\n1.5\n2\n10\n");
    EXPECT_EQ(c.run("-withZero").out, "0\n0.5\n1\n1.5\n2\n10\n");
    EXPECT_EQ(c.run("-latestTime").out, "10\n");
    EXPECT_EQ(c.run("-time 1:2").out, "1\n1.5\n2\n");
    EXPECT_EQ(c.run("-time '0.5,10'").out, "0.5\n10\n");
    EXPECT_EQ(c.run("-time :1 -withZero").out, "0\n0.5\n1\n");
}

TEST(PdListTimes, AnEmptySelectionIsAnErrorListingTheTimes)
{
    ListedCase c;
    const auto before = c.folders();
    const auto r = c.run("-rm -time 7");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("it has 0 0.5 1 1.5 2 10"), std::string::npos) << r.err;
    EXPECT_EQ(c.folders(), before);
}

TEST(PdListTimes, RmRemovesWhatItListsAndNeverZeroConstantOrSystem)
{
    ListedCase c;
    EXPECT_EQ(c.run("-rm -time 1:1.5").out, "1\n1.5\n");
    EXPECT_EQ(c.folders(), (Names{"0", "0.5", "10", "2", "VTK", "constant", "postProcessing", "system"}));
    // Everything, 0 asked for too: 0 stays.
    const auto r = c.run("-rm -withZero");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(c.folders(), (Names{"0", "VTK", "constant", "postProcessing", "system"}));
    EXPECT_TRUE(fs::exists(c.dir.path() / "3")); // a file, not a time
    EXPECT_EQ(c.run("").out, "");
}
