// The setCohesionField application on a case built in memory (particles written with
// writeParticleCloud, not by blockParticles): what it writes, -realization, -uniform, bad input.

#include "TestPoints.hpp"
#include "TemporaryDirectory.hpp"

#include "core/AtomicFile.hpp"
#include "core/Case.hpp"
#include "core/FoamFile.hpp"
#include "particles/ParticleCloud.hpp"
#include "randomFields/RandomField.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

using namespace periSlide;
using namespace periSlide::test;
namespace fs = std::filesystem;

namespace {

const char* const dictText = R"(FoamFile { version 2.0; format ascii; class dictionary; object setCohesionFieldDict; }
field cohesion;
mode random;
distribution logNormal;
mean 5000;
CoV 0.2;
correlation { model squaredExponential; scales (20 4); }
generator MLE;
MLECoeffs { nodesPerScale 8; }
choleskyCoeffs { maxPoints 20000; }
seed 2024;
)";

/// A 60 m x 10 m block of cells of side dx (particles at the cells' centres), as blockParticles
/// fills a region that the spacing fits.
PointSet cellCentredBlock(double dx)
{
    PointSet p;
    const int nx = static_cast<int>(std::lround(60 / dx)), ny = static_cast<int>(std::lround(10 / dx));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) p.positions.emplace_back((i + 0.5) * dx, (j + 0.5) * dx, 0.0);
    return p;
}

struct SlopeCase {
    TemporaryDirectory dir;
    double dx;
    PointSet points;
    SlopeCase(const std::string& dict = dictText, double spacing = 0.5, bool cellCentred = false)
        : dx(spacing), points(cellCentred ? cellCentredBlock(dx) : seismicSlopeLattice(dx))
    {
        ParticleCloud cloud;
        cloud.nDim = 2;
        cloud.dx = dx;
        cloud.positions = points.positions;
        cloud.volumes.assign(points.size(), dx * dx);
        cloud.material.assign(points.size(), 0);
        for (std::size_t i = 0; i < points.size(); ++i) cloud.globalId.push_back(static_cast<label>(i));
        cloud.materialNames = {"soil"};
        dir.write("system/controlDict", "FoamFile { class dictionary; object controlDict; }\nwriteFormat binary;\n");
        dir.write("system/setCohesionFieldDict", dict);
        writeParticleCloud(Case(dir.path()), cloud);
    }
    int run(const std::string& options = "") const
    {
        const fs::path app = binaryDir() / "bin" / "setCohesionField";
        const std::string cmd = "'" + app.string() + "' -case '" + dir.path().string() + "' " + options + " > '" +
                                (dir.path() / "log").string() + "' 2>&1";
        return std::system(cmd.c_str());
    }
    /// The points with the box their cells fill (half a spacing beyond the outer ones), over which
    /// setCohesionField lays MLE's grid.
    PointSet pointsInTheirCells() const
    {
        PointSet p = points;
        auto [lo, hi] = p.boundingBox();
        const Vector3 half(dx / 2, dx / 2, 0);
        p.domain = std::pair{Vector3(lo - half), Vector3(hi + half)};
        return p;
    }
    std::vector<double> field() const { return readField<double>(dir.path() / "0" / "cohesion"); }
};

} // namespace

TEST(SetCohesionField, WritesTheFieldSummaryAndPicture)
{
    const SlopeCase c;
    ASSERT_EQ(c.run("-realization 3"), 0) << readFileToString(c.dir.path() / "log");
    const std::vector<double> v = c.field();
    ASSERT_EQ(v.size(), c.points.size());
    // The field is realisation 3 of the library's MLE field with these parameters (binary: exact).
    std::ostringstream log;
    const RandomField f(Dictionary::parse(dictText), c.pointsInTheirCells(), log);
    EXPECT_EQ(v, f.realise(RandomStream(2024, 3)));
    for (double x : v) EXPECT_GT(x, 0); // log-normal

    // The summary repeats the sample statistics of what was written (recomputed here).
    const Dictionary s = readDictionaryFile(c.dir.path() / "postProcessing/setCohesionField/cohesionSummary");
    double mean = 0;
    for (double x : v) mean += x / v.size();
    double ss = 0;
    for (double x : v) ss += (x - mean) * (x - mean);
    EXPECT_NEAR(s.get<double>("mean"), mean, 1e-9 * mean);
    EXPECT_NEAR(s.get<double>("CoV"), std::sqrt(ss / (v.size() - 1)) / mean, 1e-9);
    EXPECT_EQ(s.get<double>("min"), *std::min_element(v.begin(), v.end()));
    EXPECT_EQ(s.get<double>("max"), *std::max_element(v.begin(), v.end()));
    EXPECT_EQ(s.get<std::string>("generator"), "MLE");
    EXPECT_EQ(s.get<std::int64_t>("seed"), 2024);
    EXPECT_EQ(s.get<std::int64_t>("realization"), 3);

    const fs::path png = c.dir.path() / "postProcessing/setCohesionField/cohesion.png";
    if (std::system("gnuplot -e 'set terminal pngcairo' > /dev/null 2>&1") == 0) {
        ASSERT_TRUE(fs::exists(png));
        const std::string bytes = readFileToString(png);
        ASSERT_GT(bytes.size(), 1000u);
        EXPECT_EQ(bytes.substr(1, 3), "PNG");
    }
    const std::string out = readFileToString(c.dir.path() / "log");
    EXPECT_NE(out.find("Wrote"), std::string::npos);
    EXPECT_NE(out.find("mean"), std::string::npos);
}

