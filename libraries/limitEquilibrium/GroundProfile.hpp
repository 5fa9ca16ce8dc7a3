#pragma once
// The ground of a 2D slope for limit-equilibrium analysis: the surface y_s(x) as a polyline with
// x increasing, and the level of a firm base that slip circles may not cut (the fixed base of the
// peridynamic model). Soil lies between the base and the surface.

#include <Eigen/Core>

#include <vector>

namespace periSlide {

class GroundProfile {
public:
    /// `surface`: (x, y) points with x strictly increasing; `baseLevel`: the firm base y.
    GroundProfile(std::vector<Eigen::Vector2d> surface, double baseLevel);

    /// The ground of a body made of closed polygons (vertices in order, either orientation; the
    /// regions of blockParticlesDict): the surface is the upper boundary of their union, from the
    /// leftmost to the rightmost point, its vertices those of the polygons (and where two upper
    /// boundaries cross); the base is the lowest vertex. Throws Error where the upper boundary is not
    /// a function of x (an overhang, a vertical step between two polygons) or the polygons leave a gap.
    static GroundProfile ofPolygons(const std::vector<std::vector<Eigen::Vector2d>>& polygons);

    /// Surface height at x (linear between points; x must lie within the profile).
    double surfaceHeight(double x) const;
    double xMin() const { return surface_.front().x(); }
    double xMax() const { return surface_.back().x(); }
    double baseLevel() const { return base_; }
    double yMax() const;
    /// +1 if the slope descends towards +x (crest on the left), -1 otherwise.
    int downhillDirection() const;
    const std::vector<Eigen::Vector2d>& surface() const { return surface_; }

private:
    std::vector<Eigen::Vector2d> surface_;
    double base_;
};

} // namespace periSlide
