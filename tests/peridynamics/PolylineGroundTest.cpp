// The polyline rigid ground (2D, section 2.5 contact on the segment under each particle): a point
// mass and an elastic block on an inclined segment slide at the closed-form Coulomb acceleration
// a = g (sin(theta) - mu cos(theta)) or stick when mu > tan(theta); no particle ends below the
// polyline; a one-segment polyline gives the same bits as the plane through it.

#include "Lattice.hpp"

#include "constitutive/LinearElastic.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "peridynamics/ExplicitSolver.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

using namespace periSlide;

namespace {

constexpr double rho = 2500, E = 30e6, nu = 0.25, g = 9.81;
const double theta = 20.0 * std::numbers::pi / 180.0; // tan(theta) = 0.364

using V2 = Eigen::Vector2d;

// The height of the polyline at x by linear interpolation (written here, independently of
// RigidGround's segment search); end segments extended.
double heightAt(const std::vector<V2>& p, double x)
{
    std::size_t k = 0;
    while (k + 2 < p.size() && x >= p[k + 1].x()) ++k;
    const double s = (x - p[k].x()) / (p[k + 1].x() - p[k].x());
    return p[k].y() + s * (p[k + 1].y() - p[k].y());
}

// Flat, then down at theta from x = 0 to x = 40, then flat: the slide happens on the middle segment.
std::vector<V2> slopePolyline()
{
    const double drop = 40.0 * std::tan(theta);
    return {V2(-20, 0), V2(0, 0), V2(40, -drop), V2(80, -drop)};
}

V2 downSlope() { return V2(std::cos(theta), -std::sin(theta)); }

// A point mass advanced by the solver's scheme (half kick, drift, contact, half kick) under
// gravity; returns its velocity along the slope after time T and tracks the lowest clearance.
struct PointMassResult {
    double vAlong, sAlong, lowestClearance;
};
PointMassResult slidePointMass(double mu, double T, double dt)
{
    const auto poly = slopePolyline();
    const RigidGround<2> ground(poly, mu);
    V2 x(10.0, heightAt(poly, 10.0)), v = V2::Zero();
    const V2 x0 = x, gv(0, -g);
    const int steps = static_cast<int>(std::lround(T / dt));
    double lowest = 1e9;
    for (int n = 0; n < steps; ++n) {
        v += 0.5 * dt * gv;
        x += dt * v;
        ground.enforce(x, v);
        lowest = std::min(lowest, x.y() - heightAt(poly, x.x()));
        v += 0.5 * dt * gv;
    }
    // The last half kick is not yet constrained; the velocity the contact leaves is v - 0.5 dt g.
    const V2 vContact = v - 0.5 * dt * gv;
    return {vContact.dot(downSlope()), (x - x0).dot(downSlope()), lowest};
}

} // namespace

TEST(PolylineGround, PointMassSlidesAtCoulombAcceleration)
{
    const double mu = 0.2, T = 1.0, dt = 1e-4;
    const double a = g * (std::sin(theta) - mu * std::cos(theta));
    const auto r = slidePointMass(mu, T, dt);
    std::cout << "point mass on the incline: v = " << r.vAlong << " m/s (a T = " << a * T << "), s = " << r.sAlong
              << " m (a T^2/2 = " << 0.5 * a * T * T << ")\n";
    // Every step adds g sin dt along and removes mu g cos dt by friction, exactly a dt, except the
    // first step, which sees half the normal kick: the error is O(g dt) = 1e-3 m/s; 2e-3 allows it.
    EXPECT_NEAR(r.vAlong, a * T, 2e-3);
    // The position integrates that velocity with an O(a T dt) offset, 1.5e-4 m here; 1e-3 allows it.
    EXPECT_NEAR(r.sAlong, 0.5 * a * T * T, 1e-3);
    EXPECT_GE(r.lowestClearance, -1e-12) << "the particle crossed the polyline";
}

TEST(PolylineGround, PointMassSticksWhenFrictionExceedsTanTheta)
{
    const double mu = 0.5; // > tan(20 deg) = 0.364
    const auto r = slidePointMass(mu, 1.0, 1e-4);
    std::cout << "point mass on the incline, mu > tan theta: v = " << r.vAlong << " m/s, s = " << r.sAlong << " m\n";
    // Friction (mu g cos dt per step) exceeds the pull (g sin dt): Coulomb's law stops it every step.
    EXPECT_EQ(r.vAlong, 0.0);
    // The velocity is zero, but each drift falls g dt^2 vertically and the contact puts the particle
    // back along the slope's normal, which moves it down the slope by g dt^2 sin(theta): a creep of
    // g sin(theta) dt T in all (the first step falls half as far: 1/N = 1e-4 of it; 1e-3 allows it).
    // It vanishes with dt, and the plane form does the same on an inclined plane.
    const double creep = g * std::sin(theta) * 1e-4 * 1.0;
    EXPECT_NEAR(r.sAlong, creep, 1e-3 * creep);
    EXPECT_GE(r.lowestClearance, -1e-12);
}

