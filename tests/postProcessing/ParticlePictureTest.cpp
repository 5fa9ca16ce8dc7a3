// plotParticles: the picture's data hold the chosen component at the current positions.

#include "particles/ParticleGenerator.hpp"
#include "postProcessing/ParticlePicture.hpp"

#include "TemporaryDirectory.hpp"

#include "core/GnuplotFigure.hpp"

#include <gtest/gtest.h>

#include <fstream>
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