TEST(SetCohesionField, RealisationsDifferAndRepeat)
{
    const SlopeCase c;
    ASSERT_EQ(c.run(), 0);
    const auto r0 = c.field();
    ASSERT_EQ(c.run("-realization 1"), 0);
    const auto r1 = c.field();
    ASSERT_EQ(c.run("-realization 0"), 0);
    EXPECT_EQ(c.field(), r0);
    EXPECT_NE(r0, r1);
}

TEST(SetCohesionField, OneRealisationAtEverySpacing)
{
    // Blocks of 60 m x 10 m at dx = 1, 0.5 and 10/24 m (particleConvergence's coarsest spacing, the
    // tutorial's, and softeningConvergence's m = 6) fill the same box, so MLE lays the same grid over
    // them (25 x 21 nodes, h = 2.5 x 0.5 m) and they sample one field: the value at each particle
    // and at the nearest particle at dx = 0.5 m (at most 0.36 m apart, against scales of 20 m x 4 m)
    // are almost perfectly correlated. Another realisation gives a correlation near 0: so did a
    // grid spanning the particles' own bounding box in whole elements (20 or 21 rows of nodes at
    // these spacings), and so would a grid over the particles' own box at dx = 1 m, whose centres
    // lie a whole node spacing (dx / 2 = h) inside the block.
    const SlopeCase reference(dictText, 0.5, true);
    ASSERT_EQ(reference.run("-realization 5"), 0) << readFileToString(reference.dir.path() / "log");
    const auto b = reference.field();
    for (const double dx : {1.0, 10.0 / 24}) {
        const SlopeCase other(dictText, dx, true);
        ASSERT_EQ(other.run("-realization 5"), 0) << readFileToString(other.dir.path() / "log");
        const auto a = other.field();
        std::vector<double> x, y;
        for (std::size_t i = 0; i < other.points.size(); ++i) {
            const Vector3& p = other.points.positions[i];
            const std::size_t k = nearestPoint(reference.points, p[0], p[1]);
            ASSERT_LT((reference.points.positions[k] - p).norm(), 0.36);
            x.push_back(std::log(a[i]));
            y.push_back(std::log(b[k]));
        }
        double mx = 0, my = 0;
        for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / x.size(), my += y[i] / y.size();
        double sxy = 0, sxx = 0, syy = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            sxy += (x[i] - mx) * (y[i] - my);
            sxx += (x[i] - mx) * (x[i] - mx);
            syy += (y[i] - my) * (y[i] - my);
        }
        EXPECT_GT(sxy / std::sqrt(sxx * syy), 0.95) << "dx " << dx;
        EXPECT_NE(readFileToString(other.dir.path() / "log").find("MLE: grid of 25 x 21 nodes, spacing (2.5 0.5)"),
                  std::string::npos)
            << readFileToString(other.dir.path() / "log");
    }
}

TEST(SetCohesionField, UniformWritesTheMeanEverywhere)
{
    const SlopeCase c;
    ASSERT_EQ(c.run("-uniform"), 0) << readFileToString(c.dir.path() / "log");
    for (double x : c.field()) EXPECT_EQ(x, 5000.0);
    const Dictionary s = readDictionaryFile(c.dir.path() / "postProcessing/setCohesionField/cohesionSummary");
    EXPECT_EQ(s.get<double>("CoV"), 0.0);
}

TEST(SetCohesionField, OtherPropertyByName)
{
    std::string d = dictText;
    d.replace(d.find("field cohesion;"), 15, "field frictionAngle; units deg;");
    d.replace(d.find("mean 5000;"), 10, "mean 15;");
    const SlopeCase c(d);
    ASSERT_EQ(c.run(), 0) << readFileToString(c.dir.path() / "log");
    EXPECT_EQ(readField<double>(c.dir.path() / "0" / "frictionAngle").size(), c.points.size());
}

