#include "peridynamics/ClassicCorrespondenceModel.hpp"

#include "constitutive/HughesWinget.hpp"
#include "core/Error.hpp"
#include "peridynamics/BondAssociatedModel.hpp"
#include "peridynamics/InfluenceFunction.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace periSlide {

template <int Dim>
ClassicCorrespondenceModel<Dim>::ClassicCorrespondenceModel(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                                            const ConstitutiveModel& material)
    : CorrespondenceModelBase<Dim>(cloud, properties, material, "ClassicCorrespondenceModel")
{
    const std::size_t nb = families_.nBonds();
    const InfluenceFunction omega = InfluenceFunction::byName(properties.influenceFunction, properties.horizon);
    share_.resize(nb);
    for (std::size_t A = 0; A < families_.nParticles(); ++A)
        for (std::int64_t b = families_.offsets[A]; b < families_.offsets[A + 1]; ++b) share_[b] = 1.0 / families_.familySize(A);
    try {
        gradient_.emplace(families_, X_, bondVolume_, omega, std::vector<std::uint8_t>(nb, 1), true);
    } catch (const Error& e) {
        throw Error(std::string(e.what()) + ": too few neighbours within the horizon " + formatNumber(properties.horizon) +
                    " m; use a larger horizonFactor, or check constant/particles");
    }
    const double pi = std::numbers::pi, delta = properties.horizon;
    micromodulus_ = Dim == 3 ? 18 * material.bulkModulus() / (pi * std::pow(delta, 4))
                             : 12 * (material.bulkModulus() + material.shearModulus() / 3) / (pi * std::pow(delta, 3));
    stabilisation_ = CorrespondenceStabilisationRegistry<Dim>::New(properties.stabilisation, properties.stabilisationCoefficient);
    t_.assign(nb, Vec::Zero());
}

template <int Dim>
FamilyView<Dim> ClassicCorrespondenceModel<Dim>::familyView(std::size_t A, const std::vector<Vec>& x, const Mat& F,
                                                            std::vector<Vec>& xi, std::vector<Vec>& Y) const
{
    const std::int64_t o = families_.offsets[A];
    FamilyView<Dim> v;
    v.n = families_.familySize(A);
    for (int k = 0; k < v.n; ++k) {
        const std::int32_t B = families_.neighbours[o + k];
        xi[k] = X_[B] - X_[A];
        Y[k] = x[B] - x[A];
    }
    v.xi = xi.data();
    v.Y = Y.data();
    v.omega = influence_.data() + o;
    v.weightedVolume = gradient_->weightedVolumes().data() + o;
    v.F = F;
    v.micromodulus = micromodulus_;
    v.horizon = properties_.horizon;
    return v;
}

