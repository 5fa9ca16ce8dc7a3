// Bad input, tried as a careful user would, on the real applications: each test spoils one input
// of a small case and expects a non-zero exit, a message that names the file, the line and the
// key (or the option), and every file of the case as it was (hashed before and after). One test
// (at least) per class: numbers out of range, non-finite or implausible fields, resources beyond
// the machine, selections matching nothing, write times that would share a name, and what a
// killed writer leaves behind.

#include "BadInputCase.hpp"

#include "core/AtomicFile.hpp"
#include "core/CompleteTimes.hpp"
#include "core/Field.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

using namespace periSlide;
using periSlide::test::BadInputCase;
namespace fs = std::filesystem;

namespace {

std::size_t hashOf(const std::string& s) { return std::hash<std::string>{}(s); }

/// Run `app`: it must fail, say every one of `expected`, and leave every file of the case as it was.
void expectRefused(BadInputCase& c, const std::string& app, const std::string& arguments, const std::vector<std::string>& expected)
{
    std::map<std::string, std::size_t> before;
    for (const auto& [path, text] : c.files()) before[path] = hashOf(text);
    const int rc = c.run(app, arguments);
    EXPECT_NE(rc, 0) << app << " " << arguments << " accepted it:\n" << c.log();
    for (const auto& e : expected) EXPECT_NE(c.log().find(e), std::string::npos) << "no '" << e << "' in the message of " << app << ":\n" << c.log();
    std::map<std::string, std::size_t> after;
    for (const auto& [path, text] : c.files()) after[path] = hashOf(text);
    for (const auto& [path, h] : after) {
        const auto it = before.find(path);
        EXPECT_TRUE(it != before.end()) << app << " wrote " << path;
        if (it != before.end()) {
            EXPECT_EQ(h, it->second) << app << " changed " << path;
        }
    }
    for (const auto& [path, h] : before) EXPECT_TRUE(after.count(path)) << app << " removed " << path;
}

/// "<file>:<line>:" as messages write it, for a file of the case.
std::string at(const std::string& relative, int line) { return relative + ":" + std::to_string(line) + ":"; }

/// The line of `relative` on which the ascii field's entry `index` is written (entries one a line
/// after "N\n(").
int entryLine(const BadInputCase& c, const std::string& relative, std::size_t index)
{
    std::istringstream in(readFileToString(c.root() / relative));
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
        if (line == "(") return number + 1 + static_cast<int>(index);
    return -1;
}

/// Replace entry `index` of an ascii field by `text`.
void spoilEntry(const BadInputCase& c, const std::string& relative, std::size_t index, const std::string& text)
{
    const fs::path file = c.root() / relative;
    std::istringstream in(readFileToString(file));
    std::string line, out;
    const int target = entryLine(c, relative, index);
    for (int number = 1; std::getline(in, line); ++number) out += (number == target ? text : line) + "\n";
    std::ofstream(file, std::ios::binary) << out;
}

} // namespace

// ---- numbers out of their range, where they are read --------------------------------------------

TEST(BadInput, SolverTimeControlOutOfRange)
{
    for (const std::string value : {"0", "-1.2e-3", "nan"}) {
        BadInputCase c;
        const int line = c.setEntry("system/controlDict", "deltaT", value);
        SCOPED_TRACE("deltaT " + value);
        expectRefused(c, "pdFoam", "", {at("system/controlDict", line), "keyword 'deltaT'"});
    }
    {
        BadInputCase c;
        const int line = c.setEntry("system/controlDict", "endTime", "inf");
        expectRefused(c, "pdFoam", "", {at("system/controlDict", line), "keyword 'endTime'", "finite"});
    }
    {
        BadInputCase c;
        const int line = c.setEntry("system/controlDict", "endTime", "1e300");
        expectRefused(c, "pdFoam", "", {at("system/controlDict", line), "endTime", "2^62"});
    }
    for (const std::string value : {"0", "18"}) {
        BadInputCase c;
        const int line = c.setEntry("system/controlDict", "timePrecision", value);
        expectRefused(c, "pdFoam", "", {at("system/controlDict", line), "keyword 'timePrecision'", "in [1, 17]"});
    }
    {
        BadInputCase c;
        const int line = c.setEntry("system/controlDict", "writeInterval", "-5");
        expectRefused(c, "pdFoam", "", {at("system/controlDict", line), "keyword 'writeInterval'", ">= 1"});
    }
}

