// slopeStability's inputs from the case (SlopeStabilityInputs.hpp): the ground as the upper
// boundary of blockParticlesDict's regions against polylines worked out by hand, the soil of
// materialProperties and g of constant/g, the same factor of safety as with every input written
// out, and the warnings and refusals of overrides that disagree with the case.

#include "TemporaryDirectory.hpp"

#include "core/Error.hpp"
#include "core/FoamFile.hpp"
#include "limitEquilibrium/SlopeStabilityInputs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace periSlide;
using periSlide::test::TemporaryDirectory;

namespace {

const double pi = std::acos(-1.0);

using Points = std::vector<Eigen::Vector2d>;

void expectSurface(const GroundProfile& g, const Points& expected)
{
    ASSERT_EQ(g.surface().size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_NEAR(g.surface()[i].x(), expected[i].x(), 1e-12) << i;
        EXPECT_NEAR(g.surface()[i].y(), expected[i].y(), 1e-12) << i;
    }
}

// The gravity slope of the method paper (Table 1), its polygon written with variables as the
// tutorial does, and its soil.
const char* const blockParticlesDict = R"(FoamFile { version 2.0; format ascii; class dictionary; object blockParticlesDict; }
B 45; Htotal 15; crest 12; toeX 32; toeY 5;
dx 0.5;
regions { soil { type polygon; vertices ((0 0) ($B 0) ($B $toeY) ($toeX $toeY) ($crest $Htotal) (0 $Htotal)); material soil; } }
)";
const char* const materialProperties = R"(FoamFile { version 2.0; format ascii; class dictionary; object materialProperties; }
model druckerPrager; rho 2000; E 100e6; nu 0.3;
cohesion 10e3;
frictionAngle 20;
dilationAngle 9;
)";
const char* const gFile = "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }\n"
                          "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n";
const char* const search = "search { centreMin (10 16); centreMax (45 45); nCentres (8 8); nRadii 8; slices 30; }\n";

struct SlopeCase {
    TemporaryDirectory dir;
    SlopeCase()
    {
        dir.write("system/blockParticlesDict", blockParticlesDict);
        dir.write("constant/materialProperties", materialProperties);
        dir.write("constant/g", gFile);
    }
    SlopeStabilityInputs read(const std::string& dictText, std::string* log = nullptr) const
    {
        const auto file = dir.write("system/slopeStabilityDict", dictText);
        std::ostringstream os;
        const Dictionary d = readDictionaryFile(file);
        auto in = readSlopeStabilityInputs(d, dir.path(), os);
        if (log) *log = os.str();
        return in;
    }
};

} // namespace

TEST(GroundOfPolygons, UpperBoundaryOfOnePolygonEitherOrientation)
{
    // Counter-clockwise, as the tutorial: the crest, the face, the toe ground; the base at y = 0.
    const Points ccw{{0, 0}, {45, 0}, {45, 5}, {32, 5}, {12, 15}, {0, 15}};
    const GroundProfile a = GroundProfile::ofPolygons({ccw});
    expectSurface(a, {{0, 15}, {12, 15}, {32, 5}, {45, 5}});
    EXPECT_EQ(a.baseLevel(), 0.0);
    const Points cw(ccw.rbegin(), ccw.rend());
    expectSurface(GroundProfile::ofPolygons({cw}), {{0, 15}, {12, 15}, {32, 5}, {45, 5}});
}

TEST(GroundOfPolygons, EnvelopeOfTwoRegionsWithTheirCrossings)
{
    // A 10 x 5 block with a triangle (4 0) (6 0) (5 8) standing through it: the triangle's sides
    // y = 8 (x - 4) and y = 8 (6 - x) cross the block's top y = 5 at x = 4.625 and x = 5.375.
    const Points block{{0, 0}, {10, 0}, {10, 5}, {0, 5}}, spike{{4, 0}, {6, 0}, {5, 8}};
    const GroundProfile g = GroundProfile::ofPolygons({block, spike});
    expectSurface(g, {{0, 5}, {4, 5}, {4.625, 5}, {5, 8}, {5.375, 5}, {6, 5}, {10, 5}});
    EXPECT_EQ(g.baseLevel(), 0.0);
}

