#include "peridynamics/CorrespondenceModelBase.hpp"

namespace periSlide {

template <int Dim>
CorrespondenceModelBase<Dim>::CorrespondenceModelBase(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                                      const ConstitutiveModel& material, const std::string& model)
    : material_(material), stressUpdate_(&material), properties_(properties)
{
    auto reference = ReferenceBonds<Dim>::build(cloud, properties, model);
    X_ = std::move(reference.X);
    volume_ = std::move(reference.volume);
    families_ = std::move(reference.families);
    bondVolume_ = std::move(reference.bondVolume);
    influence_ = std::move(reference.influence);
    maxFamily_ = families_.maxFamilySize();
}

template <int Dim> BondState<Dim> CorrespondenceModelBase<Dim>::initialState() const
{
    BondState<Dim> s;
    resetState(s);
    return s;
}

template <int Dim> void CorrespondenceModelBase<Dim>::resetState(BondState<Dim>& s) const
{
    const std::size_t nb = nBonds();
    s.nInternal = material_.nInternalVariables();
    s.nBonds = nb;
    s.stride = nb + bondRowPadding; // room for a whole batch of lanes past the last bond
    s.stress.assign(6 * s.stride, 0.0);
    s.internal.assign(static_cast<std::size_t>(s.nInternal) * s.stride, 0.0);
    // (The padding past the last bond too, defensively: no batch reads it, but every value there
    // is then a valid state.)
    for (std::size_t b = 0; b < s.stride; ++b) material_.initialiseInternalVariables(s.internalVariables(b));
    s.F.assign(Dim * Dim * s.stride, 0.0);
    for (std::size_t b = 0; b < s.stride; ++b) s.setDeformationGradient(b, Mat::Identity());
    s.intact.assign(nb, 1);
}

template <int Dim> std::vector<double> CorrespondenceModelBase<Dim>::damage(const BondState<Dim>& state) const
{
    std::vector<double> out(nParticles(), 0.0);
    for (std::size_t A = 0; A < nParticles(); ++A) {
        const int n = families_.familySize(A);
        if (n == 0) continue;
        int intact = 0;
        for (std::int64_t b = families_.offsets[A]; b < families_.offsets[A + 1]; ++b) intact += state.intact[b];
        out[A] = 1.0 - static_cast<double>(intact) / n;
    }
    return out;
}

template <int Dim> void CorrespondenceModelBase<Dim>::gatherForces(std::vector<Vec>& f) const
{
    const std::int64_t n = static_cast<std::int64_t>(nParticles());
    if (f.size() != static_cast<std::size_t>(n)) f.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallelThreshold)
    for (std::int64_t A = 0; A < n; ++A) f[A] = this->forceDensity(A);
}

template <int Dim>
std::vector<SymmTensor> CorrespondenceModelBase<Dim>::meanIntactBondStress(const BondState<Dim>& state) const
{
    std::vector<SymmTensor> out(nParticles());
    for (std::size_t A = 0; A < nParticles(); ++A) {
        int count = 0;
        for (std::int64_t b = families_.offsets[A]; b < families_.offsets[A + 1]; ++b) {
            if (!state.intact[b]) continue;
            for (int c = 0; c < 6; ++c) out[A].component[c] += state.stress[c * state.stride + b];
            ++count;
        }
        if (count > 0)
            for (auto& c : out[A].component) c /= count;
    }
    return out;
}

template <int Dim> std::vector<ModelArray> CorrespondenceModelBase<Dim>::referenceArrays() const
{
    auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    return {{"reference positions", bytes(X_)},        {"volumes", bytes(volume_)},
            {"family offsets", bytes(families_.offsets)}, {"family neighbours", bytes(families_.neighbours)},
            {"reverse bonds", bytes(families_.reverse)},  {"bond volumes", bytes(bondVolume_)},
            {"influence", bytes(influence_)}};
}

template class CorrespondenceModelBase<2>;
template class CorrespondenceModelBase<3>;

} // namespace periSlide
