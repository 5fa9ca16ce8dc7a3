#include "peridynamics/RigidGround.hpp"

#include <sstream>

namespace periSlide {

template <int Dim>
RigidGround<Dim>::RigidGround(const Vec& point, const Vec& normal, double friction)
    : point_(point), normal_(normal.normalized()), friction_(friction)
{
    if (normal.norm() == 0 || friction < 0) throw Error("rigidGround: need a non-zero normal and friction >= 0");
}

template <int Dim>
RigidGround<Dim>::RigidGround(const std::vector<Eigen::Vector2d>& vertices, double friction) : friction_(friction)
{
    if (friction < 0) throw Error("rigidGround: need friction >= 0");
    setPolyline(vertices);
}

template <int Dim> void RigidGround<Dim>::setPolyline(const std::vector<Eigen::Vector2d>& vertices)
{
    if constexpr (Dim != 2) {
        (void)vertices;
        throw Error("rigidGround: a polyline ground is for 2D cases only");
    } else {
        if (vertices.size() < 2) throw Error("rigidGround: a polyline needs at least two points");
        for (std::size_t k = 0; k + 1 < vertices.size(); ++k)
            if (!(vertices[k + 1].x() > vertices[k].x()))
                throw Error("rigidGround: the polyline's points must have strictly increasing x (point " +
                            std::to_string(k + 1) + " does not)");
        vertices_.assign(vertices.begin(), vertices.end());
        for (const auto& p : vertices) vertexX_.push_back(p.x());
        for (std::size_t k = 0; k + 1 < vertices.size(); ++k) {
            const Vec along = vertices[k + 1] - vertices[k];
            // Rotated +90 degrees: with x increasing along the segment this normal points up, to the
            // soil. Normalised as the plane form normalises its `normal`, so a one-segment polyline
            // and the plane through it give the same bits.
            segmentPoints_.push_back(vertices[k]);
            segmentNormals_.push_back(Vec(-along.y(), along.x()).normalized());
        }
    }
}

template <int Dim> RigidGround<Dim>::RigidGround(const Dictionary& d)
{
    const std::string type = d.getWordOrDefault("type", "plane", {"plane", "polyline"});
    friction_ = d.getOrDefault<double>("friction", 0.0, Range::nonNegative().meaning("(the Coulomb friction coefficient)"));
    if (type == "polyline") {
        if (Dim != 2)
            throw InputError(d.entry("type").where, "rigidGround: a polyline ground is for 2D cases only (use type plane)");
        const auto points = d.get<std::vector<Eigen::Vector2d>>("points");
        try {
            setPolyline(points);
        } catch (const InputError&) {
            throw;
        } catch (const Error& e) {
            throw InputError(d.entry("points").where, std::string(e.what()) + "; expected points ((x0 y0) (x1 y1) ...)");
        }
        return;
    }
    point_ = d.get<Vec>("point");
    const Vec n = d.get<Vec>("normal");
    if (n.norm() == 0) throw InputError(d.entry("normal").where, "the ground normal must not be zero");
    normal_ = n.normalized();
}

template <int Dim> std::string RigidGround<Dim>::describe() const
{
    std::ostringstream s;
    if (isPolyline()) {
        s << "rigid polyline ground through";
        for (const auto& p : vertices_) s << " (" << p.transpose() << ")";
    } else {
        s << "rigid ground through (" << point_.transpose() << ") with normal (" << normal_.transpose() << ")";
    }
    s << ", Coulomb friction " << friction_;
    return s.str();
}

template class RigidGround<2>;
template class RigidGround<3>;

} // namespace periSlide