template <int Dim>
void ClassicCorrespondenceModel<Dim>::runKernel(const std::vector<Vec>& x, BondState<Dim>& state, bool update)
{
    scratch_.prepare();
    const std::int64_t n = static_cast<std::int64_t>(nParticles());
    const int nq = state.nInternal;
    const auto& Kinv = gradient_->shapeTensorInverses();
    bool inverted = false;
#pragma omp parallel reduction(|| : inverted) if (n >= parallelThreshold)
    {
        std::vector<Vec>& scratch = scratch_.mine(2 * static_cast<std::size_t>(std::max(maxFamily_, 1)));
#pragma omp for schedule(dynamic, 64)
        for (std::int64_t A = 0; A < n; ++A) {
            const std::int64_t o = families_.offsets[A], end = families_.offsets[A + 1];
            const Mat F = gradient_->compute(A, x); // eq. 5-6
            Eigen::Matrix3d sigma = state.stressTensor(o);
            const InternalVariables q = state.internalVariables(o);
            if (update) {
                hughesWingetUpdate<Dim>(state.deformationGradient(o), F, *stressUpdate_, sigma, q); // eq. 37-46
                state.setStress(o, sigma);
                sigma = state.stressTensor(o);
            }
            // Every bond of A carries A's state (restart, output and per-particle fields read bonds).
            for (std::int64_t b = o; b < end; ++b) {
                state.setDeformationGradient(b, F);
                if (!update || b == o) continue;
                for (int k = 0; k < 6; ++k) state.stress[k * state.stride + b] = state.stress[k * state.stride + o];
                for (int k = 0; k < nq; ++k) state.internalVariables(b)[k] = q[k];
            }
            if (!(F.determinant() > 0)) inverted = true;
            Mat cof;
            if constexpr (Dim == 2) cof << F(1, 1), -F(1, 0), -F(0, 1), F(0, 0);
            else cof = F.determinant() * F.inverse().transpose();
            const Mat PKinv = sigma.template topLeftCorner<Dim, Dim>() * cof * Kinv[A]; // P = J sigma F^-T
            for (std::int64_t b = o; b < end; ++b)
                t_[b] = influence_[b] * (PKinv * (X_[families_.neighbours[b]] - X_[A])); // eq. 10
            Vec* xi = scratch.data();
            Vec* Y = scratch.data() + maxFamily_;
            FamilyView<Dim> view;
            view.n = static_cast<int>(end - o);
            for (int k = 0; k < view.n; ++k) {
                const std::int32_t B = families_.neighbours[o + k];
                xi[k] = X_[B] - X_[A];
                Y[k] = x[B] - x[A];
            }
            view.xi = xi;
            view.Y = Y;
            view.omega = influence_.data() + o;
            view.weightedVolume = gradient_->weightedVolumes().data() + o;
            view.F = F;
            view.micromodulus = micromodulus_;
            view.horizon = properties_.horizon;
            stabilisation_->addForceStates(view, t_.data() + o);
            for (std::int64_t b = o; b < end; ++b)
                if (!state.intact[b]) t_[b].setZero();
        }
    }
    if (inverted)
        throw Error("a particle's deformation gradient has det F <= 0 (the material has inverted): reduce deltaT or the "
                    "loading, or stabilise the zero-energy modes (stabilisation { type silling2017; ... })");
}

template <int Dim> auto ClassicCorrespondenceModel<Dim>::forceDensity(std::size_t A) const -> Vec
{
    Vec sum = Vec::Zero();
    for (std::int64_t b = families_.offsets[A]; b < families_.offsets[A + 1]; ++b)
        sum += (t_[b] - t_[families_.reverse[b]]) * bondVolume_[b]; // eq. 2
    return sum;
}

template <int Dim>
void ClassicCorrespondenceModel<Dim>::computeForces(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f)
{
    runKernel(x, state, true);
    gatherForces(f);
}

template <int Dim>
void ClassicCorrespondenceModel<Dim>::forcesFromStress(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f)
{
    runKernel(x, state, false);
    gatherForces(f);
}

template <int Dim> double ClassicCorrespondenceModel<Dim>::stabilisationEnergy(const std::vector<Vec>& x) const
{
    std::vector<Vec> xi(maxFamily_), Y(maxFamily_);
    double e = 0;
    for (std::size_t A = 0; A < nParticles(); ++A)
        e += volume_[A] * stabilisation_->energyDensity(familyView(A, x, gradient_->compute(A, x), xi, Y));
    return e;
}

template <int Dim> std::vector<SymmTensor> ClassicCorrespondenceModel<Dim>::averageStress(const BondState<Dim>& state) const
{
    std::vector<SymmTensor> out(nParticles());
    for (std::size_t A = 0; A < nParticles(); ++A)
        for (int c = 0; c < 6; ++c) out[A].component[c] = state.stress[c * state.stride + families_.offsets[A]];
    return out;
}

template <int Dim> std::string ClassicCorrespondenceModel<Dim>::storageSummary() const
{
    return "one deformation gradient per particle (eq. 5-7), zero-energy stabilisation " + stabilisation_->describe();
}

template class ClassicCorrespondenceModel<2>;
template class ClassicCorrespondenceModel<3>;

namespace {
template <int Dim>
std::unique_ptr<PeridynamicModel<Dim>> makeClassic(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                                   const ConstitutiveModel& material)
{
    return std::make_unique<ClassicCorrespondenceModel<Dim>>(cloud, properties, material);
}
const std::string classicSummary = "one deformation gradient per particle (eq. 5-7) with a zero-energy stabilisation";
const bool registered2 = PeridynamicModelRegistry<2>::add("correspondence", classicSummary, makeClassic<2>);
const bool registered3 = PeridynamicModelRegistry<3>::add("correspondence", classicSummary, makeClassic<3>);
} // namespace
} // namespace periSlide
