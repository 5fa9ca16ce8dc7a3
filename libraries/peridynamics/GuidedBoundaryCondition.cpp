// Boundary condition `guided`: motion along one direction only, v <- (v . e) e (a particle on a
// rail; in 2D the same as a roller of normal perpendicular to e, in 3D it also stops the third
// component, which two rollers would need).
//     shaft { set shaft; type guided; direction (0 0 1); }

#include "peridynamics/BoundaryCondition.hpp"

#include <memory>
#include <sstream>

namespace periSlide {

namespace {
template <int Dim> class GuidedBoundaryCondition final : public BoundaryCondition<Dim> {
public:
    using Vec = typename BoundaryCondition<Dim>::Vec;
    using Mat = typename BoundaryCondition<Dim>::Mat;
    explicit GuidedBoundaryCondition(const Dictionary& d) : e_(d.get<Vec>("direction"))
    {
        if (e_.norm() == 0) throw InputError(d.entry("direction").where, "the guided direction must not be zero");
        e_ = e_.normalized();
    }
    Mat projector() const override { return e_ * e_.transpose(); }
    std::string detail() const override
    {
        std::ostringstream os;
        os << ", direction (" << e_.transpose() << ")";
        return os.str();
    }

private:
    Vec e_;
};

template <int Dim> std::unique_ptr<BoundaryCondition<Dim>> make(const Dictionary& d)
{
    return std::make_unique<GuidedBoundaryCondition<Dim>>(d);
}
const bool registered2 = BoundaryConditionRegistry<2>::add("guided", "v along direction e only: v <- (v . e) e", make<2>);
const bool registered3 = BoundaryConditionRegistry<3>::add("guided", "v along direction e only: v <- (v . e) e", make<3>);
} // namespace

} // namespace periSlide
