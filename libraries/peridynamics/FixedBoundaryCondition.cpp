// Boundary condition `fixed`: v = 0.
//     base { set base; type fixed; }

#include "peridynamics/BoundaryCondition.hpp"

#include <memory>

namespace periSlide {

namespace {
template <int Dim> class FixedBoundaryCondition final : public BoundaryCondition<Dim> {
public:
    typename BoundaryCondition<Dim>::Mat projector() const override { return BoundaryCondition<Dim>::Mat::Zero(); }
};

template <int Dim> std::unique_ptr<BoundaryCondition<Dim>> make(const Dictionary&)
{
    return std::make_unique<FixedBoundaryCondition<Dim>>();
}
const bool registered2 = BoundaryConditionRegistry<2>::add("fixed", "v = 0", make<2>);
const bool registered3 = BoundaryConditionRegistry<3>::add("fixed", "v = 0", make<3>);
} // namespace

} // namespace periSlide
