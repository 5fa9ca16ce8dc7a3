#include "limitEquilibrium/GroundProfile.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace periSlide {

GroundProfile::GroundProfile(std::vector<Eigen::Vector2d> surface, double baseLevel) : surface_(std::move(surface)), base_(baseLevel)
{
    if (surface_.size() < 2) throw Error("the ground surface needs at least 2 points");
    for (std::size_t i = 1; i < surface_.size(); ++i)
        if (!(surface_[i].x() > surface_[i - 1].x()))
            throw Error("the ground surface points must have strictly increasing x (point " + std::to_string(i) + ")");
    for (const auto& p : surface_)
        if (p.y() < base_) throw Error("the ground surface dips below the firm base");
}

namespace {

using Chain = std::vector<Eigen::Vector2d>;

/// The upper boundary of one simple polygon, x increasing: counter-clockwise, it is the part of the
/// boundary walked from the rightmost to the leftmost vertex (the top one of each where several share
/// the x), the interior below it.
Chain upperChain(std::vector<Eigen::Vector2d> v)
{
    if (v.size() < 3) throw Error("a polygon needs at least 3 vertices");
    double area2 = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const auto& a = v[i];
        const auto& b = v[(i + 1) % v.size()];
        area2 += a.x() * b.y() - b.x() * a.y();
    }
    if (area2 < 0) std::reverse(v.begin(), v.end());
    auto pick = [&](bool right) {
        std::size_t k = 0;
        for (std::size_t i = 1; i < v.size(); ++i) {
            const bool further = right ? v[i].x() > v[k].x() : v[i].x() < v[k].x();
            if (further || (v[i].x() == v[k].x() && v[i].y() > v[k].y())) k = i;
        }
        return k;
    };
    const std::size_t right = pick(true), left = pick(false);
    Chain c;
    for (std::size_t i = right;; i = (i + 1) % v.size()) {
        c.push_back(v[i]);
        if (i == left) break;
    }
    std::reverse(c.begin(), c.end());
    for (std::size_t i = 1; i < c.size(); ++i)
        if (!(c[i].x() > c[i - 1].x())) {
            std::ostringstream os;
            os << "the upper boundary of the polygon is not a function of x at (" << c[i].x() << ' ' << c[i].y()
               << "): an overhang or a vertical step";
            throw Error(os.str());
        }
    return c;
}

/// Height of a chain at x within its range (linear between vertices).
double heightOf(const Chain& c, double x)
{
    auto it = std::upper_bound(c.begin(), c.end(), x, [](double v, const Eigen::Vector2d& p) { return v < p.x(); });
    if (it == c.end()) return c.back().y();
    if (it == c.begin()) return c.front().y();
    const auto& a = *(it - 1);
    const auto& b = *it;
    return a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
}

} // namespace

GroundProfile GroundProfile::ofPolygons(const std::vector<std::vector<Eigen::Vector2d>>& polygons)
{
    if (polygons.empty()) throw Error("no polygon to take the ground from");
    std::vector<Chain> chains;
    double base = polygons.front().front().y(), scale = 0;
    for (const auto& p : polygons) {
        chains.push_back(upperChain(p));
        for (const auto& q : p) {
            base = std::min(base, q.y());
            scale = std::max(scale, q.cwiseAbs().maxCoeff());
        }
    }
    // One polygon: its upper boundary as it is (the vertices as given, bit for bit).
    if (chains.size() == 1) return GroundProfile(chains.front(), base);

    // Several: the envelope max_k y_k(x), linear between the vertices of all chains and the points
    // where two chains cross.
    std::vector<double> xs;
    for (const auto& c : chains)
        for (const auto& q : c) xs.push_back(q.x());
    for (std::size_t a = 0; a < chains.size(); ++a)
        for (std::size_t b = a + 1; b < chains.size(); ++b)
            for (std::size_t i = 1; i < chains[a].size(); ++i)
                for (std::size_t j = 1; j < chains[b].size(); ++j) {
                    const Eigen::Vector2d p = chains[a][i - 1], r = chains[a][i] - p;
                    const Eigen::Vector2d q = chains[b][j - 1], s = chains[b][j] - q;
                    const double d = r.x() * s.y() - r.y() * s.x();
                    if (d == 0) continue;
                    const Eigen::Vector2d qp = q - p;
                    const double t = (qp.x() * s.y() - qp.y() * s.x()) / d, u = (qp.x() * r.y() - qp.y() * r.x()) / d;
                    if (t > 0 && t < 1 && u > 0 && u < 1) xs.push_back(p.x() + t * r.x());
                }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    const double tol = 1e-9 * std::max(1.0, scale);
    Chain surface;
    for (double x : xs) {
        // The envelope from the left and from the right of x: they differ at a vertical step.
        bool fromLeft = false, fromRight = false;
        double left = 0, right = 0;
        for (const auto& c : chains) {
            const double y = heightOf(c, x);
            if (x > c.front().x() && x <= c.back().x()) left = fromLeft ? std::max(left, y) : y, fromLeft = true;
            if (x >= c.front().x() && x < c.back().x()) right = fromRight ? std::max(right, y) : y, fromRight = true;
        }
        if (!fromLeft && !fromRight) continue;
        if (fromLeft && fromRight && std::abs(left - right) > tol) {
            std::ostringstream os;
            os << "the upper boundary of the regions has a vertical step at x = " << x << " (from y = " << left << " to " << right << ")";
            throw Error(os.str());
        }
        const bool last = x == xs.back();
        if (!fromRight && !last) {
            std::ostringstream os;
            os << "the regions leave a gap in x after x = " << x;
            throw Error(os.str());
        }
        surface.emplace_back(x, fromRight ? right : left);
    }
    return GroundProfile(surface, base);
}

double GroundProfile::surfaceHeight(double x) const
{
    if (x <= surface_.front().x()) return surface_.front().y();
    if (x >= surface_.back().x()) return surface_.back().y();
    auto it = std::upper_bound(surface_.begin(), surface_.end(), x, [](double v, const Eigen::Vector2d& p) { return v < p.x(); });
    const auto& b = *it;
    const auto& a = *(it - 1);
    return a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
}

double GroundProfile::yMax() const
{
    double y = surface_.front().y();
    for (const auto& p : surface_) y = std::max(y, p.y());
    return y;
}

int GroundProfile::downhillDirection() const { return surface_.front().y() >= surface_.back().y() ? 1 : -1; }

} // namespace periSlide