TEST(GroundOfPolygons, OverhangStepAndGapAreErrors)
{
    // A cap that overhangs: the top boundary goes back in x (7 10) -> (6 8).
    EXPECT_THROW(GroundProfile::ofPolygons({{{0, 0}, {10, 0}, {10, 8}, {6, 8}, {7, 10}, {0, 10}}}), Error);
    // Two blocks side by side, 5 and 8 high: a vertical step at x = 10.
    EXPECT_THROW(GroundProfile::ofPolygons({{{0, 0}, {10, 0}, {10, 5}, {0, 5}}, {{10, 0}, {20, 0}, {20, 8}, {10, 8}}}), Error);
    // Two blocks with a gap between x = 10 and 12.
    EXPECT_THROW(GroundProfile::ofPolygons({{{0, 0}, {10, 0}, {10, 5}, {0, 5}}, {{12, 0}, {20, 0}, {20, 5}, {12, 5}}}), Error);
}

TEST(SlopeStabilityInputs, FromTheCaseGiveTheSameFactorAsWrittenOut)
{
    const SlopeCase c;
    std::string log;
    const SlopeStabilityInputs fromCase = c.read(std::string("FoamFile { object slopeStabilityDict; }\n") + search, &log);
    // The ground, the soil and g as the case's files give them (worked out here by hand).
    expectSurface(fromCase.ground, {{0, 15}, {12, 15}, {32, 5}, {45, 5}});
    EXPECT_EQ(fromCase.ground.baseLevel(), 0.0);
    EXPECT_EQ(fromCase.soil.cohesion, 10e3);
    EXPECT_EQ(fromCase.soil.frictionAngle, 20 * pi / 180);
    EXPECT_EQ(fromCase.soil.unitWeight, 2000 * 9.81);
    EXPECT_EQ(fromCase.g, 9.81);
    // The log names the sources.
    for (const char* s : {"system/blockParticlesDict", "constant/materialProperties", "constant/g"})
        EXPECT_NE(log.find(s), std::string::npos) << s << "\n" << log;
    EXPECT_EQ(log.find("WARNING"), std::string::npos) << log;

    // Everything written out in slopeStabilityDict, equal to the case: the same inputs, no warning.
    const SlopeStabilityInputs written = c.read(std::string("FoamFile { object slopeStabilityDict; }\n"
                                                            "surface ((0 15) (12 15) (32 5) (45 5)); baseLevel 0;\n"
                                                            "soil { cohesion 10e3; frictionAngle 20; density 2000; g 9.81; }\n") +
                                                    search,
                                                &log);
    EXPECT_EQ(log.find("WARNING"), std::string::npos) << log;
    EXPECT_NE(log.find("system/slopeStabilityDict"), std::string::npos) << log;

    // The same factor of safety, bit for bit, and the same as Bishop on the hand-written slope.
    const auto a = findCriticalCircle(fromCase.ground, fromCase.soil, fromCase.search);
    const auto b = findCriticalCircle(written.ground, written.soil, written.search);
    GroundProfile hand({{0, 15}, {12, 15}, {32, 5}, {45, 5}}, 0);
    CircleSearch s;
    s.centreMin = {10, 16};
    s.centreMax = {45, 45};
    s.nx = s.ny = 8;
    s.nRadii = 8;
    s.nSlices = 30;
    const auto h = findCriticalCircle(hand, SoilStrength{10e3, 20 * pi / 180, 2000 * 9.81}, s);
    ASSERT_TRUE(a && b && h);
    EXPECT_EQ(a->result.factorOfSafety, b->result.factorOfSafety);
    EXPECT_EQ(a->result.factorOfSafety, h->result.factorOfSafety);
    EXPECT_EQ(a->circle.centre, h->circle.centre);
    EXPECT_EQ(a->circle.radius, h->circle.radius);
    // The paper's slope (Table 1) stands: F about 1.38 (the tutorial's finer search).
    EXPECT_NEAR(a->result.factorOfSafety, 1.38, 0.03);
}

