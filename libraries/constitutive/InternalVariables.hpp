#pragma once
// A bond's internal variables as a constitutive model sees them, wherever the solver keeps them.

#include <cstddef>

namespace periSlide {

/// One bond's internal variables: variable k at first[k * stride]. The solver keeps them variable by
/// variable (stride: its bond count, padded), so that the variables of consecutive bonds load and
/// store as vectors in the stress update; a lone bond's values lie one after the other (stride 1:
/// a plain array converts).
class InternalVariables {
public:
    InternalVariables(double* first, std::size_t stride = 1) : first_(first), stride_(stride) {}
    double& operator[](int k) const { return first_[static_cast<std::size_t>(k) * stride_]; }

private:
    double* first_;
    std::size_t stride_;
};

} // namespace periSlide