namespace {

// An elastic block (16 x 6 particles) lying on the inclined segment, its base rows' centres on it.
struct BlockOnSlope {
    ParticleCloud cloud;
    std::unique_ptr<ExplicitSolver<2>> solver;
};

BlockOnSlope makeBlockOnSlope()
{
    const double dx = 0.25;
    BlockOnSlope b;
    b.cloud = test::squareLattice(16, 6, dx);
    // Local frame: x along the slope, y normal to it, the base row at y = 0.5 dx. Rotate by -theta
    // and put the base row's line onto the polyline's slope through (10, heightAt(10)).
    const auto poly = slopePolyline();
    const V2 anchor(10.0, heightAt(poly, 10.0));
    const Eigen::Rotation2Dd R(-theta);
    for (auto& p : b.cloud.positions) {
        const V2 q = anchor + R * V2(p.x(), p.y() - 0.5 * dx);
        p = Vector3(q.x(), q.y(), 0.0);
    }
    PeridynamicProperties props;
    props.horizon = 3 * dx;
    b.solver = std::make_unique<ExplicitSolver<2>>(b.cloud, props, std::make_unique<LinearElastic>(rho, E, nu), V2(0, -g));
    return b;
}

// Runs the block for time T; returns the mean velocity along the slope and the lowest clearance.
std::pair<double, double> runBlock(ExplicitSolver<2>& solver, const std::vector<V2>& poly, double T, double dtFactor = 0.5,
                                   double* dtUsed = nullptr)
{
    solver.initialiseAccelerations(V2(0, -g));
    const double dt = dtFactor * solver.stableTimeStep();
    if (dtUsed) *dtUsed = dt;
    const int steps = static_cast<int>(T / dt);
    double lowest = 1e9;
    for (int n = 0; n < steps; ++n) {
        solver.step(dt, 0, V2(0, -g));
        for (const auto& x : solver.state().x) lowest = std::min(lowest, x.y() - heightAt(poly, x.x()));
    }
    double vAlong = 0;
    for (const auto& v : solver.state().v) vAlong += v.dot(downSlope()) / solver.state().v.size();
    return {vAlong, lowest};
}

} // namespace

TEST(PolylineGround, ElasticBlockSlidesDownTheSegmentAtCoulombAcceleration)
{
    const double mu = 0.2, T = 0.4;
    const double a = g * (std::sin(theta) - mu * std::cos(theta));
    auto b = makeBlockOnSlope();
    b.solver->setup().ground = RigidGround<2>(slopePolyline(), mu);
    const auto [vAlong, lowest] = runBlock(*b.solver, slopePolyline(), T);
    std::cout << "elastic block on the incline: mean velocity " << vAlong << " m/s, a t = " << a * T
              << " m/s; lowest clearance " << lowest << " m\n";
    // 0.05 m/s as for the block on the plane (SolverTests): the block rings after gravity is
    // switched on, so the normal force on its base fluctuates about M g cos(theta).
    EXPECT_NEAR(vAlong, a * T, 0.05);
    EXPECT_GE(lowest, -1e-12) << "a particle crossed the polyline";
}

TEST(PolylineGround, ElasticBlockSticksWhenFrictionExceedsTanTheta)
{
    const double mu = 0.8, T = 0.4; // tan(theta) = 0.364: static
    double v[2], lowest[2], dt[2];
    const double factors[2] = {0.5, 0.25};
    for (int k = 0; k < 2; ++k) {
        auto b = makeBlockOnSlope();
        b.solver->setup().ground = RigidGround<2>(slopePolyline(), mu);
        std::tie(v[k], lowest[k]) = runBlock(*b.solver, slopePolyline(), T, factors[k], &dt[k]);
    }
    // It does not slide (frictionless it would be at g sin(theta) T = 1.34 m/s), but it creeps: each
    // drift moves the base row into the slope by its acceleration times dt^2, about 6 rows' weight,
    // 6 g cos(theta) dt^2, and the contact puts it back along the normal, i.e. down the slope by that
    // times sin(theta) (the same as the plane form on an inclined plane). The creep speed
    // 6 g cos sin dt (0.04 m/s at dt = 2.1 ms) is the bound, with 25 % for the ringing of the block;
    // halving dt halves it (0.35-0.65 of it), so it is an O(dt) artefact and not Coulomb sliding.
    for (int k = 0; k < 2; ++k) {
        const double creep = 6 * g * std::cos(theta) * std::sin(theta) * dt[k];
        std::cout << "elastic block on the incline, mu > tan theta, dt = " << dt[k] << " s: mean velocity " << v[k]
                  << " m/s (creep estimate " << creep << ", frictionless " << g * std::sin(theta) * T << ")\n";
        EXPECT_LT(std::abs(v[k]), 1.25 * creep);
        EXPECT_GE(lowest[k], -1e-12) << "a particle crossed the polyline";
    }
    EXPECT_GT(v[1] / v[0], 0.35);
    EXPECT_LT(v[1] / v[0], 0.65);
}

