// The renumberParticles application on a case written row by row (writeParticleCloud, not
// blockParticles): every particle keeps its data, field values and set membership, found by its
// position; the order it writes has the bandwidth of the columns (brute force over all pairs);
// a case already in order, runs stopped half-way, a case with results, a folder in 0/ and a field
// of the wrong size.

#include "TemporaryDirectory.hpp"

#include "core/AtomicFile.hpp"
#include "core/Case.hpp"
#include "particles/ParticleCloud.hpp"

#include "IndexBandwidth.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

using namespace periSlide;
using namespace periSlide::test;
namespace fs = std::filesystem;

namespace {

constexpr int nx = 30, ny = 6;

struct RowByRowCase {
    TemporaryDirectory dir;
    RowByRowCase()
    {
        ParticleCloud cloud;
        cloud.nDim = 2;
        cloud.dx = 1;
        cloud.materialNames = {"soil", "rock"};
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                cloud.positions.emplace_back(i + 0.5, j + 0.5, 0);
                cloud.volumes.push_back(1.0 + 1e-3 * i + 1e-5 * j);
                cloud.material.push_back(j < 2 ? 1 : 0);
                cloud.globalId.push_back(1000 + j * nx + i);
            }
        for (int j = 0; j < ny; ++j) cloud.sets["left"].push_back(j * nx); // x = 0.5
        for (int i = 0; i < nx; i += 7) cloud.sets["sparse"].push_back(2 * nx + i);
        dir.write("system/controlDict", "FoamFile { class dictionary; object controlDict; }\nwriteFormat ascii;\n");
        writeParticleCloud(Case(dir.path()), cloud);
        std::vector<double> cohesion;
        for (const Vector3& p : cloud.positions) cohesion.push_back(cohesionAt(p));
        writeField(dir.path() / "0" / "cohesion", cohesion, {WriteFormat::binary, 17, "0"});
        writeField(dir.path() / "0" / "U", cloud.positions, {WriteFormat::ascii, 17, "0"});
    }
    static double cohesionAt(const Vector3& p) { return 5000 + 17.25 * p.x() + 0.125 * p.y() + 1.0 / 3.0; }
    int run() const
    {
        const fs::path app = binaryDir() / "bin" / "renumberParticles";
        const std::string cmd = "'" + app.string() + "' -case '" + dir.path().string() + "' > '" + (dir.path() / "log").string() + "' 2>&1";
        return std::system(cmd.c_str());
    }
    std::string log() const { return readFileToString(dir.path() / "log"); }
    ParticleCloud cloud() const { return readParticleCloud(Case(dir.path())); }
};


} // namespace

TEST(RenumberParticles, EveryParticleKeepsItsDataFieldsAndSets)
{
    const RowByRowCase c;
    ASSERT_EQ(bandwidthByBruteForce(c.cloud().positions, 3.0), static_cast<std::size_t>(3 * nx));
    ASSERT_EQ(c.run(), 0) << c.log();
    EXPECT_NE(c.log().find("up to 90 indices apart; renumbered 18"), std::string::npos) << c.log();
    const ParticleCloud r = c.cloud();
    ASSERT_EQ(r.size(), static_cast<std::size_t>(nx * ny));
    EXPECT_EQ(bandwidthByBruteForce(r.positions, 3.0), static_cast<std::size_t>(3 * ny));
    const auto cohesion = readField<double>(c.dir.path() / "0" / "cohesion");
    const auto U = readField<Vector3>(c.dir.path() / "0" / "U");
    for (std::size_t k = 0; k < r.size(); ++k) {
        const Vector3& p = r.positions[k];
        const int i = static_cast<int>(p.x()), j = static_cast<int>(p.y()); // the lattice point it was made as
        EXPECT_EQ(k, static_cast<std::size_t>(i * ny + j)); // column by column
        EXPECT_EQ(r.globalId[k], 1000 + j * nx + i);
        EXPECT_EQ(r.volumes[k], 1.0 + 1e-3 * i + 1e-5 * j);
        EXPECT_EQ(r.material[k], j < 2 ? 1 : 0);
        EXPECT_EQ(cohesion[k], RowByRowCase::cohesionAt(p)); // bit for bit
        EXPECT_EQ(U[k], p);
    }
    for (label m : r.set("left")) EXPECT_EQ(r.positions[m].x(), 0.5);
    EXPECT_EQ(r.set("left"), (std::vector<label>{0, 1, 2, 3, 4, 5}));
    std::vector<label> sparse;
    for (int i = 0; i < nx; i += 7) sparse.push_back(i * ny + 2);
    EXPECT_EQ(r.set("sparse"), sparse);

    // Again: in order already, nothing rewritten.
    const std::string before = readFileToString(c.dir.path() / "constant/particles/positions");
    const auto stamp = fs::last_write_time(c.dir.path() / "0" / "cohesion");
    ASSERT_EQ(c.run(), 0) << c.log();
    EXPECT_NE(c.log().find("in order already: nothing written"), std::string::npos) << c.log();
    EXPECT_EQ(readFileToString(c.dir.path() / "constant/particles/positions"), before);
    EXPECT_EQ(fs::last_write_time(c.dir.path() / "0" / "cohesion"), stamp);
}

