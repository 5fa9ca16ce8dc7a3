// Boundary condition `roller`: no velocity along the normal, v . n = 0.
//     leftSide { set leftSide; type roller; normal (1 0 0); }

#include "peridynamics/BoundaryCondition.hpp"

#include <memory>
#include <sstream>

namespace periSlide {

namespace {
template <int Dim> class RollerBoundaryCondition final : public BoundaryCondition<Dim> {
public:
    using Vec = typename BoundaryCondition<Dim>::Vec;
    using Mat = typename BoundaryCondition<Dim>::Mat;
    explicit RollerBoundaryCondition(const Dictionary& d) : n_(d.get<Vec>("normal"))
    {
        if (n_.norm() == 0) throw InputError(d.entry("normal").where, "the roller normal must not be zero");
        n_ = n_.normalized();
    }
    Mat projector() const override { return Mat::Identity() - n_ * n_.transpose(); }
    std::string detail() const override
    {
        std::ostringstream os;
        os << ", normal (" << n_.transpose() << ")";
        return os.str();
    }

private:
    Vec n_;
};

template <int Dim> std::unique_ptr<BoundaryCondition<Dim>> make(const Dictionary& d)
{
    return std::make_unique<RollerBoundaryCondition<Dim>>(d);
}
const bool registered2 = BoundaryConditionRegistry<2>::add("roller", "v . n = 0 (normal n)", make<2>);
const bool registered3 = BoundaryConditionRegistry<3>::add("roller", "v . n = 0 (normal n)", make<3>);
} // namespace

} // namespace periSlide