TEST(SlopeStabilityInputs, OverridesThatDisagreeWarnNamingBothFiles)
{
    const SlopeCase c;
    std::string log;
    const SlopeStabilityInputs in = c.read(std::string("FoamFile { object slopeStabilityDict; }\n"
                                                       "soil { cohesion 4000; frictionAngle 25; }\n") +
                                               search,
                                           &log);
    // The override wins.
    EXPECT_EQ(in.soil.cohesion, 4000.0);
    EXPECT_EQ(in.soil.frictionAngle, 25 * pi / 180);
    EXPECT_EQ(in.soil.unitWeight, 2000 * 9.81); // rho still from materialProperties
    // One warning each, naming both files and both values.
    for (const char* s : {"soil/cohesion 4000 Pa differs from", "cohesion 10000 Pa", "soil/frictionAngle 25 deg differs from",
                          "frictionAngle 20 deg", "system/slopeStabilityDict:2", "constant/materialProperties:3",
                          "constant/materialProperties:4"})
        EXPECT_NE(log.find(s), std::string::npos) << s << "\n" << log;

    // A surface that is not the particle model's: warned, with the largest difference (1 m at the
    // crest's corner x = 12, where the written face starts at 14 instead of 15).
    c.read(std::string("FoamFile { object slopeStabilityDict; }\nsurface ((0 15) (12 14) (32 5) (45 5));\n") + search, &log);
    EXPECT_NE(log.find("WARNING"), std::string::npos) << log;
    EXPECT_NE(log.find("system/blockParticlesDict"), std::string::npos) << log;
    EXPECT_NE(log.find("by up to 1 m (at x = 12)"), std::string::npos) << log;
}

TEST(SlopeStabilityInputs, GravityThatDisagreesWithConstantGIsRefused)
{
    const SlopeCase c;
    try {
        c.read(std::string("FoamFile { object slopeStabilityDict; }\nsoil { g 10; }\n") + search);
        FAIL() << "soil/g 10 against constant/g 9.81 was accepted";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("slopeStabilityDict"), std::string::npos) << m;
        EXPECT_NE(m.find("constant/g"), std::string::npos) << m;
        EXPECT_NE(m.find("9.81"), std::string::npos) << m;
        EXPECT_NE(m.find("10"), std::string::npos) << m;
    }
    // The same g is fine.
    EXPECT_NO_THROW(c.read(std::string("FoamFile { object slopeStabilityDict; }\nsoil { g 9.81; }\n") + search));
}

TEST(SlopeStabilityInputs, MissingSoilOrGroundNamesWhatToGive)
{
    TemporaryDirectory dir;
    const auto file = dir.write("system/slopeStabilityDict", "FoamFile { object slopeStabilityDict; }\n");
    std::ostringstream log;
    // No blockParticlesDict: the surface must be given.
    EXPECT_THROW(readSlopeStabilityInputs(readDictionaryFile(file), dir.path(), log), InputError);
    // A ground but no materialProperties: the soil must be given; with it, g defaults to 9.81.
    dir.write("system/blockParticlesDict", blockParticlesDict);
    try {
        readSlopeStabilityInputs(readDictionaryFile(file), dir.path(), log);
        FAIL() << "no soil accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("constant/materialProperties does not exist"), std::string::npos) << e.what();
    }
    const auto withSoil = dir.write("system/slopeStabilityDict", "soil { cohesion 1e4; frictionAngle 20; density 2000; }\n");
    const auto in = readSlopeStabilityInputs(readDictionaryFile(withSoil), dir.path(), log);
    EXPECT_EQ(in.g, 9.81);
    // The default search box: over the ground's width, 0.1 to 3 heights (15 m) above its top.
    EXPECT_EQ(in.search.centreMin, Eigen::Vector2d(0, 15 + 1.5));
    EXPECT_EQ(in.search.centreMax, Eigen::Vector2d(45, 15 + 45));
}