TEST(RenumberParticles, ARunStoppedWhileRenamingIsFinishedAndOneStoppedWhileStagingIsUndone)
{
    // What a complete run writes, for comparison.
    const RowByRowCase reference;
    ASSERT_EQ(reference.run(), 0) << reference.log();
    auto filesOf = [](const fs::path& root) {
        std::map<std::string, std::string> out;
        for (const auto& e : fs::recursive_directory_iterator(root))
            if (e.is_regular_file() && e.path().filename() != "log") out[fs::relative(e.path(), root).string()] = readFileToString(e.path());
        return out;
    };
    const auto expected = filesOf(reference.dir.path());

    // Stopped while renaming: everything staged (with `complete`), 0/cohesion already moved.
    const RowByRowCase stopped;
    const fs::path staging = stopped.dir.path() / ".renumberParticles";
    for (const auto& [relative, text] : expected)
        if (relative.rfind("constant/particles", 0) == 0 || relative.rfind("0/", 0) == 0) {
            const fs::path to = (relative == "0/cohesion" ? stopped.dir.path() : staging) / relative;
            fs::create_directories(to.parent_path());
            writeFileAtomically(to, [&](std::ostream& os) { os << text; });
        }
    writeFileAtomically(staging / "complete", [](std::ostream& os) { os << "staged\n"; });
    ASSERT_EQ(stopped.run(), 0) << stopped.log();
    EXPECT_NE(stopped.log().find("Finishing the renumbering"), std::string::npos) << stopped.log();
    EXPECT_FALSE(fs::exists(staging));
    EXPECT_EQ(filesOf(stopped.dir.path()), expected); // not renumbered twice

    // Stopped while staging (no `complete`): the staging is dropped, the case renumbered once.
    const RowByRowCase early;
    fs::create_directories(early.dir.path() / ".renumberParticles" / "0");
    writeFileAtomically(early.dir.path() / ".renumberParticles" / "0" / "cohesion", [](std::ostream& os) { os << "half"; });
    ASSERT_EQ(early.run(), 0) << early.log();
    EXPECT_FALSE(fs::exists(early.dir.path() / ".renumberParticles"));
    EXPECT_EQ(filesOf(early.dir.path()), expected);
}

TEST(RenumberParticles, RefusesACaseWithResultsOrAFieldOfAnotherSize)
{
    {
        const RowByRowCase c;
        const std::string before = readFileToString(c.dir.path() / "constant/particles/positions");
        fs::create_directories(c.dir.path() / "0.5");
        EXPECT_NE(c.run(), 0);
        EXPECT_NE(c.log().find("0.5"), std::string::npos) << c.log();
        EXPECT_NE(c.log().find("before running pdFoam"), std::string::npos) << c.log();
        EXPECT_EQ(readFileToString(c.dir.path() / "constant/particles/positions"), before);
    }
    {
        const RowByRowCase c;
        const std::string before = readFileToString(c.dir.path() / "constant/particles/positions");
        fs::create_directories(c.dir.path() / "0" / "restart");
        EXPECT_NE(c.run(), 0);
        EXPECT_NE(c.log().find("restart: is not a per-particle field"), std::string::npos) << c.log();
        EXPECT_EQ(readFileToString(c.dir.path() / "constant/particles/positions"), before);
    }
    {
        const RowByRowCase c;
        const std::string before = readFileToString(c.dir.path() / "constant/particles/positions");
        const std::string cohesionBefore = readFileToString(c.dir.path() / "0/cohesion");
        writeField(c.dir.path() / "0" / "short", std::vector<double>(7, 1.0), {WriteFormat::ascii, 6, "0"});
        EXPECT_NE(c.run(), 0);
        EXPECT_NE(c.log().find("short"), std::string::npos) << c.log();
        EXPECT_NE(c.log().find("7 values, expected one per particle (180)"), std::string::npos) << c.log();
        // Nothing written: the check comes before every write.
        EXPECT_EQ(readFileToString(c.dir.path() / "constant/particles/positions"), before);
        EXPECT_EQ(readFileToString(c.dir.path() / "0/cohesion"), cohesionBefore);
    }
}
