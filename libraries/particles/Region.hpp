#pragma once
// A region of the body to fill with particles: chosen by `type` in system/blockParticlesDict
// (polygon and box in 2D; extrudedPolygon and box in 3D). New shapes register in their own file.

#include "core/Dictionary.hpp"
#include "core/Field.hpp"
#include "core/Registry.hpp"

#include <memory>
#include <string>
#include <vector>

namespace periSlide {

class Polygon;

/// A flat face of a region normal to a lattice axis (x, y or z): a face that the lattice cells'
/// faces can meet exactly, when the spacing fits (blockParticles reports the ones they miss).
struct AxisAlignedFace {
    int axis = 0;           // 0 x, 1 y, 2 z
    double coordinate = 0;  // the face lies at x[axis] = coordinate
    std::string name;       // for messages: "edge 2", "max y"
};

class Region {
public:
    virtual ~Region() = default;
    virtual int nDim() const = 0;
    virtual bool contains(const Vector3& p) const = 0;
    /// Area in 2D, volume in 3D.
    virtual double measure() const = 0;
    virtual Vector3 lower() const = 0;
    virtual Vector3 upper() const = 0;
    /// The 2D polygon the region is built from, if any (for edge-based selectors).
    virtual const Polygon* polygon() const { return nullptr; }
    /// The region's faces normal to a lattice axis.
    virtual std::vector<AxisAlignedFace> axisAlignedFaces() const = 0;

    const std::string& name() const { return name_; }
    const std::string& material() const { return material_; }

    /// Build the region described by `dict` (its `type` picks the shape).
    static std::unique_ptr<Region> create(const std::string& name, const Dictionary& dict);

protected:
    std::string name_;
    std::string material_;
};

using RegionRegistry = Registry<Region, const Dictionary&>;

} // namespace periSlide
