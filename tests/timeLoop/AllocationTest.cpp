// The time loop allocates nothing (the design rule of the solver issue: everything that depends
// only on the reference configuration is precomputed, each thread's scratch is allocated once).
// Every C++ allocation of this test executable (an executable of its own) is counted, the global
// operator new replaced as the standard allows. A time step of a Drucker-Prager slope under
// shaking, on the rigid ground, with a fixed base, on every thread the machine has, must make none
// once the first steps have set up the threads' scratch: 2D bond-associated (the tutorial's path),
// with bond failure checked (while no bond breaks), the classic model, and 3D.

#include "Lattice.hpp"

#include "constitutive/DruckerPrager.hpp"
#include "core/Dictionary.hpp"
#include "peridynamics/BondFailureCriterion.hpp"
#include "peridynamics/ExplicitSolver.hpp"
#include "peridynamics/UniformBaseExcitation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <new>

namespace {
std::atomic<long> allocations{0};
std::atomic<long long> allocatedBytes{0};

void* counted(std::size_t size, std::size_t alignment)
{
    allocations.fetch_add(1, std::memory_order_relaxed);
    allocatedBytes.fetch_add(static_cast<long long>(size), std::memory_order_relaxed);
    if (size == 0) size = 1;
    if (size > SIZE_MAX - alignment) throw std::bad_alloc();
    void* p = alignment > alignof(std::max_align_t) ? std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment)
                                                    : std::malloc(size);
    if (!p) throw std::bad_alloc();
    return p;
}
} // namespace

