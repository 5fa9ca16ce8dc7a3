#include "peridynamics/reference/ReferenceBondAssociatedModel.hpp"

#include "constitutive/HughesWinget.hpp"
#include "core/Error.hpp"
#include "peridynamics/reference/BiasedWeight.hpp"
#include "peridynamics/reference/BondDeformationGradient.hpp"
#include "peridynamics/reference/ForceDensity.hpp"
#include "peridynamics/reference/ForceStates.hpp"
#include "peridynamics/reference/ShapeTensor.hpp"

#include <Eigen/Dense>

#include <numeric>
#include <sstream>

namespace periSlide {

namespace {

// The first Piola-Kirchhoff stress P = J sigma F^-T (in plane strain of the in-plane block).
template <int Dim> Eigen::Matrix<double, Dim, Dim> firstPiolaKirchhoff(const Eigen::Matrix3d& sigma, const Eigen::Matrix<double, Dim, Dim>& F)
{
    return F.determinant() * sigma.template topLeftCorner<Dim, Dim>() * F.inverse().transpose();
}

} // namespace

template <int Dim>
ReferenceBondAssociatedModel<Dim>::ReferenceBondAssociatedModel(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                                                const ConstitutiveModel& material)
    : CorrespondenceModelBase<Dim>(cloud, properties, material, "ReferenceBondAssociatedModel")
{
    const std::size_t n = nParticles(), nb = nBonds();
    omega_.resize(n);
    for (std::size_t A = 0; A < n; ++A) {
        const std::vector<Vec> xi = referenceBonds(A);
        const int m = families_.familySize(A);
        omega_[A].resize(m, m);
        for (int k = 0; k < m; ++k)
            for (int kp = 0; kp < m; ++kp) omega_[A](k, kp) = reference::biasedWeight<Dim>(xi[k], xi[kp], properties.m1, properties.m2); // eq. 12
    }
    V_.assign(nb, 0.0);
    KInverse_.assign(nb, Mat::Zero());
    m_.assign(nb, Vec::Zero());
    alpha_.assign(nb, 0.0);
    T_.assign(nb, Vec::Zero());
    allParticles_.resize(n);
    std::iota(allParticles_.begin(), allParticles_.end(), std::size_t{0});
    const std::vector<std::uint8_t> allIntact(nb, 1);
    for (std::size_t A = 0; A < n; ++A) {
        try {
            computeReference(A, allIntact);
        } catch (const Error&) {
            std::ostringstream os;
            os << "particle " << A << " at (" << X_[A].transpose() << ") has a singular shape tensor K_xi ("
               << families_.familySize(A) << " neighbours within the horizon " << properties.horizon
               << " m): use a larger horizonFactor, or check constant/particles";
            throw Error(os.str());
        }
    }
}

template <int Dim> std::vector<Eigen::Matrix<double, Dim, 1>> ReferenceBondAssociatedModel<Dim>::referenceBonds(std::size_t A) const
{
    std::vector<Vec> xi;
    for (std::int64_t b = families_.offsets[A]; b < families_.offsets[A + 1]; ++b) xi.push_back(X_[families_.neighbours[b]] - X_[A]);
    return xi;
}

template <int Dim> void ReferenceBondAssociatedModel<Dim>::computeReference(std::size_t A, const std::vector<std::uint8_t>& intact)
{
    const std::int64_t o = families_.offsets[A];
    const int n = families_.familySize(A);
    const std::vector<Vec> xi = referenceBonds(A);
    std::vector<double> V(n);
    for (int k = 0; k < n; ++k) V[k] = V_[o + k] = intact[o + k] ? bondVolume_[o + k] : 0.0;
    const double sumV = std::accumulate(V.begin(), V.end(), 0.0);
    using N = PeridynamicProperties::Normalisation;
    Mat S = Mat::Zero();
    std::vector<double> volumeRatio(n, 0.0);
    for (int k = 0; k < n; ++k) {
        const Mat K = reference::shapeTensor<Dim>(k, xi, omega_[A], V); // eq. 15
        if (reference::isSingular<Dim>(K)) {
            if (intact[o + k]) throw Error("singular K_xi");
            KInverse_[o + k].setZero();
            continue;
        }
        KInverse_[o + k] = K.inverse();
        S += influence_[o + k] * V[k] * (KInverse_[o + k] * xi[k]) * xi[k].transpose();
        // V_xi / V_H of horizonVolumeRatio: the weighted volume of the bond's neighbourhood.
        double Vxi = 0;
        for (int kp = 0; kp < n; ++kp) Vxi += omega_[A](k, kp) * V[kp];
        volumeRatio[k] = sumV > 0 ? Vxi / sumV : 0.0;
    }
    Mat SInverse = Mat::Identity();
    if (properties_.normalisation == N::consistent) {
        if (std::abs(S.determinant()) < 1e-12 * std::pow(S.trace() / Dim, Dim)) throw Error("singular S");
        SInverse = S.inverse();
    }
    for (int k = 0; k < n; ++k) {
        // m_xi of eq. 10: T<xi> = P_xi m_xi with m_xi = omega(|xi|) K_xi^-1 xi, normalised.
        Vec m = influence_[o + k] * (KInverse_[o + k] * xi[k]);
        if (properties_.normalisation == N::consistent) m = SInverse * m;
        if (properties_.normalisation == N::horizonVolumeRatio) m *= volumeRatio[k];
        m_[o + k] = intact[o + k] ? m : Vec::Zero();
        alpha_[o + k] = sumV > 0 ? V[k] / sumV : 0.0;
    }
}

template <int Dim>
void ReferenceBondAssociatedModel<Dim>::updateParticle(std::size_t A, const std::vector<Vec>& x, BondState<Dim>& state, bool update,
                                                       bool& inverted)
{
    const std::int64_t o = families_.offsets[A];
    const int n = families_.familySize(A);
    bool anyIntact = false;
    for (int k = 0; k < n; ++k) anyIntact = anyIntact || state.intact[o + k];
    if (!anyIntact) { // a failed particle: nothing to update, no force state
        for (int k = 0; k < n; ++k) T_[o + k].setZero();
        return;
    }
    const std::vector<Vec> xi = referenceBonds(A);
    std::vector<Vec> Y(n);
    for (int k = 0; k < n; ++k) Y[k] = x[families_.neighbours[o + k]] - x[A]; // the deformed bonds
    const std::vector<double> V(V_.begin() + o, V_.begin() + o + n);
    std::vector<Mat> P(n, Mat::Zero()), KInverse(KInverse_.begin() + o, KInverse_.begin() + o + n);
    for (int k = 0; k < n; ++k) {
        const std::int64_t b = o + k;
        const Mat F = reference::bondDeformationGradient<Dim>(k, xi, Y, omega_[A], V, KInverse[k]); // eq. 13-14
        if (!state.intact[b]) { // a broken bond carries nothing: its stress and variables stay
            state.setDeformationGradient(b, F);
            continue;
        }
        if (update) {
            Eigen::Matrix3d sigma = state.stressTensor(b);
            hughesWingetUpdate<Dim>(state.deformationGradient(b), F, *stressUpdate_, sigma, state.internalVariables(b)); // eq. 37-46
            state.setStress(b, sigma);
        }
        state.setDeformationGradient(b, F);
        if (!(F.determinant() > 0)) inverted = true;
        P[k] = firstPiolaKirchhoff<Dim>(state.stressTensor(b), F);
    }
    if (properties_.forceState == PeridynamicProperties::ForceState::variational) {
        const std::vector<double> alpha(alpha_.begin() + o, alpha_.begin() + o + n);
        const std::vector<Vec> t = reference::variationalForceStates<Dim>(volume_[A], xi, omega_[A], V, alpha, P, KInverse);
        for (int k = 0; k < n; ++k) T_[o + k] = t[k];
    } else {
        for (int k = 0; k < n; ++k) T_[o + k] = reference::bondStressForceState<Dim>(P[k], m_[o + k]); // eq. 10
    }
}

template <int Dim>
void ReferenceBondAssociatedModel<Dim>::updateParticles(const std::vector<Vec>& x, BondState<Dim>& state, bool update,
                                                        const std::vector<std::size_t>& particles)
{
    // Each particle writes its own bonds only: any thread count gives the same bits.
    const std::int64_t count = static_cast<std::int64_t>(particles.size());
    std::vector<std::uint8_t> inverted(count, 0);
#pragma omp parallel for schedule(dynamic, 16) if (count >= parallelThreshold)
    for (std::int64_t i = 0; i < count; ++i) {
        bool particleInverted = false;
        updateParticle(particles[i], x, state, update, particleInverted);
        inverted[i] = particleInverted;
    }
    invertedParticles_.clear();
    for (std::int64_t i = 0; i < count; ++i)
        if (inverted[i]) invertedParticles_.push_back(particles[i]);
}

template <int Dim> void ReferenceBondAssociatedModel<Dim>::updateBonds(const std::vector<Vec>& x, BondState<Dim>& state)
{
    updateParticles(x, state, true, allParticles_);
}

template <int Dim>
void ReferenceBondAssociatedModel<Dim>::computeForces(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f)
{
    updateParticles(x, state, true, allParticles_);
    throwIfInverted();
    this->gatherForces(f);
}

template <int Dim>
void ReferenceBondAssociatedModel<Dim>::forcesFromStress(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f)
{
    updateParticles(x, state, false, allParticles_);
    throwIfInverted();
    this->gatherForces(f);
}

template <int Dim>
void ReferenceBondAssociatedModel<Dim>::recomputeForceStates(const std::vector<Vec>& x, BondState<Dim>& state,
                                                             const std::vector<std::size_t>& particles)
{
    updateParticles(x, state, false, particles);
}

template <int Dim> auto ReferenceBondAssociatedModel<Dim>::forceDensity(std::size_t A) const -> Vec
{
    if (properties_.forceState == PeridynamicProperties::ForceState::variational)
        return reference::variationalForceDensity<Dim>(A, families_, T_, volume_[A]);
    return reference::bondStressForceDensity<Dim>(A, families_, T_, bondVolume_); // eq. 2
}

template <int Dim> bool ReferenceBondAssociatedModel<Dim>::rebuildReference(std::size_t A, const std::vector<std::uint8_t>& intact)
{
    try {
        computeReference(A, intact);
        return true;
    } catch (const Error&) {
        return false; // K_xi (or S) singular with intact bonds: particle failure, section 2.3
    }
}

template <int Dim> void ReferenceBondAssociatedModel<Dim>::throwIfInverted() const
{
    if (invertedParticles_.empty()) return;
    const std::size_t A = invertedParticles_.front();
    std::ostringstream os;
    os << invertedParticles_.size() << " particle(s), the first at (" << X_[A].transpose()
       << "), have a bond with det F_xi <= 0 (the material has inverted): reduce deltaT or the loading, or turn "
          "particleFailure on in constant/peridynamicProperties";
    throw Error(os.str());
}

template <int Dim> std::vector<SymmTensor> ReferenceBondAssociatedModel<Dim>::averageStress(const BondState<Dim>& state) const
{
    return this->meanIntactBondStress(state);
}

template <int Dim> std::string ReferenceBondAssociatedModel<Dim>::storageSummary() const
{
    std::size_t pairs = 0;
    for (const auto& w : omega_) pairs += static_cast<std::size_t>(w.size());
    return std::to_string(pairs) + " bond pairs (reference implementation: every weight stored, bond by bond)";
}

template class ReferenceBondAssociatedModel<2>;
template class ReferenceBondAssociatedModel<3>;

} // namespace periSlide
