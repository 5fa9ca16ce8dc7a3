#include "peridynamics/MaterialFailure.hpp"

#include "core/Error.hpp"

#include <omp.h>

#include <sstream>

namespace periSlide {

template <int Dim>
MaterialFailure<Dim>::MaterialFailure(const PeridynamicModel<Dim>& model, std::unique_ptr<BondFailureCriterion> criterion,
                                      bool particleFailure)
    : families_(&model.families()), criterion_(std::move(criterion)), particleFailure_(particleFailure)
{
    if (!model.supportsFailure()) throw Error("bond and particle failure need formulation bondAssociated");
    const auto& fam = *families_;
    const auto& X = model.referencePositions();
    referenceLength_.resize(fam.nBonds());
    for (std::size_t A = 0; A < fam.nParticles(); ++A)
        for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b) referenceLength_[b] = (X[fam.neighbours[b]] - X[A]).norm();
    breaks_.assign(fam.nBonds(), 0);
    queued_.assign(fam.nParticles(), 0);
}

template <int Dim>
std::optional<MaterialFailure<Dim>> MaterialFailure<Dim>::read(const Dictionary& d, const PeridynamicProperties& properties,
                                                               const PeridynamicModel<Dim>& model)
{
    if (!model.supportsFailure()) {
        for (const char* key : {"bondFailure", "particleFailure"})
            if (d.found(key))
                throw InputError(d.entry(key).where, std::string("'") + key +
                                                         "' (section 2.3) needs formulation bondAssociated: the classic "
                                                         "correspondence model has no failure");
        return std::nullopt;
    }
    std::unique_ptr<BondFailureCriterion> criterion;
    if (d.found("bondFailure")) {
        const Dictionary& bf = d.subDict("bondFailure");
        const std::string type = bf.getWord("type", BondFailureRegistry::names());
        const ConstitutiveModel& m = model.material();
        const double K = m.bulkModulus(), G = m.shearModulus();
        const BondFailureContext context{Dim, properties.horizon, 9.0 * K * G / (3.0 * K + G),
                                         (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G))};
        criterion = BondFailureRegistry::create(type, bf.entry("type").where, "bond failure criterion", bf, context);
        bf.checkAllKeysUsed("bondFailure");
    }
    return MaterialFailure(model, std::move(criterion), d.getOrDefault<bool>("particleFailure", true));
}

template <int Dim> std::string MaterialFailure<Dim>::describe() const
{
    return std::string("bond failure: ") + (criterion_ ? criterion_->describe() : "none") +
           "; particle failure (K_xi singular or det F_xi <= 0): " + (particleFailure_ ? "on" : "off");
}

template <int Dim>
std::int64_t MaterialFailure<Dim>::breakBonds(const std::vector<Vec>& x, BondState<Dim>& state, PeridynamicModel<Dim>& model)
{
    if (!criterion_) return 0;
    const auto& fam = *families_;
    const std::int64_t n = static_cast<std::int64_t>(fam.nParticles());
    const int threads = omp_get_max_threads();
    if (static_cast<int>(currentLength_.size()) < threads)
        currentLength_.assign(threads, std::vector<double>(static_cast<std::size_t>(fam.maxFamilySize())));
    const int nq = state.nInternal;
    // The criterion's verdict per bond (each thread writes its own particles' bonds only).
#pragma omp parallel if (n >= parallelThreshold)
    {
        double* l = currentLength_[omp_get_thread_num()].data();
#pragma omp for schedule(dynamic, 64)
        for (std::int64_t A = 0; A < n; ++A) {
            const std::int64_t o = fam.offsets[A];
            const int m = fam.familySize(A);
            for (int k = 0; k < m; ++k) l[k] = (x[fam.neighbours[o + k]] - x[A]).norm();
            criterion_->findBreakingBonds(m, referenceLength_.data() + o, l, state.internal.data() + o * nq, nq, breaks_.data() + o);
        }
    }
    // A bond breaks for both particles when either says so.
    std::int64_t broken = 0;
    bool any = false;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : broken) reduction(|| : any) if (n >= parallelThreshold)
    for (std::int64_t A = 0; A < n; ++A) {
        queued_[A] = 0;
        for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b)
            if (state.intact[b] && (breaks_[b] || breaks_[fam.reverse[b]])) {
                state.intact[b] = 0;
                queued_[A] = 1;
                ++broken;
            }
        any = any || queued_[A];
    }
    if (!any) return 0;
    std::vector<std::size_t> queue;
    for (std::int64_t A = 0; A < n; ++A)
        if (queued_[A]) queue.push_back(static_cast<std::size_t>(A));
    settle(std::move(queue), state, model);
    return broken / 2; // each bond counted from both ends
}