void* operator new(std::size_t size) { return counted(size, 0); }
void* operator new[](std::size_t size) { return counted(size, 0); }
void* operator new(std::size_t size, std::align_val_t a) { return counted(size, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return counted(size, static_cast<std::size_t>(a)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
    try {
        return counted(size, 0);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
// (std::free takes both kinds.)
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace periSlide;

namespace {

template <int Dim> using Vec = Eigen::Matrix<double, Dim, 1>;

template <int Dim> Vec<Dim> gravity()
{
    Vec<Dim> g = Vec<Dim>::Zero();
    g[1] = -9.81;
    return g;
}

// A Drucker-Prager slope on the rigid ground y = 0 with a fixed base, shaken along x.
template <int Dim>
std::unique_ptr<ExplicitSolver<Dim>> shakenSoilSlope(const ParticleCloud& cloud,
                                                     const std::string& formulation = "bondAssociated")
{
    PeridynamicProperties properties;
    properties.horizon = 3 * cloud.dx;
    properties.formulation = formulation;
    if (formulation == "correspondence") {
        properties.stabilisation = "silling2017";
        properties.stabilisationCoefficient = 0.1;
    }
    auto solver = std::make_unique<ExplicitSolver<Dim>>(
        cloud, properties,
        std::make_unique<DruckerPrager>(Dictionary::parse(
            "model druckerPrager; rho 2000; E 2e7; nu 0.3; cohesion 2e3; frictionAngle 30; dilationAngle 0; beta 1;")),
        gravity<Dim>());
    std::vector<label> base;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (cloud.positions[i].y() < cloud.dx) base.push_back(static_cast<label>(i));
    solver->setup().boundaryConditions.addFixed(base);
    Vec<Dim> up = Vec<Dim>::Zero();
    up[1] = 1;
    solver->setup().ground = RigidGround<Dim>(Vec<Dim>::Zero(), up, 0.4);
    solver->setup().baseExcitation =
        std::make_unique<UniformBaseExcitation<Dim>>(TimeSeriesTable({0, 0.05, 0.1, 0.2}, {0, 3, -2, 0}));
    return solver;
}

// Allocations in `steps` steps after `warmUp` steps of the shaken slope (ground motion on), and
// the fraction of its bonds that have yielded by then (so that the plastic returns ran).
struct Counted {
    long allocations;
    double yielded;
};
template <int Dim> Counted allocationsOfSteps(ExplicitSolver<Dim>& solver, int warmUp, int steps)
{
    const double dt = 1e-3;
    solver.initialiseAccelerations(gravity<Dim>());
    auto body = [&](int n) {
        StageSettings shaking;
        shaking.groundMotion = true;
        return solver.bodyAcceleration(shaking, n * dt);
    };
    int n = 0;
    for (; n < warmUp; ++n) solver.step(dt, 0.0, body(n));
    const long before = allocations.load();
    for (; n < warmUp + steps; ++n) solver.step(dt, 0.0, body(n));
    const long made = allocations.load() - before;
    const auto& bonds = solver.state().bonds;
    std::size_t plastic = 0;
    for (std::size_t b = 0; b < bonds.nBonds; ++b)
        plastic += bonds.internalVariable(b, DruckerPrager::equivalentPlasticStrain) > 0;
    return {made, static_cast<double>(plastic) / static_cast<double>(bonds.nBonds)};
}

} // namespace

TEST(TimeLoop, AllocationsAreCounted)
{
    // The counter sees the allocations made inside the project's shared libraries (a dictionary
    // parsed there), or the tests below could not fail.
    const long before = allocations.load();
    const Dictionary d = Dictionary::parse("key 1;");
    EXPECT_GE(allocations.load() - before, 1);
    EXPECT_TRUE(d.found("key"));
}

TEST(TimeLoop, AStepAllocatesNothing)
{
    const ParticleCloud cloud = test::squareLattice(60, 20, 0.5); // 1200 particles: above the parallel threshold
    auto solver = shakenSoilSlope<2>(cloud);
    const Counted c = allocationsOfSteps(*solver, 10, 200);
    std::cout << "200 steps on " << omp_get_max_threads() << " thread(s): " << c.allocations << " allocations, "
              << 100 * c.yielded << " % of the bonds yielded\n";
    EXPECT_EQ(c.allocations, 0);
    EXPECT_GT(c.yielded, 0.0); // the plastic returns ran, not only the elastic predictor
}

TEST(TimeLoop, AStepWithBondFailureOnAllocatesNothingWhileNoBondBreaks)
{
    // Failure checked every step (section 2.3), no bond stretched to its limit: the check itself
    // must not allocate either.
    const ParticleCloud cloud = test::squareLattice(60, 20, 0.5);
    auto solver = shakenSoilSlope<2>(cloud);
    const auto d = Dictionary::parse("type criticalStretch; criticalStretch 10;");
    solver->setup().failure =
        MaterialFailure<2>(solver->model(), BondFailureRegistry::create("criticalStretch", d.where(), "criterion", d, BondFailureContext{}), true);
    EXPECT_EQ(allocationsOfSteps(*solver, 10, 200).allocations, 0);
}

TEST(TimeLoop, AStepOfTheClassicModelAllocatesNothing)
{
    const ParticleCloud cloud = test::squareLattice(60, 20, 0.5);
    auto solver = shakenSoilSlope<2>(cloud, "correspondence");
    EXPECT_EQ(allocationsOfSteps(*solver, 10, 100).allocations, 0);
}

TEST(TimeLoop, A3DStepAllocatesNothing)
{
    const ParticleCloud cloud = test::squareLattice(12, 10, 0.5, 9); // 1080 particles: above the parallel threshold
    auto solver = shakenSoilSlope<3>(cloud);
    const Counted c = allocationsOfSteps(*solver, 3, 10);
    EXPECT_EQ(c.allocations, 0);
    EXPECT_GT(c.yielded, 0.0);
}

TEST(TimeLoop, TheStableTimeStepEstimateHoldsNoBondState)
{
    // The estimate's force evaluations take the linearised elastic force of the bond-associated
    // model, which needs no bond state: what it allocates (positions, forces) is per particle, far
    // below one row of doubles per bond; a bond state (6 stress and Dim^2 F rows, the internal
    // variables) is 13 rows or more. The classic model keeps a state of its own for it. (The second
    // estimate is counted: the first also allocates the threads' scratch that the steps keep.)
    const auto check = [](auto& solver, bool holdsNone, const char* what) {
        solver.stableTimeStep();
        const long long before = allocatedBytes.load();
        const double dt = solver.stableTimeStep();
        const long long bytes = allocatedBytes.load() - before;
        const double perBond = static_cast<double>(bytes) / static_cast<double>(solver.model().nBonds());
        std::cout << what << ": stable time step " << dt << " s, " << bytes << " bytes allocated (" << perBond << " a bond)\n";
        EXPECT_GT(dt, 0.0);
        if (holdsNone) EXPECT_LT(perBond, 8.0);
        else EXPECT_GT(perBond, 13 * 8.0); // the counter sees a bond state where there is one
    };
    const ParticleCloud plane = test::squareLattice(60, 20, 0.5), solid = test::squareLattice(12, 10, 0.5, 9);
    check(*shakenSoilSlope<2>(plane), true, "2D");
    check(*shakenSoilSlope<3>(solid), true, "3D");
    check(*shakenSoilSlope<2>(plane, "correspondence"), false, "2D classic");
}
