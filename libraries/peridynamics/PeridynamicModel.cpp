#include "peridynamics/PeridynamicModel.hpp"

#include "core/Error.hpp"

namespace periSlide {

template <int Dim>
std::unique_ptr<PeridynamicModel<Dim>> makePeridynamicModel(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                                            const ConstitutiveModel& material)
{
    return PeridynamicModelRegistry<Dim>::create(properties.formulation, properties.formulationWhere, "formulation", cloud,
                                                 properties, material);
}

template <int Dim> std::pair<std::size_t, std::size_t> PeridynamicModel<Dim>::threadParticles(int thread, int nThreads) const
{
    const std::size_t n = nParticles();
    return {n * thread / nThreads, n * (thread + 1) / nThreads};
}

template <int Dim> const std::vector<std::size_t>& PeridynamicModel<Dim>::invertedParticles() const
{
    static const std::vector<std::size_t> none;
    return none;
}

template <int Dim> bool PeridynamicModel<Dim>::rebuildReference(std::size_t, const std::vector<std::uint8_t>&)
{
    throw Error("this peridynamic formulation does not support bond or particle failure (use formulation bondAssociated)");
}

template <int Dim>
void PeridynamicModel<Dim>::recomputeForceStates(const std::vector<Vec>&, BondState<Dim>&, const std::vector<std::size_t>&)
{
    throw Error("this peridynamic formulation does not support bond or particle failure (use formulation bondAssociated)");
}

template class Registry<PeridynamicModel<2>, const ParticleCloud&, const PeridynamicProperties&, const ConstitutiveModel&>;
template class Registry<PeridynamicModel<3>, const ParticleCloud&, const PeridynamicProperties&, const ConstitutiveModel&>;
template class PeridynamicModel<2>;
template class PeridynamicModel<3>;
template std::unique_ptr<PeridynamicModel<2>> makePeridynamicModel<2>(const ParticleCloud&, const PeridynamicProperties&,
                                                                       const ConstitutiveModel&);
template std::unique_ptr<PeridynamicModel<3>> makePeridynamicModel<3>(const ParticleCloud&, const PeridynamicProperties&,
                                                                       const ConstitutiveModel&);


} // namespace periSlide