template <int Dim>
void MaterialFailure<Dim>::failParticle(std::size_t A, BondState<Dim>& state, std::vector<std::size_t>& touched) const
{
    const auto& fam = *families_;
    for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b) {
        if (!state.intact[b] && !state.intact[fam.reverse[b]]) continue;
        state.intact[b] = 0;
        state.intact[fam.reverse[b]] = 0;
        touched.push_back(static_cast<std::size_t>(fam.neighbours[b]));
    }
    touched.push_back(A);
}

template <int Dim>
void MaterialFailure<Dim>::settle(std::vector<std::size_t> queue, BondState<Dim>& state, PeridynamicModel<Dim>& model)
{
    // Serial and in a fixed order: the same bonds break for any number of threads.
    std::fill(queued_.begin(), queued_.end(), 0);
    while (!queue.empty()) {
        std::vector<std::size_t> next;
        for (const std::size_t A : queue) queued_[A] = 0;
        for (const std::size_t A : queue) {
            if (model.rebuildReference(A, state.intact)) continue;
            if (!particleFailure_) {
                std::ostringstream os;
                os << "particle " << A << " at (" << model.referencePositions()[A].transpose()
                   << ") has too few intact bonds left (K_xi singular, section 2.3): turn particleFailure on in "
                      "constant/peridynamicProperties";
                throw Error(os.str());
            }
            failParticle(A, state, next);
        }
        queue.clear();
        for (const std::size_t B : next)
            if (!queued_[B]) {
                queued_[B] = 1;
                queue.push_back(B);
            }
    }
}

template <int Dim>
std::int64_t MaterialFailure<Dim>::failInvertedParticles(const std::vector<Vec>& x, BondState<Dim>& state, PeridynamicModel<Dim>& model)
{
    std::int64_t failed = 0;
    // Recomputing the force states can invert a neighbour whose reference changed: repeat (each
    // round fails at least one more particle, so this ends).
    while (!model.invertedParticles().empty()) {
        if (!particleFailure_) model.throwIfInverted();
        std::vector<std::size_t> touched;
        for (const std::size_t A : model.invertedParticles()) failParticle(A, state, touched);
        failed += static_cast<std::int64_t>(model.invertedParticles().size());
        std::vector<std::size_t> queue;
        std::fill(queued_.begin(), queued_.end(), 0);
        for (const std::size_t B : touched)
            if (!queued_[B]) {
                queued_[B] = 1;
                queue.push_back(B);
            }
        settle(std::move(queue), state, model);
        model.recomputeForceStates(x, state);
    }
    return failed;
}

template <int Dim> std::vector<double> failedParticles(const Families& fam, const BondState<Dim>& state)
{
    std::vector<double> out(fam.nParticles(), 0.0);
    for (std::size_t A = 0; A < fam.nParticles(); ++A) {
        bool anyIntact = false;
        for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1] && !anyIntact; ++b) anyIntact = state.intact[b];
        out[A] = fam.familySize(A) > 0 && !anyIntact ? 1.0 : 0.0;
    }
    return out;
}

template class MaterialFailure<2>;
template class MaterialFailure<3>;
template std::vector<double> failedParticles<2>(const Families&, const BondState<2>&);
template std::vector<double> failedParticles<3>(const Families&, const BondState<3>&);

} // namespace periSlide
