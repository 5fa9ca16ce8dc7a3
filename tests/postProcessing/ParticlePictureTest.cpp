// plotParticles: the picture's data hold the chosen component at the current positions.

#include "particles/ParticleGenerator.hpp"
#include "postProcessing/ParticlePicture.hpp"

#include "TemporaryDirectory.hpp"

#include "core/GnuplotFigure.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

using namespace periSlide;

TEST(ParticlePicture, ComponentsOfVectorsAndTensors)
{
    test::TemporaryDirectory dir;
    writeField(dir.path() / "v", std::vector<Vector3>{{3, 4, 0}, {-1, 0, 2}});
    EXPECT_EQ(fieldComponent(dir.path() / "v", "x"), (std::vector<double>{3, -1}));
    EXPECT_EQ(fieldComponent(dir.path() / "v", "z"), (std::vector<double>{0, 2}));
    EXPECT_EQ(fieldComponent(dir.path() / "v", "magnitude")[0], 5.0);
    SymmTensor t;
    t.component = {1, 2, 3, 4, 5, 6};
    writeField(dir.path() / "t", std::vector<SymmTensor>{t});
    EXPECT_EQ(fieldComponent(dir.path() / "t", "yy"), (std::vector<double>{4}));
    EXPECT_THROW(fieldComponent(dir.path() / "t", "q"), Error);
    EXPECT_THROW(parseColourRange("2:1"), Error);
    EXPECT_EQ(parseColourRange("-1:2.5"), std::make_pair(-1.0, 2.5));
}

TEST(ParticlePicture, DataAtCurrentPositionsAndAFigure)
{
    test::TemporaryDirectory dir;
    Case c(dir.path());
    auto d = Dictionary::parse("dx 0.5; regions { s { type polygon; vertices ((0 0) (20 0) (10 5) (0 5)); } }", "t");
    auto cloud = generateParticles(d);
    writeParticleCloud(c, cloud);
    std::vector<Vector3> D(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) D[i] = Vector3(0.2 * cloud.positions[i].y(), 0, 0); // simple shear
    writeField(c.timePath("2") / "D", D, {WriteFormat::ascii, 17, "2"});
    std::ostringstream log;
    drawParticlePicture(c, cloud, {2.0, "2"}, PictureOptions{}, log);

    std::ifstream in(c.postProcessing("plotParticles") / "D_x_2.dat");
    std::string line;
    std::getline(in, line);
    std::size_t i = 0;
    double x, y, value;
    while (in >> x >> y >> value) {
        ASSERT_LT(i, cloud.size());
        EXPECT_NEAR(x, cloud.positions[i].x() + D[i].x(), 1e-6);
        EXPECT_NEAR(y, cloud.positions[i].y(), 1e-6);
        EXPECT_NEAR(value, 0.2 * cloud.positions[i].y(), 1e-6);
        ++i;
    }
    EXPECT_EQ(i, cloud.size());
    if (gnuplotAvailable()) {
        EXPECT_GT(std::filesystem::file_size(c.postProcessing("plotParticles") / "D_x_2.png"), 1000u) << log.str();
    }
}

namespace {

// The rows of a picture's .dat file: (first coordinate, second coordinate, value).
std::vector<Eigen::Vector3d> pictureRows(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::string header;
    std::getline(in, header);
    std::vector<Eigen::Vector3d> rows;
    double a, b, v;
    while (in >> a >> b >> v) rows.emplace_back(a, b, v);
    return rows;
}

} // namespace

// A 3D block, 8 x 4 x 6 particles (dx 0.5), value = the particle's reference z: the slice z = 1.25
// holds exactly the 32 particles of the third layer; the top view holds every particle, drawn from
// the lowest row up, so that the last 48 rows (8 x 6) are the top layer, each (x, z) once.
TEST(ParticlePicture, SliceAndTopViewOfA3DCloud)
{
    test::TemporaryDirectory dir;
    Case c(dir.path());
    auto cloud = generateParticles(Dictionary::parse("dx 0.5; regions { b { type box; min (0 0 0); max (4 2 3); } }", "t"));
    ASSERT_EQ(cloud.size(), 8u * 4 * 6);
    writeParticleCloud(c, cloud);
    std::vector<double> z(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) z[i] = cloud.positions[i].z();
    writeField(c.timePath("1") / "zRef", z, {WriteFormat::ascii, 17, "1"});
    std::ostringstream log;
    PictureOptions slice;
    slice.field = "zRef";
    slice.slice = parseSlice("z:1.25");
    drawParticlePicture(c, cloud, {1.0, "1"}, slice, log);
    const auto sliceRows = pictureRows(c.postProcessing("plotParticles") / "zRef_slicez1.25_1.dat");
    ASSERT_EQ(sliceRows.size(), 32u);
    for (const auto& r : sliceRows) EXPECT_DOUBLE_EQ(r[2], 1.25); // x, y drawn; only z = 1.25 kept

    PictureOptions top;
    top.field = "zRef";
    top.view = "top";
    drawParticlePicture(c, cloud, {1.0, "1"}, top, log);
    const auto topRows = pictureRows(c.postProcessing("plotParticles") / "zRef_top_1.dat");
    ASSERT_EQ(topRows.size(), cloud.size());
    std::set<std::pair<double, double>> seen;
    for (std::size_t k = topRows.size() - 48; k < topRows.size(); ++k) {
        EXPECT_DOUBLE_EQ(topRows[k][1], topRows[k][2]); // the second coordinate drawn is z
        seen.insert({topRows[k][0], topRows[k][1]});
    }
    EXPECT_EQ(seen.size(), 48u); // the top layer covers every column once

    EXPECT_THROW(parseSlice("w:1"), Error);
    EXPECT_THROW(parseSlice("z:1m"), Error);
    PictureOptions outside = slice;
    outside.slice = parseSlice("z:5");
    EXPECT_THROW(slicedParticles(cloud, outside), Error); // no layer there: an error, not an empty picture
}
