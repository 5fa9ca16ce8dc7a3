// Boundary condition `velocity`: a prescribed velocity, v = value.
//     piston { set top; type velocity; value (0 -0.1 0); }

#include "peridynamics/BoundaryCondition.hpp"

#include <memory>
#include <sstream>

namespace periSlide {

namespace {
template <int Dim> class VelocityBoundaryCondition final : public BoundaryCondition<Dim> {
public:
    using Vec = typename BoundaryCondition<Dim>::Vec;
    using Mat = typename BoundaryCondition<Dim>::Mat;
    explicit VelocityBoundaryCondition(const Dictionary& d) : value_(d.get<Vec>("value")) {}
    Mat projector() const override { return Mat::Zero(); }
    Vec prescribedVelocity() const override { return value_; }
    std::string detail() const override
    {
        std::ostringstream os;
        os << ", velocity (" << value_.transpose() << ") m/s";
        return os.str();
    }

private:
    Vec value_;
};

template <int Dim> std::unique_ptr<BoundaryCondition<Dim>> make(const Dictionary& d)
{
    return std::make_unique<VelocityBoundaryCondition<Dim>>(d);
}
const bool registered2 = BoundaryConditionRegistry<2>::add("velocity", "v = value (m/s)", make<2>);
const bool registered3 = BoundaryConditionRegistry<3>::add("velocity", "v = value (m/s)", make<3>);
} // namespace

} // namespace periSlide