TEST(BadInput, DeltaTOfZeroNamesTheRange)
{
    BadInputCase c;
    c.setEntry("system/controlDict", "deltaT", "0");
    expectRefused(c, "pdFoam", "", {"must be positive (> 0)", "not 0"});
}

TEST(BadInput, LatticeSpacingOutOfRange)
{
    for (const std::string value : {"-1", "0", "inf"}) {
        BadInputCase c;
        const int line = c.setEntry("system/blockParticlesDict", "dx", value);
        SCOPED_TRACE("dx " + value);
        expectRefused(c, "blockParticles", "", {at("system/blockParticlesDict", line), "keyword 'dx'"});
    }
}

TEST(BadInput, MissingSemicolonIsReportedWhereItIsMissing)
{
    BadInputCase c;
    const int line = c.replaceLine("system/blockParticlesDict", "dx", "dx      2               // lattice spacing [m], ';' forgotten");
    expectRefused(c, "blockParticles", "", {at("system/blockParticlesDict", line), "keyword 'dx': a ';' is missing after number 2"});
}

TEST(BadInput, PeridynamicAndMaterialPropertiesOutOfRange)
{
    {
        BadInputCase c;
        const int line = c.setEntry("constant/peridynamicProperties", "m1", "-3");
        expectRefused(c, "pdFoam", "", {at("constant/peridynamicProperties", line), "keyword 'm1'", ">= 0", "not -3"});
    }
    {
        BadInputCase c;
        const int line = c.setEntry("constant/materialProperties", "cohesion", "nan");
        expectRefused(c, "pdFoam", "", {at("constant/materialProperties", line), "keyword 'cohesion'", "finite"});
    }
}

TEST(BadInput, SelectorCountsOutOfRange)
{
    {
        BadInputCase c;
        const int line = c.replaceLine("system/blockParticlesDict", "toe", "    toe { type nearestToPoint; point ($L 0); count 100000; }");
        expectRefused(c, "blockParticles", "", {at("system/blockParticlesDict", line), "nearestToPoint: count must be in [1, 125]"});
    }
    {
        BadInputCase c;
        const int line = c.setEntry("system/surfaceProfileDict", "minimumCount", "-1");
        expectRefused(c, "surfaceProfile", "", {at("system/surfaceProfileDict", line), "keyword 'minimumCount'", ">= 1"});
    }
}

TEST(BadInput, LimitEquilibriumSoilOutOfRange)
{
    const std::vector<std::pair<std::string, std::string>> spoilt{
        {"rho", "-2500"}, {"cohesion", "nan"}, {"frictionAngle", "95"}, {"frictionAngle", "90"}};
    for (const auto& [key, value] : spoilt) {
        BadInputCase c;
        const int line = c.setEntry("constant/materialProperties", key, value);
        SCOPED_TRACE(key + " " + value);
        expectRefused(c, "slopeStability", "", {at("constant/materialProperties", line), "keyword '" + key + "'"});
    }
}

// An #include of a device, a FIFO or a directory: /dev/zero was read until the memory ran out.
TEST(BadInput, IncludeOfSomethingOtherThanAFileIsRefusedAtTheInclude)
{
    for (const std::string target : {"/dev/zero", "/dev/urandom", "../constant"}) {
        if (target[0] == '/' && !fs::exists(target)) continue;
        BadInputCase c;
        const int line = c.replaceLine("system/controlDict", "deltaT", "#include \"" + target + "\"");
        SCOPED_TRACE("#include " + target);
        expectRefused(c, "pdFoam", "", {at("system/controlDict", line), "not a regular file"});
    }
}

