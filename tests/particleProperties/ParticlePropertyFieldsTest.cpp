// Per-particle property fields (0/cohesion from setCohesionField) reach every bond of their
// particle, a field equal to the uniform value changes nothing (bit for bit), and the written
// per-particle averages are the bond values.

#include "constitutive/ConstitutiveModel.hpp"
#include "particles/ParticleGenerator.hpp"
#include "peridynamics/ExplicitSolver.hpp"
#include "peridynamics/ParticlePropertyFields.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace periSlide;

namespace {

struct Block {
    ParticleCloud cloud;
    PeridynamicProperties properties;
    Dictionary material;
    Block()
    {
        auto d = Dictionary::parse("dx 0.5; regions { b { type box; min (0 0); max (4 3); } }"
                                   "sets { base { type box; min (0 0); max (4 0.5); } }",
                                   "blockParticlesDict");
        cloud = generateParticles(d);
        properties = PeridynamicProperties::read(Dictionary::parse("horizonFactor 3;", "peridynamicProperties"), cloud.dx);
        material = Dictionary::parse("model druckerPrager; rho 2000; E 2e7; nu 0.3; cohesion 4e3; frictionAngle 20; "
                                     "dilationAngle 0; beta -1;",
                                     "materialProperties");
    }
    std::unique_ptr<ExplicitSolver<2>> solver() const
    {
        return std::make_unique<ExplicitSolver<2>>(cloud, properties, ConstitutiveModelRegistry::New(material),
                                                   Eigen::Vector2d(0, -9.81));
    }
};

int slot(const ConstitutiveModel& m, const std::string& name)
{
    auto names = m.internalVariableNames();
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

} // namespace

TEST(ParticlePropertyFields, EveryBondTakesItsParticlesValue)
{
    Block b;
    auto s = b.solver();
    std::vector<double> cohesion(b.cloud.size());
    for (std::size_t i = 0; i < cohesion.size(); ++i) cohesion[i] = 1000.0 + 10.0 * i;
    s->applyParticleFields({{"cohesion", cohesion}});
    const auto& fam = s->model().families();
    const auto& bonds = s->state().bonds;
    const int c0 = slot(s->model().material(), "initialCohesion");
    for (std::size_t a = 0; a < fam.nParticles(); ++a)
        for (std::int64_t k = fam.offsets[a]; k < fam.offsets[a + 1]; ++k)
            ASSERT_EQ(bonds.internalVariable(k, c0), cohesion[a]) << "bond " << k << " of particle " << a;
    // The per-particle output averages its bonds: here all equal to the particle's value.
    auto out = averageInternalVariable("cohesion", s->model().material(), fam, bonds.stride, bonds.internal, bonds.intact);
    for (std::size_t a = 0; a < out.size(); ++a) EXPECT_EQ(out[a], cohesion[a]);
}

TEST(ParticlePropertyFields, AFieldEqualToTheUniformValueChangesNothing)
{
    Block b;
    auto uniform = b.solver();
    auto fielded = b.solver();
    fielded->applyParticleFields({{"cohesion", std::vector<double>(b.cloud.size(), 4e3)}});
    for (auto* s : {uniform.get(), fielded.get()}) s->initialiseAccelerations(s->bodyAcceleration(StageSettings{}, 0.0));
    for (int n = 0; n < 200; ++n) {
        uniform->step(1e-4, 5.0, Eigen::Vector2d(0, -9.81));
        fielded->step(1e-4, 5.0, Eigen::Vector2d(0, -9.81));
    }
    EXPECT_EQ(uniform->state().x, fielded->state().x);
    EXPECT_EQ(uniform->state().bonds.stress, fielded->state().bonds.stress);
}

TEST(ParticlePropertyFields, ReadFromTheStartTimeDirectoryWithChecks)
{
    Block b;
    test::TemporaryDirectory dir;
    Case c(dir.path());
    auto model = ConstitutiveModelRegistry::New(b.material);
    std::ostringstream log;
    EXPECT_TRUE(readParticlePropertyFields(c, *model, b.cloud.size(), log).empty());
    EXPECT_NE(log.str().find("cohesion: uniform"), std::string::npos) << log.str();

    writeField(c.timePath("0") / "cohesion", std::vector<double>(b.cloud.size(), 3e3));
    auto fields = readParticlePropertyFields(c, *model, b.cloud.size(), log);
    ASSERT_EQ(fields.count("cohesion"), 1u);
    EXPECT_NE(log.str().find("cohesion: per particle"), std::string::npos) << log.str();

    writeField(c.timePath("0") / "cohesion", std::vector<double>(3, 3e3));
    EXPECT_THROW(readParticlePropertyFields(c, *model, b.cloud.size(), log), IOError);
    // A negative cohesion is refused when applied.
    auto s = b.solver();
    EXPECT_THROW(s->applyParticleFields({{"cohesion", std::vector<double>(b.cloud.size(), -1.0)}}), Error);
}
