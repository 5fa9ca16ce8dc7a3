#include "particles/Polygon.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace periSlide {

Polygon::Polygon(std::vector<Eigen::Vector2d> vertices) : vertices_(std::move(vertices))
{
    if (vertices_.size() >= 2 && vertices_.front() == vertices_.back()) vertices_.pop_back(); // closed by repetition
    if (vertices_.size() < 3) throw Error("a polygon needs at least 3 vertices, it has " + std::to_string(vertices_.size()));
}

double Polygon::area() const
{
    double twice = 0;
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
        const auto& a = vertices_[i];
        const auto& b = vertices_[(i + 1) % vertices_.size()];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return std::abs(0.5 * twice);
}

bool Polygon::contains(const Eigen::Vector2d& p) const
{
    // Ray casting to +x; the half-open test (a.y <= p.y < b.y) counts each crossing once.
    bool inside = false;
    const std::size_t n = vertices_.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const auto& a = vertices_[i];
        const auto& b = vertices_[j];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            double xCross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < xCross) inside = !inside;
        }
    }
    return inside;
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    Eigen::Vector2d ab = b - a;
    double len2 = ab.squaredNorm();
    double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
bool segmentsCross(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1, const Eigen::Vector2d& q2)
{
    double d1 = cross(p2 - p1, q1 - p1), d2 = cross(p2 - p1, q2 - p1);
    double d3 = cross(q2 - q1, p1 - q1), d4 = cross(q2 - q1, p2 - q1);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}
} // namespace

bool Polygon::selfIntersects() const
{
    const std::size_t n = vertices_.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue; // neighbours through the closing edge
            if (segmentsCross(vertices_[i], vertices_[(i + 1) % n], vertices_[j], vertices_[(j + 1) % n])) return true;
        }
    return false;
}

Eigen::Vector2d Polygon::lower() const
{
    Eigen::Vector2d lo = vertices_.front();
    for (const auto& v : vertices_) lo = lo.cwiseMin(v);
    return lo;
}

Eigen::Vector2d Polygon::upper() const
{
    Eigen::Vector2d hi = vertices_.front();
    for (const auto& v : vertices_) hi = hi.cwiseMax(v);
    return hi;
}

} // namespace periSlide