// ---- fields read from files ----------------------------------------------------------------------

TEST(BadInput, NonFinitePositionIsRefusedByEveryReader)
{
    for (const std::string app : {"pdFoam", "setCohesionField", "pdToVTK", "renumberParticles", "computeRunout"}) {
        BadInputCase c;
        if (app == "renumberParticles") // (which refuses a case with results first)
            for (const char* t : {"0.005", "0.01"}) fs::remove_all(c.root() / t);
        spoilEntry(c, "constant/particles/positions", 7, "(nan 3 0)");
        const int line = entryLine(c, "constant/particles/positions", 7);
        SCOPED_TRACE(app);
        expectRefused(c, app, "", {at("constant/particles/positions", line), "entry 7", "finite"});
    }
}

TEST(BadInput, NonPositiveVolumeIsRefused)
{
    BadInputCase c;
    spoilEntry(c, "constant/particles/volume", 3, "-4");
    expectRefused(c, "pdFoam", "", {"constant/particles/volume", "entry 3", "is -4", "positive"});
}

TEST(BadInput, NonFiniteDisplacementIsNotTabulated)
{
    BadInputCase c;
    spoilEntry(c, "0.005/D", 11, "(1 inf 0)");
    const int line = entryLine(c, "0.005/D", 11);
    expectRefused(c, "computeRunout", "", {at("0.005/D", line), "entry 11", "finite"});
    expectRefused(c, "surfaceProfile", "", {at("0.005/D", line), "entry 11"});
}

TEST(BadInput, NonFiniteRestartStateNamesTheRestartFile)
{
    BadInputCase c;
    // The restart's x is binary: its entry 5 made a NaN in place.
    const fs::path x = c.root() / "0.01" / "restart" / "x";
    std::vector<Vector3> values = readField<Vector3>(x);
    values[5].y() = std::nan("");
    writeField(x, values, {WriteFormat::binary, 17, "restart"});
    c.setEntry("system/controlDict", "endTime", "0.02");
    std::ofstream(c.root() / "system" / "controlDict", std::ios::app) << "startFrom latestTime;\n";
    expectRefused(c, "pdFoam", "", {"0.01/restart/x", "entry 5", "finite"});
}

// ---- resources estimated before allocation ------------------------------------------------------

TEST(BadInput, ParticleCountBeyondTheMemoryIsRefusedBeforeAllocation)
{
    BadInputCase c;
    const int line = c.setEntry("system/blockParticlesDict", "dx", "1e-6");
    expectRefused(c, "blockParticles", "", {at("system/blockParticlesDict", line), "particles", "need about", "available", "a larger dx"});
}

TEST(BadInput, BondsBeyondTheMemoryAreRefusedBeforeAllocation)
{
    BadInputCase c;
    const int line = c.setEntry("constant/peridynamicProperties", "horizonFactor", "1e5");
    expectRefused(c, "pdFoam", "", {at("constant/peridynamicProperties", line), "bonds each", "need about", "available"});
}

TEST(BadInput, ProfileBinsBeyondTheMemoryAreRefused)
{
    BadInputCase c;
    const int line = c.setEntry("system/surfaceProfileDict", "binWidth", "1e-13");
    expectRefused(c, "surfaceProfile", "", {at("system/surfaceProfileDict", line), "bins", "need about", "a larger binWidth"});
}

// ---- selections that match nothing --------------------------------------------------------------

TEST(BadInput, TimeSelectionMatchingNothingReplacesNothing)
{
    BadInputCase c;
    ASSERT_EQ(c.run("pdToVTK"), 0) << c.log(); // a series to keep
    ASSERT_EQ(c.run("surfaceProfile"), 0) << c.log(); // a summary to keep
    expectRefused(c, "pdToVTK", "-time 5:6", {"-time selects no time directory", "0.005 0.01"});
    expectRefused(c, "surfaceProfile", "-time 9", {"-time selects no time directory", "0.005 0.01"});
    expectRefused(c, "computeRunout", "-time 9", {"-time selects no time directory"});
}

