// blockParticles' generator: particle counts and volumes against the geometry, containment checked
// with the slope's own inequalities (not the polygon code), selectors against brute-force
// evaluations of their rules written here.

#include "particles/ParticleCloud.hpp"
#include "particles/ParticleGenerator.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>

using namespace periSlide;

namespace {

ParticleCloud generate(const std::string& text)
{
    Dictionary d = Dictionary::parse(text, "blockParticlesDict");
    ParticleCloud cloud = generateParticles(d);
    d.checkAllKeysUsed("blockParticles");
    return cloud;
}

std::string errorOf(const std::string& text)
{
    try {
        generate(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

/// The seismic slope of the tutorial: crest y = 10 for x < 40, face down to the toe at (60, 0).
const char* slopeDict = R"(
    dx 0.49;
    regions { soil { type polygon; vertices ((0 0) (60 0) (40 10) (0 10)); } }
    sets
    {
        base     { type nearEdge; region soil; edge 0; distance 1.0; }
        face     { type nearEdge; region soil; edge 1; distance 0.8; }
        leftHalf { type box; min (0 0); max (30 10); }
        above    { type halfSpace; point (0 5); normal (0.3 1); }
        toe      { type nearestToPoint; point (60 0); count 7; }
        polyline { type nearEdge; points ((10 10) (20 5) (30 10)); distance 1.5; }
    }
)";

bool insideSlope(const Vector3& p) { return p.y() > 0 && p.y() < 10 && p.x() > 0 && p.x() < 60 - 2 * p.y(); }

std::vector<label> bruteForce(const ParticleCloud& c, const std::function<bool(const Vector3&)>& rule)
{
    std::vector<label> out;
    for (std::size_t i = 0; i < c.size(); ++i)
        if (rule(c.positions[i])) out.push_back(static_cast<label>(i));
    return out;
}

double segmentDistance(Eigen::Vector2d p, Eigen::Vector2d a, Eigen::Vector2d b)
{
    // Independent of the library: the distance to the line if the foot falls on the segment,
    // otherwise to the nearer end.
    Eigen::Vector2d t = (b - a).normalized();
    double along = (p - a).dot(t);
    if (along <= 0) return (p - a).norm();
    if (along >= (b - a).norm()) return (p - b).norm();
    return std::abs((p - a).x() * t.y() - (p - a).y() * t.x());
}

} // namespace

TEST(ParticleGenerator, RectangleGivesTheLatticeCountAndItsArea)
{
    auto cloud = generate("dx 0.5; regions { block { type box; min (0 0); max (4 2); } }");
    ASSERT_EQ(cloud.size(), 32u); // (4 / 0.5) x (2 / 0.5)
    EXPECT_NEAR(cloud.totalVolume(), 8.0, 1e-12);
    for (double v : cloud.volumes) EXPECT_NEAR(v, 0.25, 1e-15);
    EXPECT_EQ(cloud.nDim, 2);
    auto [lo, hi] = cloud.boundingBox();
    EXPECT_NEAR(lo.x(), 0.25, 1e-12);
    EXPECT_NEAR(hi.y(), 1.75, 1e-12);
}

TEST(ParticleGenerator, SlopeParticlesLieInsideAndFillTheLattice)
{
    auto cloud = generate(slopeDict);
    // Count the cell centres that satisfy the slope's inequalities, independently of the polygon code.
    std::size_t expected = 0;
    for (int j = 0; (j + 0.5) * 0.49 < 10; ++j)
        for (int i = 0; (i + 0.5) * 0.49 < 60; ++i)
            if (insideSlope({(i + 0.5) * 0.49, (j + 0.5) * 0.49, 0})) ++expected;
    EXPECT_EQ(cloud.size(), expected);
    for (const auto& p : cloud.positions) EXPECT_TRUE(insideSlope(p)) << p.transpose();
    EXPECT_NEAR(cloud.totalVolume(), 60 * 10 - 0.5 * 20 * 10, 1e-9); // volumes sum to the area
}

TEST(ParticleGenerator, SelectorsPickExactlyWhatTheirGeometrySays)
{
    auto c = generate(slopeDict);
    EXPECT_EQ(c.set("base"), bruteForce(c, [](const Vector3& p) { return p.y() <= 1.0; }));
    EXPECT_EQ(c.set("face"), bruteForce(c, [](const Vector3& p) {
                  return segmentDistance(p.head<2>(), {60, 0}, {40, 10}) <= 0.8;
              }));
    EXPECT_EQ(c.set("leftHalf"), bruteForce(c, [](const Vector3& p) { return p.x() <= 30 && p.y() <= 10; }));
    EXPECT_EQ(c.set("above"), bruteForce(c, [](const Vector3& p) { return 0.3 * p.x() + (p.y() - 5) >= 0; }));
    EXPECT_EQ(c.set("polyline"), bruteForce(c, [](const Vector3& p) {
                  return std::min(segmentDistance(p.head<2>(), {10, 10}, {20, 5}), segmentDistance(p.head<2>(), {20, 5}, {30, 10})) <= 1.5;
              }));

    // The 7 nearest: sort every particle by distance (the whole list, not a partial sort).
    std::vector<label> all(c.size());
    std::iota(all.begin(), all.end(), 0);
    std::stable_sort(all.begin(), all.end(), [&](label a, label b) {
        return (c.positions[a] - Vector3(60, 0, 0)).norm() < (c.positions[b] - Vector3(60, 0, 0)).norm();
    });
    std::vector<label> nearest(all.begin(), all.begin() + 7);
    std::sort(nearest.begin(), nearest.end());
    EXPECT_EQ(c.set("toe"), nearest);
    for (const auto& [name, members] : c.sets) EXPECT_FALSE(members.empty()) << name;
}

TEST(ParticleGenerator, SeveralRegionsKeepTheirMaterialsAndAreas)
{
    auto c = generate(R"(
        dx 0.25;
        regions
        {
            clay { type box; min (0 0); max (4 1); material clay; }
            sand { type polygon; vertices ((0 1) (4 1) (0 3)); material sand; }
        }
        sets { sandOnly { type box; min (0 0); max (4 3); material sand; } }
    )");
    EXPECT_EQ(c.materialNames, (std::vector<std::string>{"clay", "sand"}));
    double clayVolume = 0, sandVolume = 0;
    for (std::size_t i = 0; i < c.size(); ++i) (c.material[i] == 0 ? clayVolume : sandVolume) += c.volumes[i];
    EXPECT_NEAR(clayVolume, 4.0, 1e-12);
    EXPECT_NEAR(sandVolume, 4.0, 1e-12); // triangle 4 x 2 / 2
    EXPECT_EQ(c.set("sandOnly"), bruteForce(c, [&](const Vector3& p) { return p.y() > 1; }));
}

TEST(ParticleGenerator, HexagonalLatticeHasEqualNearestNeighbours)
{
    auto c = generate("dx 0.5; lattice hexagonal; regions { b { type box; min (0 0); max (5 5); } }");
    EXPECT_NEAR(c.totalVolume(), 25.0, 1e-12);
    // Interior particles have six neighbours at exactly dx.
    std::size_t checked = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const auto& p = c.positions[i];
        if (p.x() < 1 || p.x() > 4 || p.y() < 1 || p.y() > 4) continue;
        int atDx = 0;
        double nearest = 1e9;
        for (std::size_t j = 0; j < c.size(); ++j) {
            if (i == j) continue;
            double d = (c.positions[j] - p).norm();
            nearest = std::min(nearest, d);
            if (std::abs(d - 0.5) < 1e-9) ++atDx;
        }
        EXPECT_NEAR(nearest, 0.5, 1e-9);
        EXPECT_EQ(atDx, 6);
        ++checked;
    }
    EXPECT_GT(checked, 20u);
}

TEST(ParticleGenerator, ThreeDimensionalExtrusionAndBox)
{
    auto flat = generate("dx 0.5; regions { s { type polygon; vertices ((0 0) (6 0) (4 2) (0 2)); } }");
    auto thick = generate("dx 0.5; regions { s { type extrudedPolygon; vertices ((0 0) (6 0) (4 2) (0 2)); thickness 1.5; } }");
    EXPECT_EQ(thick.nDim, 3);
    EXPECT_EQ(thick.size(), flat.size() * 3); // three layers of cells across 1.5 m
    EXPECT_NEAR(thick.totalVolume(), (12 - 2) * 1.5, 1e-12);
    auto box = generate("dx 0.1; regions { b { type box; min (0 0 0); max (1 0.5 0.3); } }");
    EXPECT_EQ(box.size(), 10u * 5u * 3u);
    EXPECT_NEAR(box.totalVolume(), 0.15, 1e-12);
    for (double v : box.volumes) EXPECT_NEAR(v, 1e-3, 1e-15);
}

TEST(ParticleGenerator, BadInputIsReportedWithItsLocation)
{
    EXPECT_NE(errorOf("dx 0.5;\nregions { b { type circle; } }").find("blockParticlesDict:2:20: unknown region type 'circle'"),
              std::string::npos)
        << errorOf("dx 0.5;\nregions { b { type circle; } }");
    EXPECT_NE(errorOf("dx 0.5; regions { b { type box; min (0 0); max (1 1); } }\nsets { s { type box; min (5 5); max (6 6); } }")
                  .find("blockParticlesDict:2:8: the set 's' selects no particle"),
              std::string::npos);
    EXPECT_NE(errorOf("dx 0.5; regions { b { type box; min (0 0); max (1 1); } c { type box; min (0 0 0); max (1 1 1); } }")
                  .find("is 3D but region 'b' is 2D"),
              std::string::npos);
    EXPECT_NE(errorOf("dx -1; regions { b { type box; min (0 0); max (1 1); } }").find("keyword 'dx' in 'blockParticlesDict' must be positive (> 0)"), std::string::npos);
    EXPECT_NE(errorOf("dx 0.5; dxx 1; regions { b { type box; min (0 0); max (1 1); } }").find("'dxx'"), std::string::npos);
    EXPECT_NE(errorOf("dx 0.5; regions { b { type polygon; vertices ((0 0) (1 1) (1 0) (0 1)); } }").find("edges cross"),
              std::string::npos);
    EXPECT_NE(errorOf("dx 0.5; regions { b { type polygon; vertices ((0 0) (1 0) (0 1)); } }\nsets { s { type nearEdge; region b; edge 3; distance 1; } }")
                  .find("has edges 0 to 2"),
              std::string::npos);
}

TEST(ParticleCloud, WriteAndReadBackExactly)
{
    for (const char* format : {"ascii", "binary"}) {
        test::TemporaryDirectory dir;
        dir.write("system/controlDict", std::string("writeFormat ") + format + "; writePrecision 6;");
        auto cloud = generate(slopeDict);
        Case c(dir.path());
        writeParticleCloud(c, cloud);
        auto back = readParticleCloud(c);
        EXPECT_EQ(back.positions, cloud.positions) << format; // reference data ignore writePrecision
        EXPECT_EQ(back.volumes, cloud.volumes) << format;
        EXPECT_EQ(back.material, cloud.material);
        EXPECT_EQ(back.globalId, cloud.globalId);
        EXPECT_EQ(back.sets, cloud.sets);
        EXPECT_EQ(back.dx, cloud.dx);
        EXPECT_EQ(back.nDim, 2);
    }
}

// The lattice fit: with the origin at the lowest corner, a face at height H fits the cells when
// H / dx is whole. The tutorial's slope at dx = 0.49: H / dx = 20.41, 20 rows whose cells end at
// 9.8 m, 0.41 dx below the crest; dx = 10 / 20 = 0.5 fits it.
TEST(ParticleGenerator, ReportsTheFacesThatMissTheLatticeCells)
{
    GenerationSummary summary;
    Dictionary d = Dictionary::parse(slopeDict, "blockParticlesDict");
    const ParticleCloud cloud = generateParticles(d, &summary);
    ASSERT_EQ(summary.misfits.size(), 1u); // edges 0 (y = 0) and 3 (x = 0) lie on the origin; edge 1 is oblique
    const LatticeMisfit& m = summary.misfits.front();
    EXPECT_EQ(m.face, "edge 2");
    EXPECT_EQ(m.axis, 1);
    EXPECT_NEAR(m.offset, 10 / 0.49 - 20, 1e-12);
    EXPECT_NEAR(m.cellsEndAt, 20 * 0.49, 1e-12);
    EXPECT_NEAR(m.fittingDx, 0.5, 1e-12);
    double highestCellTop = 0;
    for (const auto& p : cloud.positions) highestCellTop = std::max(highestCellTop, p.y() + 0.245);
    EXPECT_NEAR(highestCellTop, m.cellsEndAt, 1e-12);

    std::ostringstream report;
    printCloudSummary(report, cloud, summary);
    EXPECT_NE(report.str().find("Warning: region 'soil' edge 2 (y = 10)"), std::string::npos) << report.str();
    EXPECT_NE(report.str().find("dx = 0.5 fits it"), std::string::npos) << report.str();

    for (const char* fitting : {"dx 0.5;", "dx 0.625;", "dx 0.8333333333333334;"}) {
        GenerationSummary fit;
        generateParticles(Dictionary::parse(std::string(fitting) + " regions { soil { type polygon; vertices ((0 0) (60 0) (40 10) (0 10)); } }",
                                            "blockParticlesDict"),
                          &fit);
        EXPECT_TRUE(fit.misfits.empty()) << fitting;
    }
}

TEST(ParticleGenerator, LatticeFitOfBoxesIn3DAndOfHexagonalRows)
{
    GenerationSummary box;
    generateParticles(Dictionary::parse("dx 0.3; regions { b { type box; min (0 0 0); max (1.5 0.9 1.0); } }", "d"), &box);
    ASSERT_EQ(box.misfits.size(), 1u); // 1.5 and 0.9 are whole multiples of 0.3, 1.0 is 3.33 of them
    EXPECT_EQ(box.misfits[0].face, "max z");
    EXPECT_NEAR(box.misfits[0].cellsEndAt, 0.9, 1e-12);
    EXPECT_NEAR(box.misfits[0].fittingDx, 1.0 / 3, 1e-12);

    // Hexagonal rows lie dx sqrt(3)/2 apart: 4 rows of dx = 1 fill 2 sqrt(3); x-faces are not checked.
    GenerationSummary hex;
    generateParticles(Dictionary::parse("dx 1; lattice hexagonal; regions { b { type box; min (0 0); max (5.3 " +
                                            std::to_string(2 * std::sqrt(3.0)) + "); } }",
                                        "d"),
                      &hex);
    EXPECT_TRUE(hex.misfits.empty());
    GenerationSummary hexOff;
    generateParticles(Dictionary::parse("dx 1; lattice hexagonal; regions { b { type box; min (0 0); max (5 3); } }", "d"), &hexOff);
    ASSERT_EQ(hexOff.misfits.size(), 1u);
    EXPECT_NEAR(hexOff.misfits[0].cellsEndAt, 3 * std::sqrt(3.0) / 2, 1e-12);             // 3.46 rows: 3 of them
    EXPECT_NEAR(hexOff.misfits[0].fittingDx, 3.0 / 3 / (std::sqrt(3.0) / 2), 1e-12);       // 3 rows of 3/3 m
}

TEST(ParticleGenerator, CellsExtentIsTheRegionsBoxAtEverySpacingThatFitsIt)
{
    // The random field's grid is laid over this box: it must not move with dx.
    for (const double dx : {1.0, 0.5, 10.0 / 24, 0.25}) {
        std::ostringstream text;
        text << std::setprecision(17) << "dx " << dx << "; regions { b { type box; min (0 0); max (60 10); } }";
        const auto cloud = generate(text.str());
        const auto [lo, hi] = cloud.cellsExtent();
        EXPECT_NEAR(lo.x(), 0, 1e-9) << dx;
        EXPECT_NEAR(lo.y(), 0, 1e-9) << dx;
        EXPECT_NEAR(hi.x(), 60, 1e-9) << dx;
        EXPECT_NEAR(hi.y(), 10, 1e-9) << dx;
        EXPECT_EQ(lo.z(), 0);
        EXPECT_EQ(hi.z(), 0);
    }
    const std::string h = std::to_string(2 * std::sqrt(3.0));
    const auto hex = generate("dx 1; lattice hexagonal; regions { b { type box; min (0 0); max (5 " + h + "); } }");
    const auto [lo, hi] = hex.cellsExtent();
    EXPECT_NEAR(lo.y(), 0, 1e-6); // 4 rows, sqrt(3)/2 apart
    EXPECT_NEAR(hi.y(), 2 * std::sqrt(3.0), 1e-6);
    const auto box3 = generate("dx 0.5; regions { b { type box; min (0 0 0); max (2 3 4); } }");
    const auto [lo3, hi3] = box3.cellsExtent();
    EXPECT_NEAR((lo3 - Vector3::Zero()).norm(), 0, 1e-9);
    EXPECT_NEAR((hi3 - Vector3(2, 3, 4)).norm(), 0, 1e-9);
}