TEST(PolylineGround, OneSegmentPolylineGivesThePlaneBits)
{
    // The same inclined line, once as the plane form (point and normal as a user writes them) and
    // once as a two-point polyline read from the dictionary: the runs must agree to the bit.
    const auto poly = slopePolyline();
    const V2 A = poly[1], B = poly[2];
    auto planeRun = makeBlockOnSlope();
    planeRun.solver->setup().ground = RigidGround<2>(A, V2(-(B - A).y(), (B - A).x()), 0.2);
    auto polyRun = makeBlockOnSlope();
    std::ostringstream text;
    text.precision(17);
    text << "type polyline; points ((" << A.x() << " " << A.y() << ") (" << B.x() << " " << B.y() << ")); friction 0.2;";
    const Dictionary d = Dictionary::parse(text.str());
    polyRun.solver->setup().ground = RigidGround<2>(d);
    d.checkAllKeysUsed("test");
    ASSERT_TRUE(polyRun.solver->setup().ground->isPolyline());
    runBlock(*planeRun.solver, poly, 0.1);
    runBlock(*polyRun.solver, poly, 0.1);
    const auto& p = planeRun.solver->state();
    const auto& q = polyRun.solver->state();
    ASSERT_EQ(p.x.size(), q.x.size());
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        ASSERT_EQ(p.x[i], q.x[i]) << "position of particle " << i;
        ASSERT_EQ(p.v[i], q.v[i]) << "velocity of particle " << i;
    }

    // And a horizontal polyline against `point (0 h); normal (0 1)`, both read from a dictionary;
    // the tilted block's lowest corner falls onto it after 14 ms.
    double lowestY = 1e9;
    for (const auto& x : planeRun.cloud.positions) lowestY = std::min(lowestY, x.y());
    const double flatY = lowestY - 1e-3; // the block falls 1 mm onto it, then slides on it
    std::ostringstream h;
    h.precision(17);
    h << flatY;
    auto flatPlane = makeBlockOnSlope();
    flatPlane.solver->setup().ground = RigidGround<2>(Dictionary::parse("point (0 " + h.str() + "); normal (0 1); friction 0.3;"));
    auto flatPoly = makeBlockOnSlope();
    flatPoly.solver->setup().ground =
        RigidGround<2>(Dictionary::parse("type polyline; points ((-50 " + h.str() + ") (50 " + h.str() + ")); friction 0.3;"));
    runBlock(*flatPlane.solver, poly, 0.1);
    runBlock(*flatPoly.solver, poly, 0.1);
    int touched = 0;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        ASSERT_EQ(flatPlane.solver->state().x[i], flatPoly.solver->state().x[i]) << "position of particle " << i;
        ASSERT_EQ(flatPlane.solver->state().v[i], flatPoly.solver->state().v[i]) << "velocity of particle " << i;
        touched += std::abs(flatPoly.solver->state().x[i].y() - flatY) < 1e-9;
    }
    EXPECT_GT(touched, 0) << "the flat ground never touched the block: the comparison would be empty";
}

TEST(PolylineGround, BadInputIsRefusedWithTheKey)
{
    EXPECT_THROW(RigidGround<2>(Dictionary::parse("type polyline; points ((0 0) (10 1) (5 0));")), InputError);
    EXPECT_THROW(RigidGround<2>(Dictionary::parse("type polyline; points ((0 0));")), InputError);
    EXPECT_THROW(RigidGround<3>(Dictionary::parse("type polyline; points ((0 0) (1 0));")), InputError);
    EXPECT_THROW(RigidGround<2>(Dictionary::parse("type curve; point (0 0); normal (0 1);")), InputError);
}
