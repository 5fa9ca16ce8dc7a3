#include "peridynamics/MaterialFailure.hpp"

#include "core/Error.hpp"

#include <algorithm>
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
        const BondFailureContext context{Dim, properties.horizon, m.youngsModulus(), m.poissonsRatio()};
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
auto MaterialFailure<Dim>::apply(const std::vector<Vec>& x, BondState<Dim>& state, PeridynamicModel<Dim>& model) -> Events
{
    Events events;
    const auto& fam = *families_;
    const std::int64_t n = static_cast<std::int64_t>(fam.nParticles());
    if (!model.invertedParticles().empty() && !particleFailure_) model.throwIfInverted();
    std::vector<std::size_t> queue;
    if (criterion_) {
        currentLength_.prepare();
        // The criterion's verdict per bond (each thread writes its own particles' bonds only).
#pragma omp parallel if (n >= parallelThreshold)
        {
            double* l = currentLength_.mine(static_cast<std::size_t>(fam.maxFamilySize())).data();
#pragma omp for schedule(dynamic, 64)
            for (std::int64_t A = 0; A < n; ++A) {
                const std::int64_t o = fam.offsets[A];
                const int m = fam.familySize(A);
                for (int k = 0; k < m; ++k) l[k] = (x[fam.neighbours[o + k]] - x[A]).norm();
                criterion_->findBreakingBonds(m, referenceLength_.data() + o, l, state.internal.data() + o, state.stride,
                                              breaks_.data() + o);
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
        events.brokenBonds = broken / 2; // each bond counted from both ends
        if (any)
            for (std::int64_t A = 0; A < n; ++A)
                if (queued_[A]) queue.push_back(static_cast<std::size_t>(A));
    }
    for (const std::size_t A : model.invertedParticles()) failParticle(A, state, queue, events);
    if (!queue.empty()) settle(std::move(queue), x, state, model, events);
    return events;
}

template <int Dim>
auto MaterialFailure<Dim>::breakBonds(const std::vector<std::int64_t>& bonds, const std::vector<Vec>& x, BondState<Dim>& state,
                                      PeridynamicModel<Dim>& model) -> Events
{
    Events events;
    const auto& fam = *families_;
    std::vector<std::size_t> queue;
    for (const std::int64_t b : bonds) {
        if (b < 0 || b >= static_cast<std::int64_t>(fam.nBonds())) throw Error("MaterialFailure::breakBonds: no bond " + std::to_string(b));
        if (!state.intact[b]) continue;
        state.intact[b] = state.intact[fam.reverse[b]] = 0;
        ++events.brokenBonds;
        queue.push_back(static_cast<std::size_t>(fam.neighbours[b]));
        queue.push_back(static_cast<std::size_t>(fam.neighbours[fam.reverse[b]]));
    }
    if (!queue.empty()) settle(std::move(queue), x, state, model, events);
    return events;
}

template <int Dim>
void MaterialFailure<Dim>::failParticle(std::size_t A, BondState<Dim>& state, std::vector<std::size_t>& touched, Events& events) const
{
    const auto& fam = *families_;
    for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b) {
        if (!state.intact[b] && !state.intact[fam.reverse[b]]) continue;
        state.intact[b] = 0;
        state.intact[fam.reverse[b]] = 0;
        touched.push_back(static_cast<std::size_t>(fam.neighbours[b]));
    }
    touched.push_back(A);
    ++events.failedParticles;
    if (events.firstFailed < 0 || static_cast<std::int64_t>(A) < events.firstFailed) events.firstFailed = static_cast<std::int64_t>(A);
}

template <int Dim>
void MaterialFailure<Dim>::settle(std::vector<std::size_t> queue, const std::vector<Vec>& x, BondState<Dim>& state,
                                  PeridynamicModel<Dim>& model, Events& events)
{
    // Serial and in a fixed order: the same bonds break for any number of threads. Every particle
    // rebuilt is collected, and their force states are recomputed at the end of each round; a
    // rebuilt particle that then inverts fails, and the next round rebuilds its neighbours.
    std::fill(queued_.begin(), queued_.end(), 0);
    auto dedupe = [&](const std::vector<std::size_t>& in) {
        std::vector<std::size_t> out;
        for (const std::size_t B : in)
            if (!queued_[B]) {
                queued_[B] = 1;
                out.push_back(B);
            }
        for (const std::size_t B : out) queued_[B] = 0;
        return out;
    };
    queue = dedupe(queue);
    while (!queue.empty()) {
        std::vector<std::size_t> rebuilt;
        while (!queue.empty()) {
            std::vector<std::size_t> next;
            for (const std::size_t A : queue) {
                rebuilt.push_back(A);
                if (model.rebuildReference(A, state.intact)) continue;
                if (!particleFailure_) {
                    std::ostringstream os;
                    os << "particle " << A << " at (" << model.referencePositions()[A].transpose()
                       << ") has too few intact bonds left (K_xi singular, section 2.3): turn particleFailure on in "
                          "constant/peridynamicProperties";
                    throw Error(os.str());
                }
                failParticle(A, state, next, events);
            }
            queue = dedupe(next);
        }
        rebuilt = dedupe(rebuilt);
        std::sort(rebuilt.begin(), rebuilt.end());
        model.recomputeForceStates(x, state, rebuilt);
        if (!model.invertedParticles().empty() && !particleFailure_) model.throwIfInverted();
        std::vector<std::size_t> next;
        for (const std::size_t A : model.invertedParticles()) failParticle(A, state, next, events);
        queue = dedupe(next);
    }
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
