// The vectorised stress updates (kernels/PlaneStrainStressUpdate.hpp in 2D, kernels/StressUpdate3D.hpp
// in 3D, used with the default variational force state) write out the Hughes-Winget update
// (eq. 37-46) by hand, the 3D one with a closed-form Cayley rotation instead of Eigen's inverses; the
// bondStress force state integrates each bond with constitutive/HughesWinget.hpp instead. The stress
// update does not depend on the force state, so over a few steps of a large non-affine motion
// (rotation with random perturbations) both must give the same bond stresses, deformation gradients
// and internal variables, for linear elastic and Drucker-Prager soil, with all bonds intact and with
// some broken (whose stress and internal variables must then not change at all: a broken bond
// carries nothing).

#include "Lattice.hpp"
#include "StateComparison.hpp"

#include "constitutive/DruckerPrager.hpp"
#include "constitutive/LinearElastic.hpp"
#include "peridynamics/BondAssociatedModel.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace periSlide;

namespace {
std::unique_ptr<ConstitutiveModel> material(bool druckerPrager)
{
    if (druckerPrager)
        return std::make_unique<DruckerPrager>(Dictionary::parse(
            "model druckerPrager; rho 2500; E 30e6; nu 0.25; cohesion 5e3; frictionAngle 15; dilationAngle 0; beta 1;"));
    return std::make_unique<LinearElastic>(2500, 30e6, 0.25);
}

template <int Dim> void expectTheScalarUpdate()
{
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;
    // In 3D 7 a side with delta = 3 dx: interior families of 122 bonds, 7 whole batches and a
    // partial one, and boundary particles with other sizes.
    const auto cloud = Dim == 2 ? test::squareLattice(12, 12, 0.5) : test::squareLattice(7, 7, 0.5, 7);
    for (const bool druckerPrager : {false, true})
    for (const bool someBroken : {false, true}) {
        SCOPED_TRACE(std::string(druckerPrager ? "Drucker-Prager" : "linear elastic") + (someBroken ? ", some bonds broken" : ""));
        const auto soil = material(druckerPrager);
        PeridynamicProperties vectorised, scalar;
        vectorised.horizon = scalar.horizon = 1.5;
        scalar.forceState = PeridynamicProperties::ForceState::bondStress;
        BondAssociatedModel<Dim> a(cloud, vectorised, *soil), b(cloud, scalar, *soil);
        auto sa = a.initialState(), sb = b.initialState();
        if (someBroken) {
            // Every 5th bond and its reverse, so that the batches of the vectorised kernel mix
            // broken and intact lanes; the reference (K_xi, pair blocks) rebuilt without them.
            const auto& fam = a.families();
            for (std::size_t k = 0; k < sa.nBonds; k += 5) sa.intact[k] = sa.intact[fam.reverse[k]] = 0;
            sb.intact = sa.intact;
            for (std::size_t A = 0; A < cloud.size(); ++A) {
                ASSERT_TRUE(a.rebuildReference(A, sa.intact));
                ASSERT_TRUE(b.rebuildReference(A, sb.intact));
            }
        }
        const auto initial = sa;
        std::vector<Vec> x(cloud.size());
        std::uint64_t seed = 11;
        double worstF = 0;
        for (int step = 1; step <= 20; ++step) {
            const double angle = 0.02 * step; // up to 0.4 rad
            Mat R;
            if constexpr (Dim == 2) R = Eigen::Rotation2Dd(angle).toRotationMatrix();
            else R = Eigen::AngleAxisd(angle, Eigen::Vector3d(1, -2, 3).normalized()).toRotationMatrix();
            for (std::size_t i = 0; i < x.size(); ++i) {
                seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
                const double r = static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5;
                const Vec X = a.referencePositions()[i];
                Vec shear = Vec::Zero(), perturbation = Vec::Zero();
                shear[0] = 0.01 * step * X[1];
                perturbation[0] = 2e-3 * r;
                perturbation[1] = -1e-3 * r;
                if constexpr (Dim == 3) perturbation[2] = 1.5e-3 * r * r;
                x[i] = R * (X + shear) + perturbation;
            }
            a.updateBonds(x, sa);
            b.updateBonds(x, sb);
            for (std::size_t k = 0; k < sa.nBonds; ++k)
                if (sa.intact[k]) worstF = std::max(worstF, (sa.deformationGradient(k) - sb.deformationGradient(k)).cwiseAbs().maxCoeff());
        }
        double scale = 0, worst = 0;
        for (std::size_t k = 0; k < sa.nBonds; ++k)
            for (int c = 0; c < 6; ++c) {
                scale = std::max(scale, std::abs(sb.stress[c * sb.stride + k]));
                worst = std::max(worst, std::abs(sa.stress[c * sa.stride + k] - sb.stress[c * sb.stride + k]));
            }
        const double worstQ = test::largestRelativeInternalDifference(sa, sb);
        std::cout << Dim << "D: largest stress difference " << worst << " Pa of " << scale << " Pa; F " << worstF
                  << "; internal variables " << worstQ << " of their size\n";
        EXPECT_GT(scale, 1e4);                // the motion does load the bonds
        if (druckerPrager) {                  // and the soil yields: the plastic returns are compared too
            double plastic = 0;
            for (std::size_t k = 0; k < sb.nBonds; ++k)
                plastic = std::max(plastic, sb.internalVariable(k, DruckerPrager::equivalentPlasticStrain));
            EXPECT_GT(plastic, 1e-4);
        }
        EXPECT_LT(worst, 1e-9 * scale);       // round-off of two orders of the same operations, over 20 steps
        EXPECT_LT(worstQ, 1e-9);
        EXPECT_LT(worstF, 1e-12);             // F ~ 1, the same pair products in both
        std::size_t broken = 0;
        for (std::size_t k = 0; k < sa.nBonds; ++k) {
            if (sa.intact[k]) continue;
            ++broken;
            for (int c = 0; c < 6; ++c) ASSERT_EQ(sa.stress[c * sa.stride + k], initial.stress[c * initial.stride + k]) << "bond " << k;
            for (int v = 0; v < sa.nInternal; ++v) ASSERT_EQ(sa.internalVariable(k, v), initial.internalVariable(k, v)) << "bond " << k;
        }
        EXPECT_EQ(broken > 0, someBroken);
    }
}

} // namespace

TEST(StressUpdateKernel, PlaneStrainAgreesWithTheScalarHughesWingetUpdate) { expectTheScalarUpdate<2>(); }
TEST(StressUpdateKernel, ThreeDAgreesWithTheScalarHughesWingetUpdate) { expectTheScalarUpdate<3>(); }