TEST(BadInput, OverlayThatIsMissingOrGarbageIsRefused)
{
    BadInputCase c;
    expectRefused(c, "plotParticles", "-latestTime -overlay noSuchFile", {"noSuchFile", "-overlay: no such file"});
    std::ofstream(c.root() / "garbage.dat") << "# a circle\n1 2\n3 x4\n";
    expectRefused(c, "plotParticles", "-latestTime -overlay garbage.dat", {"garbage.dat:3:1:", "-overlay: expected a point 'x y'"});
}

// ---- write times that would share a name --------------------------------------------------------

TEST(BadInput, TooFewTimeDigitsAreRaisedWithANote)
{
    BadInputCase c;
    for (const char* t : {"0.005", "0.01"}) fs::remove_all(c.root() / t);
    c.setEntry("system/controlDict", "timePrecision", "1");
    c.setEntry("system/controlDict", "endTime", "0.03");
    ASSERT_EQ(c.run("pdFoam"), 0) << c.log();
    // 0.015 and 0.025 are 0.01/0.02 and 0.03 at one digit: two digits tell them apart.
    EXPECT_NE(c.log().find("note: timePrecision raised from 1 to 2: at 1 significant digits two write times would both be named"),
              std::string::npos) << c.log();
    std::vector<std::string> names;
    for (const auto& t : completeTimeDirectories(c.root(), std::cout)) names.push_back(t.name);
    EXPECT_EQ(names, (std::vector<std::string>{"0.005", "0.01", "0.015", "0.02", "0.025", "0.03"}));
}

// ---- after a kill --------------------------------------------------------------------------------

TEST(BadInput, TemporaryFilesOfKilledWritersGoAtTheNextStart)
{
    BadInputCase c;
    // A PID no process has (above Linux's largest), the test's own (alive), and a nested case's.
    const std::string dead = ".D.tmp2147483646-0", alive = ".U.tmp" + std::to_string(::getpid()) + "-3";
    const std::vector<fs::path> stale{c.root() / "0.005" / dead, c.root() / "constant" / "particles" / ".positions.tmp2147483646-12",
                                      c.root() / "0.01" / "restart" / ".x.tmp2147483646-1", c.root() / "postProcessing" / ".a.tmp2147483646-0"};
    const std::vector<fs::path> kept{c.root() / "0.005" / alive, c.root() / "members" / "m0" / "0.5" / dead,
                                     c.root() / "0.005" / ".notOurs.tmp", c.root() / "0.005" / "D.tmp2147483646-0"};
    for (const auto& f : stale) {
        fs::create_directories(f.parent_path());
        std::ofstream(f) << "partial";
    }
    for (const auto& f : kept) {
        fs::create_directories(f.parent_path());
        std::ofstream(f) << "partial";
    }
    ASSERT_EQ(c.run("pdToVTK"), 0) << c.log();
    for (const auto& f : stale) {
        EXPECT_FALSE(fs::exists(f)) << f;
        EXPECT_NE(c.log().find("Note: removed " + f.string() + " (7 bytes)"), std::string::npos) << c.log();
    }
    for (const auto& f : kept) EXPECT_TRUE(fs::exists(f)) << f;
}

TEST(BadInput, IncompleteTimeDirectoryBecomesNoFrame)
{
    BadInputCase c;
    // A write time killed after U, before D and its marker.
    fs::create_directories(c.root() / "0.015");
    fs::copy_file(c.root() / "0.01" / "U", c.root() / "0.015" / "U");
    ASSERT_EQ(c.run("pdToVTK"), 0) << c.log();
    EXPECT_NE(c.log().find("Note: skipping the time directory " + (c.root() / "0.015").string() + ": partial"), std::string::npos) << c.log();
    EXPECT_TRUE(fs::exists(c.root() / "VTK" / "slope_0.01.vtu"));
    EXPECT_FALSE(fs::exists(c.root() / "VTK" / "slope_0.015.vtu"));
}
