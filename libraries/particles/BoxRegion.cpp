// `type box; min (x0 y0 [z0]); max (x1 y1 [z1]);`: a rectangle (2 components) or a box (3).

#include "particles/Region.hpp"

namespace periSlide {

namespace {

class BoxRegion : public Region {
public:
    explicit BoxRegion(const Dictionary& dict)
    {
        auto lo = dict.get<std::vector<double>>("min");
        auto hi = dict.get<std::vector<double>>("max");
        if (lo.size() != hi.size() || (lo.size() != 2 && lo.size() != 3))
            throw InputError(dict.valueLocation("min"), "box: min and max need 2 (2D) or 3 (3D) components each");
        nDim_ = static_cast<int>(lo.size());
        lo_.setZero();
        hi_.setZero();
        for (int i = 0; i < nDim_; ++i) {
            lo_[i] = lo[i];
            hi_[i] = hi[i];
            if (!(hi_[i] > lo_[i])) throw InputError(dict.valueLocation("max"), "box: max must exceed min in every direction");
        }
    }
    int nDim() const override { return nDim_; }
    bool contains(const Vector3& p) const override
    {
        for (int i = 0; i < nDim_; ++i)
            if (p[i] < lo_[i] || p[i] > hi_[i]) return false;
        return true;
    }
    double measure() const override
    {
        double m = 1;
        for (int i = 0; i < nDim_; ++i) m *= hi_[i] - lo_[i];
        return m;
    }
    Vector3 lower() const override { return lo_; }
    Vector3 upper() const override { return hi_; }
    std::vector<AxisAlignedFace> axisAlignedFaces() const override
    {
        std::vector<AxisAlignedFace> faces;
        for (int i = 0; i < nDim_; ++i) {
            const std::string axis(1, "xyz"[i]);
            faces.push_back({i, lo_[i], "min " + axis});
            faces.push_back({i, hi_[i], "max " + axis});
        }
        return faces;
    }

private:
    int nDim_ = 2;
    Vector3 lo_, hi_;
};

const bool registered = RegionRegistry::add("box", "a rectangle or box: min (x y [z]); max (x y [z]);",
                                            [](const Dictionary& d) { return std::make_unique<BoxRegion>(d); });

} // namespace
} // namespace periSlide
