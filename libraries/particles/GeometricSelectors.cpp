// The geometric particle selectors of blockParticlesDict (see ParticleSelector.hpp for the syntax).

#include "particles/ParticleSelector.hpp"
#include "particles/Polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace periSlide {

namespace {

/// Faces and planes include the points on them, up to round-off of the coordinates.
double coordinateTolerance(double scale) { return 1e-9 * (1.0 + std::abs(scale)); }

class BoxSelector : public ParticleSelector {
public:
    BoxSelector(const Dictionary& dict, const SelectorContext& c)
        : lo_(readPoint(dict, "min", c.nDim)), hi_(readPoint(dict, "max", c.nDim)), nDim_(c.nDim)
    {
        for (int i = 0; i < nDim_; ++i)
            if (hi_[i] < lo_[i]) throw InputError(dict.valueLocation("max"), "box selector: max is below min");
    }
    bool selects(const Vector3& p) const override
    {
        for (int i = 0; i < nDim_; ++i)
            if (p[i] < lo_[i] - coordinateTolerance(lo_[i]) || p[i] > hi_[i] + coordinateTolerance(hi_[i])) return false;
        return true;
    }

private:
    Vector3 lo_, hi_;
    int nDim_;
};

class HalfSpaceSelector : public ParticleSelector {
public:
    HalfSpaceSelector(const Dictionary& dict, const SelectorContext& c)
        : point_(readPoint(dict, "point", c.nDim)), normal_(readPoint(dict, "normal", c.nDim))
    {
        if (normal_.norm() == 0) throw InputError(dict.valueLocation("normal"), "halfSpace: the normal must not be zero");
        normal_.normalize();
    }
    bool selects(const Vector3& p) const override
    {
        return (p - point_).dot(normal_) >= -coordinateTolerance(point_.norm() + p.norm());
    }

private:
    Vector3 point_, normal_;
};

class NearEdgeSelector : public ParticleSelector {
public:
    NearEdgeSelector(const Dictionary& dict, const SelectorContext& c) : distance_(dict.get<double>("distance", Range::nonNegative().meaning("(m)")))
    {
        if (dict.found("points")) {
            points_ = dict.get<std::vector<Eigen::Vector2d>>("points");
            if (points_.size() < 2) throw InputError(dict.valueLocation("points"), "nearEdge: a polyline needs 2 points or more");
            return;
        }
        const Region& region = c.region(dict.get<std::string>("region"), dict.valueLocation("region"));
        const Polygon* polygon = region.polygon();
        if (!polygon) throw InputError(dict.valueLocation("region"), "nearEdge: region '" + region.name() + "' is not a polygon");
        const auto edge = dict.get<std::size_t>("edge");
        if (edge >= polygon->nEdges())
            throw InputError(dict.valueLocation("edge"), "nearEdge: region '" + region.name() + "' has edges 0 to " +
                                                           std::to_string(polygon->nEdges() - 1));
        points_ = {polygon->vertices()[edge], polygon->vertices()[(edge + 1) % polygon->nEdges()]};
    }
    bool selects(const Vector3& p) const override
    {
        const Eigen::Vector2d q = p.head<2>();
        for (std::size_t i = 0; i + 1 < points_.size(); ++i)
            if (distanceToSegment(q, points_[i], points_[i + 1]) <= distance_ + coordinateTolerance(distance_)) return true;
        return false;
    }

private:
    double distance_;
    std::vector<Eigen::Vector2d> points_;
};

class NearestToPointSelector : public ParticleSelector {
public:
    NearestToPointSelector(const Dictionary& dict, const SelectorContext& c)
        : point_(readPoint(dict, "point", c.nDim)), count_(dict.getOrDefault<std::size_t>("count", 1, Range::atLeast(1)))
    {
        // A count above the cloud's size is reported where the cloud is known (selectAmong).
        if (dict.found("count")) countWhere_ = dict.valueLocation("count");
    }
    std::vector<label> selectAmong(const ParticleCloud& cloud, const std::vector<label>& candidates) const override
    {
        std::vector<label> order = candidates;
        if (count_ > order.size())
            throw InputError(countWhere_, "nearestToPoint: count must be in [1, " + std::to_string(order.size()) + "] (the particles it chooses among), not " +
                                              std::to_string(count_));
        const std::size_t n = count_;
        std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end(), [&](label a, label b) {
            double da = (cloud.positions[a] - point_).squaredNorm(), db = (cloud.positions[b] - point_).squaredNorm();
            return da < db || (da == db && a < b);
        });
        order.resize(n);
        return order;
    }

private:
    Vector3 point_;
    std::size_t count_;
    SourceLocation countWhere_;
};

template <class S> auto factory()
{
    return [](const Dictionary& d, const SelectorContext& c) -> std::unique_ptr<ParticleSelector> { return std::make_unique<S>(d, c); };
}

const bool registered = SelectorRegistry::add("box", "inside a box: min (..); max (..);", factory<BoxSelector>()) &&
                        SelectorRegistry::add("halfSpace", "the side of a line/plane the normal points to: point (..); normal (..);",
                                              factory<HalfSpaceSelector>()) &&
                        SelectorRegistry::add("nearEdge",
                                              "within a distance of a polygon edge: region R; edge i; distance d; "
                                              "(or points ((x y) ...) for a polyline)",
                                              factory<NearEdgeSelector>()) &&
                        SelectorRegistry::add("nearestToPoint", "the N particles nearest a point: point (..); count N;",
                                              factory<NearestToPointSelector>());

} // namespace
} // namespace periSlide
