#include "limitEquilibrium/BishopSimplified.hpp"

#include <algorithm>
#include <cmath>

namespace periSlide {

namespace {

/// Height of the circle's lower arc at x (the slip surface), or NaN outside the circle.
double arcHeight(const SlipCircle& c, double x)
{
    const double dx = x - c.centre.x();
    const double r2 = c.radius * c.radius - dx * dx;
    return r2 < 0 ? std::nan("") : c.centre.y() - std::sqrt(r2);
}

/// Depth of soil above the slip surface at x (negative where the arc is above the ground).
double depthAt(const GroundProfile& g, const SlipCircle& c, double x)
{
    const double y = arcHeight(c, x);
    return std::isnan(y) ? -1.0 : g.surfaceHeight(x) - y;
}

double bisect(const GroundProfile& g, const SlipCircle& c, double inside, double outside)
{
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (inside + outside);
        (depthAt(g, c, mid) > 0 ? inside : outside) = mid;
    }
    return 0.5 * (inside + outside);
}

} // namespace

std::optional<BishopResult> bishopFactorOfSafety(const GroundProfile& ground, const SlipCircle& circle, const SoilStrength& soil,
                                                 int nSlices)
{
    // The lowest point of the arc may not cut the firm base.
    if (circle.centre.y() - circle.radius < ground.baseLevel() - 1e-9) return std::nullopt;
    const double lo = std::max(ground.xMin(), circle.centre.x() - circle.radius);
    const double hi = std::min(ground.xMax(), circle.centre.x() + circle.radius);
    if (!(hi > lo)) return std::nullopt;

    // Find the widest interval where the arc is below the surface by sampling, then bisection.
    const int samples = 400;
    double bestStart = 0, bestEnd = 0, start = 0;
    bool in = false;
    for (int k = 0; k <= samples; ++k) {
        const double x = lo + (hi - lo) * k / samples;
        const bool below = depthAt(ground, circle, x) > 0;
        if (below && !in) {
            start = x;
            in = true;
        }
        if ((!below || k == samples) && in) {
            const double end = x;
            if (end - start > bestEnd - bestStart) {
                bestStart = start;
                bestEnd = end;
            }
            in = false;
            if (below && k == samples) {
                // The mass reaches the end of the profile: the circle leaves through a side.
                if (std::abs(hi - ground.xMax()) < 1e-12 && depthAt(ground, circle, ground.xMax()) > 0) return std::nullopt;
            }
        }
    }
    if (!(bestEnd > bestStart)) return std::nullopt;
    const double step = (hi - lo) / samples;
    if (depthAt(ground, circle, lo) > 0 && bestStart == lo) return std::nullopt; // leaves through the left side
    const double x0 = bestStart > lo ? bisect(ground, circle, bestStart, bestStart - step) : bestStart;
    const double x1 = bestEnd < hi ? bisect(ground, circle, bestEnd - (depthAt(ground, circle, bestEnd) > 0 ? 0 : step), bestEnd) : bestEnd;
    if (!(x1 > x0)) return std::nullopt;

    const int dir = ground.downhillDirection();
    const double tanPhi = std::tan(soil.frictionAngle);
    const double b = (x1 - x0) / nSlices;
    std::vector<double> W(nSlices), sinA(nSlices), cosA(nSlices);
    double driving = 0, area = 0;
    for (int i = 0; i < nSlices; ++i) {
        const double x = x0 + (i + 0.5) * b;
        const double h = std::max(0.0, depthAt(ground, circle, x));
        W[i] = soil.unitWeight * b * h;
        area += b * h;
        // Base inclination: positive where the base descends in the downhill direction.
        sinA[i] = dir * (circle.centre.x() - x) / circle.radius;
        cosA[i] = std::sqrt(std::max(0.0, 1.0 - sinA[i] * sinA[i]));
        driving += W[i] * sinA[i];
    }
    if (!(driving > 0)) return std::nullopt; // the mass would not move downhill

    BishopResult r;
    r.entryX = x0;
    r.exitX = x1;
    r.slidingArea = area;
    double F = 1.0;
    for (r.iterations = 1; r.iterations <= 200; ++r.iterations) {
        double resisting = 0;
        r.minimumM = 1e300;
        for (int i = 0; i < nSlices; ++i) {
            const double m = cosA[i] + sinA[i] * tanPhi / F;
            r.minimumM = std::min(r.minimumM, m);
            if (m <= 0) return std::nullopt;
            resisting += (soil.cohesion * b + W[i] * tanPhi) / m;
        }
        const double next = resisting / driving;
        if (std::abs(next - F) < 1e-10 * F) {
            F = next;
            break;
        }
        F = next;
    }
    r.factorOfSafety = F;
    return r;
}

std::optional<CriticalCircle> findCriticalCircle(const GroundProfile& ground, const SoilStrength& soil, const CircleSearch& s)
{
    std::optional<CriticalCircle> best;
    std::size_t tried = 0;
    auto consider = [&](const SlipCircle& c) {
        ++tried;
        auto r = bishopFactorOfSafety(ground, c, soil, s.nSlices);
        if (!r) return;
        // Reject slivers: the mass must be at least minimumDepth deep somewhere.
        const double xm = 0.5 * (r->entryX + r->exitX);
        if (ground.surfaceHeight(xm) - arcHeight(c, xm) < s.minimumDepth && r->slidingArea < s.minimumDepth * (r->exitX - r->entryX))
            return;
        if (!best || r->factorOfSafety < best->result.factorOfSafety) best = CriticalCircle{c, *r, 0};
    };
    auto radiiFor = [&](const Eigen::Vector2d& centre, int n, double rMin, double rMax) {
        for (int k = 0; k < n; ++k) consider({centre, rMin + (rMax - rMin) * (k + 0.5) / n});
    };
    const double yMax = ground.yMax();
    for (int i = 0; i < s.nx; ++i)
        for (int j = 0; j < s.ny; ++j) {
            Eigen::Vector2d c(s.centreMin.x() + (s.centreMax.x() - s.centreMin.x()) * (s.nx > 1 ? double(i) / (s.nx - 1) : 0.5),
                              s.centreMin.y() + (s.centreMax.y() - s.centreMin.y()) * (s.ny > 1 ? double(j) / (s.ny - 1) : 0.5));
            // From the radius that reaches the highest ground point to tangent to the firm base.
            const double rMax = c.y() - ground.baseLevel();
            const double rMin = std::max(0.0, c.y() - yMax);
            if (rMax > rMin) radiiFor(c, s.nRadii, rMin, rMax);
        }
    if (!best) return best;
    // Local refinement: shrink a box around the best centre and radius, several times.
    double hx = (s.centreMax.x() - s.centreMin.x()) / std::max(1, s.nx - 1);
    double hy = (s.centreMax.y() - s.centreMin.y()) / std::max(1, s.ny - 1);
    double hr = best->circle.radius / s.nRadii;
    for (int level = 0; level < 8; ++level) {
        const SlipCircle centreOfSearch = best->circle;
        for (int i = -2; i <= 2; ++i)
            for (int j = -2; j <= 2; ++j)
                for (int k = -2; k <= 2; ++k)
                    consider({centreOfSearch.centre + Eigen::Vector2d(i * hx / 2, j * hy / 2), centreOfSearch.radius + k * hr / 2});
        hx /= 2;
        hy /= 2;
        hr /= 2;
    }
    best->circlesTried = tried;
    return best;
}

} // namespace periSlide
