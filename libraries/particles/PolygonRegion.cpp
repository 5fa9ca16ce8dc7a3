// `type polygon; vertices ((x0 y0) (x1 y1) ...);`: a closed 2D polygon.
// `type extrudedPolygon; vertices (...); thickness t;` (or `z (z0 z1);`): the same, extruded along z (3D).

#include "particles/Polygon.hpp"
#include "particles/Region.hpp"

namespace periSlide {

namespace {

Polygon readPolygon(const Dictionary& dict)
{
    auto vertices = dict.get<std::vector<Eigen::Vector2d>>("vertices");
    try {
        Polygon p(vertices);
        if (p.selfIntersects()) throw Error("the polygon's edges cross each other; give the vertices in order around it");
        if (p.area() <= 0) throw Error("the polygon has zero area");
        return p;
    } catch (const InputError&) {
        throw;
    } catch (const Error& e) {
        throw InputError(dict.valueLocation("vertices"), std::string("keyword 'vertices': ") + e.what());
    }
}

/// The polygon's edges parallel to x or y.
std::vector<AxisAlignedFace> axisAlignedEdges(const Polygon& polygon)
{
    std::vector<AxisAlignedFace> faces;
    const auto& v = polygon.vertices();
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Eigen::Vector2d& a = v[i];
        const Eigen::Vector2d& b = v[(i + 1) % v.size()];
        const std::string name = "edge " + std::to_string(i);
        if (a.y() == b.y()) faces.push_back({1, a.y(), name});
        else if (a.x() == b.x()) faces.push_back({0, a.x(), name});
    }
    return faces;
}

class PolygonRegion : public Region {
public:
    explicit PolygonRegion(const Dictionary& dict) : polygon_(readPolygon(dict)) {}
    int nDim() const override { return 2; }
    bool contains(const Vector3& p) const override { return polygon_.contains(p.head<2>()); }
    double measure() const override { return polygon_.area(); }
    Vector3 lower() const override { return {polygon_.lower().x(), polygon_.lower().y(), 0.0}; }
    Vector3 upper() const override { return {polygon_.upper().x(), polygon_.upper().y(), 0.0}; }
    const Polygon* polygon() const override { return &polygon_; }
    std::vector<AxisAlignedFace> axisAlignedFaces() const override { return axisAlignedEdges(polygon_); }

private:
    Polygon polygon_;
};

class ExtrudedPolygonRegion : public Region {
public:
    explicit ExtrudedPolygonRegion(const Dictionary& dict) : polygon_(readPolygon(dict))
    {
        if (dict.found("z")) {
            auto z = dict.get<Eigen::Vector2d>("z");
            z0_ = z[0];
            z1_ = z[1];
        } else {
            z0_ = 0;
            z1_ = dict.get<double>("thickness", Range::positive().meaning("(m)"));
        }
        if (!(z1_ > z0_)) throw InputError(dict.where(), "an extruded polygon needs a positive thickness (z1 > z0)");
    }
    int nDim() const override { return 3; }
    bool contains(const Vector3& p) const override { return p.z() >= z0_ && p.z() <= z1_ && polygon_.contains(p.head<2>()); }
    double measure() const override { return polygon_.area() * (z1_ - z0_); }
    Vector3 lower() const override { return {polygon_.lower().x(), polygon_.lower().y(), z0_}; }
    Vector3 upper() const override { return {polygon_.upper().x(), polygon_.upper().y(), z1_}; }
    const Polygon* polygon() const override { return &polygon_; }
    std::vector<AxisAlignedFace> axisAlignedFaces() const override
    {
        std::vector<AxisAlignedFace> faces = axisAlignedEdges(polygon_);
        faces.push_back({2, z0_, "z0"});
        faces.push_back({2, z1_, "z1"});
        return faces;
    }

private:
    Polygon polygon_;
    double z0_ = 0, z1_ = 0;
};

const bool registeredPolygon = RegionRegistry::add("polygon", "a closed 2D polygon: vertices ((x y) ...)", [](const Dictionary& d) {
    return std::make_unique<PolygonRegion>(d);
});
const bool registeredExtruded = RegionRegistry::add(
    "extrudedPolygon", "a 2D polygon extruded along z (3D): vertices ((x y) ...); thickness t; or z (z0 z1);",
    [](const Dictionary& d) { return std::make_unique<ExtrudedPolygonRegion>(d); });

} // namespace
} // namespace periSlide
