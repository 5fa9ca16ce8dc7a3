// The plane-strain limit of the 3D slope (tutorials/landslide/slope3D: the seismic slope extruded,
// side rollers, uniform width): its mid-width layer moves as the 2D slope (tutorials/landslide/
// seismicSlope, plane strain) at the same spacing and settings (dx 1.25 m, delta 3 dx, the same
// soil with a uniform cohesion, gravity then 1-2 s of the same shaking), run through the
// applications users run. The tolerance is the difference that the 2D slope itself shows between
// two spacings (1.25 and 0.625 m): the 3D slope with rollers must be nearer to plane strain than
// the 2D discretisation is to its own refinement.

#include "TemporaryDirectory.hpp"
#include "core/AtomicFile.hpp"
#include "core/Field.hpp"
#include "particles/ParticleCloud.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {

void run(const fs::path& caseDir, const std::string& command)
{
    const std::string app = command.substr(0, command.find(' '));
    const std::string cmd = (test::binaryDir() / "bin" / command).string() + " -case " + caseDir.string() + " > " +
                            (caseDir / ("log." + app)).string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << readFileToString(caseDir / ("log." + app));
}

void set(const fs::path& caseDir, const std::string& file, const std::string& entry, const std::string& value)
{
    const std::string cmd = (test::binaryDir() / "bin" / "pdDictionary").string() + " -case " + caseDir.string() + " " + file +
                            " -entry " + entry + " -set '" + value + "' > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << file << " " << entry;
}

// A copy of a tutorial at spacing dx (bands of one and two rows), step dt, end time T, with the
// ground motion of the 3D tutorial (10 s, resampled to the solver's step) and no random field.
fs::path prepare(const fs::path& root, const std::string& tutorial, const std::string& name, double dx, double dt, double T)
{
    const fs::path dir = root / name;
    fs::copy(test::sourceDir() / "tutorials/landslide" / tutorial, dir, fs::copy_options::recursive);
    fs::copy_file(test::sourceDir() / "tutorials/landslide/slope3D/system/prepareGroundMotionDict", dir / "system/prepareGroundMotionDict",
                  fs::copy_options::overwrite_existing);
    set(dir, "system/blockParticlesDict", "dx", formatNumber(dx));
    set(dir, "system/blockParticlesDict", "oneRow", formatNumber(dx));
    set(dir, "system/blockParticlesDict", "twoRows", formatNumber(2 * dx));
    set(dir, "system/controlDict", "deltaT", formatNumber(dt));
    set(dir, "system/controlDict", "endTime", formatNumber(T));
    set(dir, "system/controlDict", "writeInterval", std::to_string(static_cast<long>(std::lround(T / dt))));
    run(dir, "blockParticles");
    run(dir, "prepareGroundMotion");
    run(dir, "pdFoam");
    return dir;
}

struct Displacements {
    std::map<std::pair<long, long>, Vector3> byCell; // the particles by (x, y) in units of 1e-6 m
    double runout = 0;                               // the largest D.x
    double largest = 0;                              // the largest |D|
};

// D at the last time of the case; in 3D only the layer at z = zLayer.
Displacements displacements(const fs::path& dir, double zLayer = -1)
{
    const Case c(dir);
    const ParticleCloud cloud = readParticleCloud(c);
    const auto times = c.times();
    const auto D = readField<Vector3>(c.timePath(times.back().name) / "D");
    Displacements out;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Vector3& X = cloud.positions[i];
        if (zLayer >= 0 && std::abs(X.z() - zLayer) > 1e-6) continue;
        out.byCell[{std::lround(X.x() * 1e6), std::lround(X.y() * 1e6)}] = D[i];
        out.runout = std::max(out.runout, D[i].x());
        out.largest = std::max(out.largest, D[i].norm());
    }
    return out;
}

} // namespace

TEST(PlaneStrainLimit, MidWidthOfThe3DSlopeWithRollersMovesAsThe2DSlope)
{
    test::TemporaryDirectory root;
    const double T = 4; // geostatic (to rest within its 3 s) and then shaking to t = 4 s
    const auto slope3D = prepare(root.path(), "slope3D", "slope3D", 1.25, 3e-3, T);
    const auto coarse = prepare(root.path(), "seismicSlope", "coarse", 1.25, 3e-3, T);
    const auto fine = prepare(root.path(), "seismicSlope", "fine", 0.625, 1.5e-3, T);

    const auto d3 = displacements(slope3D, 4.375); // the mid-width layer of 7
    const auto d2 = displacements(coarse), d2fine = displacements(fine);
    ASSERT_EQ(d3.byCell.size(), d2.byCell.size());
    double worst = 0;
    for (const auto& [cell, D] : d2.byCell) {
        const auto it = d3.byCell.find(cell);
        ASSERT_NE(it, d3.byCell.end()) << "no 3D particle at the 2D particle (" << cell.first * 1e-6 << ", " << cell.second * 1e-6 << ")";
        worst = std::max(worst, (it->second.head<2>() - D.head<2>()).norm());
        EXPECT_LT(std::abs(it->second.z()), 1e-3 * d2.largest); // the layer stays in its plane
    }
    const double refinement = std::abs(d2fine.runout - d2.runout);
    std::cout << "run-out (largest D.x) at t = " << T << " s: 3D mid-width " << d3.runout << " m, 2D " << d2.runout << " m (dx 0.625: "
              << d2fine.runout << " m); largest |D| 2D " << d2.largest << " m; largest |D_3D - D_2D| over the layer " << worst
              << " m\n";
    EXPECT_GT(d2.runout, 1e-3); // the shaking moves the slope: the comparison is not of zeros
    EXPECT_GT(refinement, 0.0);
    EXPECT_LT(std::abs(d3.runout - d2.runout), refinement);
    EXPECT_LT(worst, refinement);
}