TEST(SetCohesionField, BadInputFailsNamingTheKey)
{
    std::string d = dictText;
    d.replace(d.find("seed 2024;"), 10, "sede 2024;");
    const SlopeCase c(d);
    EXPECT_NE(c.run(), 0);
    const std::string out = readFileToString(c.dir.path() / "log");
    EXPECT_NE(out.find("seed"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(c.dir.path() / "0" / "cohesion"));

    std::string d2 = dictText;
    d2.replace(d2.find("generator MLE;"), 14, "generator MLF;");
    const SlopeCase c2(d2);
    EXPECT_NE(c2.run(), 0);
    EXPECT_NE(readFileToString(c2.dir.path() / "log").find("MLF"), std::string::npos);
}

TEST(SetCohesionField, CrossCorrelatedSecondField)
{
    std::string d = dictText;
    d += "crossCorrelatedField { field frictionAngle; units deg; distribution normal; mean 15; CoV 0.1; "
         "coefficient -0.5; }\n";
    const SlopeCase c(d);
    ASSERT_EQ(c.run("-realization 2"), 0) << readFileToString(c.dir.path() / "log");
    const auto cohesion = c.field();
    const auto phi = readField<double>(c.dir.path() / "0" / "frictionAngle");
    ASSERT_EQ(phi.size(), c.points.size());
    // Exactly the library's pair: G1 = Z1, G2 = r Z1 + sqrt(1 - r^2) Z2 (binary output: bit for bit).
    std::ostringstream log;
    Dictionary lib = Dictionary::parse(dictText);
    const RandomField f(lib, c.pointsInTheirCells(), log);
    const auto [g1, g2] = crossCorrelatedPair(f.generator(), RandomStream(2024, 2), -0.5);
    const Marginal m(Marginal::Kind::normal, 15, 0.1);
    for (std::size_t i = 0; i < phi.size(); ++i) {
        ASSERT_EQ(cohesion[i], f.marginal()(g1[i]));
        ASSERT_EQ(phi[i], m(g2[i]));
    }
    const Dictionary s = readDictionaryFile(c.dir.path() / "postProcessing/setCohesionField/frictionAngleSummary");
    EXPECT_EQ(s.get<double>("crossCorrelation"), -0.5);
    EXPECT_TRUE(std::filesystem::exists(c.dir.path() / "postProcessing/setCohesionField/frictionAngle.dat"));
}

namespace {
std::string withoutMean(std::string d)
{
    d.erase(d.find("mean 5000;\n"), 11);
    return d;
}
const char* const materials = "FoamFile { class dictionary; object materialProperties; }\nmodel druckerPrager; rho 2500; E 30e6; nu 0.25;\n"
                              "cohesion 5e3;\nfrictionAngle 15;\n";
} // namespace

TEST(SetCohesionField, MeanFromMaterialProperties)
{
    // No mean in the dictionary: materialProperties' cohesion 5e3, the field of `mean 5000` bit for bit.
    const SlopeCase c(withoutMean(dictText));
    c.dir.write("constant/materialProperties", materials);
    ASSERT_EQ(c.run("-realization 1"), 0) << readFileToString(c.dir.path() / "log");
    std::ostringstream log;
    const RandomField f(Dictionary::parse(dictText), c.pointsInTheirCells(), log);
    EXPECT_EQ(c.field(), f.realise(RandomStream(2024, 1)));
    const std::string out = readFileToString(c.dir.path() / "log");
    EXPECT_NE(out.find("Mean cohesion 5000 Pa from "), std::string::npos) << out;
    EXPECT_NE(out.find("constant/materialProperties:3"), std::string::npos) << out;
    EXPECT_EQ(out.find("WARNING"), std::string::npos) << out;
    EXPECT_EQ(readDictionaryFile(c.dir.path() / "postProcessing/setCohesionField/cohesionSummary").get<double>("targetMean"), 5000.0);

    // -uniform: 5000 everywhere, from materialProperties too.
    ASSERT_EQ(c.run("-uniform"), 0) << readFileToString(c.dir.path() / "log");
    for (double x : c.field()) ASSERT_EQ(x, 5000.0);

    // Neither a mean nor materialProperties: an error that says what to give.
    const SlopeCase none(withoutMean(dictText));
    EXPECT_NE(none.run(), 0);
    EXPECT_NE(readFileToString(none.dir.path() / "log").find("give mean in the dictionary, or cohesion in constant/materialProperties"),
              std::string::npos)
        << readFileToString(none.dir.path() / "log");
}

TEST(SetCohesionField, MeanThatDisagreesWithMaterialPropertiesWarnsAndWins)
{
    std::string d = dictText;
    d.replace(d.find("mean 5000;"), 10, "mean 6000;");
    const SlopeCase c(d);
    c.dir.write("constant/materialProperties", materials);
    ASSERT_EQ(c.run("-uniform"), 0) << readFileToString(c.dir.path() / "log");
    for (double x : c.field()) ASSERT_EQ(x, 6000.0);
    const std::string out = readFileToString(c.dir.path() / "log");
    for (const char* s : {"WARNING", "system/setCohesionFieldDict:5", "mean 6000 Pa differs from", "constant/materialProperties:3",
                          "cohesion 5000 Pa"})
        EXPECT_NE(out.find(s), std::string::npos) << s << "\n" << out;
}
