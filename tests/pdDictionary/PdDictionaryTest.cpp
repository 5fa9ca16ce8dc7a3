// pdDictionary, the application: what it prints, what it writes, and its exit status (0; 1 with
// the file and line for bad input, and for a bad command line).

#include "core/AtomicFile.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sys/wait.h>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {

const std::string controlDict = R"(FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
H               10;
deltaT          1.2e-3;     // s
endTime         38;         // s: the run-out to rest
stages
{
    geostatic   { type geostatic; duration 0.5; }
    shaking     { type dynamic; endTime $H; }   // ends with the motion
}
)";

struct Outcome {
    int status = -1;
    std::string out, err;
};

/// pdDictionary ARGS, run in `dir` (a case folder).
Outcome pdDictionary(const test::TemporaryDirectory& dir, const std::string& args)
{
    const auto exe = test::binaryDir() / "bin" / "pdDictionary";
    const auto out = dir.path() / "log.out", err = dir.path() / "log.err";
    const std::string cmd = "cd '" + dir.path().string() + "' && '" + exe.string() + "' " + args + " > '" + out.string() +
                            "' 2> '" + err.string() + "'";
    const int rc = std::system(cmd.c_str());
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, readFileToString(out), readFileToString(err)};
}

} // namespace

TEST(PdDictionary, PrintsEntriesValuesAndKeywords)
{
    test::TemporaryDirectory dir;
    dir.write("system/controlDict", controlDict);
    Outcome r = pdDictionary(dir, "system/controlDict -entry endTime");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "endTime         38;\n");
    r = pdDictionary(dir, "system/controlDict -entry stages/shaking/endTime -value");
    EXPECT_EQ(r.out, "$H\n");
    r = pdDictionary(dir, "system/controlDict -entry stages/shaking/endTime -value -expand");
    EXPECT_EQ(r.out, "10\n");
    r = pdDictionary(dir, "system/controlDict -entry stages/geostatic -value");
    EXPECT_EQ(r.out, "{ type geostatic; duration 0.5; }\n");
    r = pdDictionary(dir, "system/controlDict -keywords");
    EXPECT_EQ(r.out, "FoamFile\nH\ndeltaT\nendTime\nstages\n");
    r = pdDictionary(dir, "system/controlDict -entry stages -keywords");
    EXPECT_EQ(r.out, "geostatic\nshaking\n");
    r = pdDictionary(dir, "system/controlDict -entry duration -anyDepth");
    EXPECT_EQ(r.out, "duration        0.5;\n");
    r = pdDictionary(dir, "system/controlDict");
    EXPECT_EQ(r.out, controlDict);
    r = pdDictionary(dir, "system/controlDict -expand -entry stages/shaking");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "shaking\n{\n    type            dynamic;\n    endTime         10;\n}\n");
    // A relative file from -case.
    r = pdDictionary(dir, "-case system controlDict -entry deltaT -value");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "1.2e-3\n");
}

TEST(PdDictionary, EditsOnlyTheEntry)
{
    test::TemporaryDirectory dir;
    const auto file = dir.write("system/controlDict", controlDict);
    Outcome r = pdDictionary(dir, "system/controlDict -entry stages/shaking/endTime -set 20");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    r = pdDictionary(dir, "system/controlDict -entry writeInterval -add 500");
    EXPECT_EQ(r.status, 0) << r.err;
    r = pdDictionary(dir, "system/controlDict -entry deltaT -remove");
    EXPECT_EQ(r.status, 0) << r.err;
    r = pdDictionary(dir, "system/controlDict -entry endTime -set '(1 2)'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFileToString(file), R"(FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
H               10;
endTime         (1 2);         // s: the run-out to rest
stages
{
    geostatic   { type geostatic; duration 0.5; }
    shaking     { type dynamic; endTime 20; }   // ends with the motion
}
writeInterval 500;
)");
}

TEST(PdDictionary, ExitStatusAndMessages)
{
    test::TemporaryDirectory dir;
    const auto file = dir.write("system/controlDict", controlDict);
    // A missing key: 1, file:line (the sub-dictionary's), the keys there and a suggestion; the file as it was.
    Outcome r = pdDictionary(dir, "system/controlDict -entry stages/shakng/endTime -set 5");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("system/controlDict:5:1: missing keyword 'shakng'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did you mean 'shaking'?"), std::string::npos) << r.err;
    // A value that would end the entry early.
    r = pdDictionary(dir, "system/controlDict -entry endTime -set '1; deltaT 2'");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("system/controlDict:4:1: the value '1; deltaT 2'"), std::string::npos) << r.err;
    // Bad command lines.
    r = pdDictionary(dir, "system/controlDict -entry endTime -vlaue");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("did you mean '-value'?"), std::string::npos) << r.err;
    r = pdDictionary(dir, "system/controlDict -set 5");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("need -entry"), std::string::npos) << r.err;
    r = pdDictionary(dir, "system/controlDict -entry endTime -set 5 -remove");
    EXPECT_EQ(r.status, 1);
    r = pdDictionary(dir, "system/noSuchDict -entry endTime");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("system/noSuchDict: cannot open"), std::string::npos) << r.err;
    EXPECT_EQ(readFileToString(file), controlDict);
    r = pdDictionary(dir, "-help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("-entry KEYPATH"), std::string::npos) << r.out;
}
