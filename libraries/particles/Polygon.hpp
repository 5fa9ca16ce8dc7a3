#pragma once
// A closed 2D polygon: vertices in order (either orientation), edge i from vertex i to i+1.

#include <Eigen/Core>

#include <vector>

namespace periSlide {

class Polygon {
public:
    explicit Polygon(std::vector<Eigen::Vector2d> vertices);

    const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
    std::size_t nEdges() const { return vertices_.size(); }
    /// Area by the shoelace formula (positive whatever the orientation).
    double area() const;
    /// Inside by the even-odd rule (ray casting with half-open crossings). A point exactly on an
    /// edge may fall on either side; the lattices put points half a spacing off the edges.
    bool contains(const Eigen::Vector2d& p) const;
    /// Shortest distance from p to edge i (a segment).
    /// True if two edges that are not neighbours cross (the polygon is not simple).
    bool selfIntersects() const;
    Eigen::Vector2d lower() const;
    Eigen::Vector2d upper() const;

private:
    std::vector<Eigen::Vector2d> vertices_;
};

/// Distance from p to the segment a-b.
double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

} // namespace periSlide
