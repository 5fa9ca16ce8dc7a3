#include "peridynamics/ShortRangeContact.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace periSlide {

std::optional<ContactSettings> ContactSettings::read(const Dictionary& controlDict)
{
    if (!controlDict.found("contact")) return std::nullopt;
    const Dictionary& d = controlDict.subDict("contact");
    if (d.getWord("type", {"none", "shortRange"}) == "none") {
        d.markAllUsed(); // the settings of a contact switched off for now
        return std::nullopt;
    }
    ContactSettings s;
    // A value and its range: [lo, hi] (hi infinite for none), lo open when `openLow`.
    auto value = [&](const std::string& key, double fallback, double lo, bool openLow, double hi, bool openHigh,
                     const std::string& meaning) {
        Range range = std::isinf(hi) ? Range::atLeast(lo) : Range::inRange(lo, hi);
        if (openLow) range = range.openBelow();
        if (openHigh && !std::isinf(hi)) range = range.openAbove();
        return d.getOrDefault<double>(key, fallback, range.meaning("(contact: " + meaning + ")"));
    };
    const double inf = std::numeric_limits<double>::infinity();
    s.friction = value("friction", s.friction, 0, false, inf, true, "the Coulomb friction coefficient; 0: frictionless");
    s.stiffnessFactor = value("stiffnessFactor", s.stiffnessFactor, 0, true, inf, true,
                              "c_sr over the bond-based micromodulus of the bulk modulus");
    s.radiusFactor = value("radiusFactor", s.radiusFactor, 0, true, 1.5, false,
                           "the contact distance of unbonded particles over the sum of their radii");
    s.referenceFactor = value("referenceFactor", s.referenceFactor, 0, true, 1, true,
                              "the contact distance of particles that were neighbours over their reference distance");
    s.skin = value("skin", s.skin, 0, true, 1, false, "the neighbour list's skin in lattice spacings");
    return s;
}

template <int Dim>
ShortRangeContact<Dim>::ShortRangeContact(const ContactSettings& settings, const PeridynamicModel<Dim>& model, double horizon,
                                          double dx)
    : settings_(settings), families_(model.families()), X_(model.referencePositions()), volume_(model.volumes()),
      horizon_(horizon), dx_(dx), density_(model.material().density())
{
    if (!(horizon > 0) || !(dx > 0)) throw Error("ShortRangeContact: need a positive horizon and lattice spacing");
    const ConstitutiveModel& m = model.material();
    // The bond-based micromodulus whose isotropic stretch stores the bulk modulus' energy.
    const double c = Dim == 3 ? 18.0 * m.bulkModulus() / (std::numbers::pi * std::pow(horizon, 4))
                              : 12.0 * (m.bulkModulus() + m.shearModulus() / 3.0) / (std::numbers::pi * std::pow(horizon, 3));
    stiffness_ = settings.stiffnessFactor * c;
    stiffnessOverHorizon_ = stiffness_ / horizon;
    skin_ = settings.skin * dx;
    const std::size_t n = X_.size();
    radius_.resize(n);
    inverseVolume_.resize(n);
    inverseMass_.resize(n);
    double rMax = 0;
    for (std::size_t i = 0; i < n; ++i) {
        radius_[i] = 0.5 * std::pow(volume_[i], 1.0 / Dim);
        rMax = std::max(rMax, radius_[i]);
        inverseVolume_[i] = 1.0 / volume_[i];
        inverseMass_[i] = 1.0 / (density_ * volume_[i]);
    }
    maxDistance_ = settings.radiusFactor * 2.0 * rMax;
    contacts_.assign(n, 0);
    offsets_.assign(n + 1, 0);
    referenceDistance_.resize(families_.nBonds());
    for (std::size_t i = 0; i < n; ++i)
        for (std::int64_t b = families_.offsets[i]; b < families_.offsets[i + 1]; ++b)
            referenceDistance_[b] = contactDistance(i, static_cast<std::size_t>(families_.neighbours[b]));
    pairDistance_ = referenceDistance_;
}

template <int Dim> void ShortRangeContact<Dim>::setPairDistances(const std::vector<double>& d)
{
    if (d.size() != pairDistance_.size())
        throw Error("ShortRangeContact: " + std::to_string(d.size()) + " pair distances for " + std::to_string(pairDistance_.size()) +
                    " bonds");
    pairDistance_ = d;
    pairDistanceSet_ = true;
}

template <int Dim> double ShortRangeContact<Dim>::contactDistance(std::size_t i, std::size_t j) const
{
    // Symmetric in i and j to the bit (the sum and the norm are), so the pair forces cancel exactly.
    return std::min(settings_.referenceFactor * (X_[j] - X_[i]).norm(), settings_.radiusFactor * (radius_[i] + radius_[j]));
}

template <int Dim> void ShortRangeContact<Dim>::build(const std::vector<Vec>& x)
{
    const std::int64_t n = static_cast<std::int64_t>(x.size());
    const double cutoff = maxDistance_ + skin_;
    Vec lo = x[0], hi = x[0];
    for (const auto& p : x) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    // Cells at least `cutoff` wide (so that the 3^Dim around a particle hold all its neighbours),
    // wider where particles scattered far would otherwise ask for more cells than particles.
    double cell = cutoff;
    std::array<std::int64_t, 3> nCells{1, 1, 1};
    for (;;) {
        double total = 1;
        for (int d = 0; d < Dim; ++d) {
            nCells[d] = static_cast<std::int64_t>((hi[d] - lo[d]) / cell) + 1;
            total *= static_cast<double>(nCells[d]);
        }
        if (total <= 4.0 * static_cast<double>(n) + 64) break;
        cell *= 2;
    }
    auto coord = [&](const Vec& p, int d) { return std::min<std::int64_t>(nCells[d] - 1, static_cast<std::int64_t>((p[d] - lo[d]) / cell)); };
    auto cellIndex = [&](const std::array<std::int64_t, 3>& c) { return c[0] + nCells[0] * (c[1] + nCells[1] * c[2]); };
    const std::int64_t totalCells = nCells[0] * nCells[1] * nCells[2];
    cellOf_.resize(n);
    cellStart_.assign(totalCells + 1, 0);
    cellParticles_.resize(n);
    for (std::int64_t i = 0; i < n; ++i) {
        std::array<std::int64_t, 3> c{0, 0, 0};
        for (int d = 0; d < Dim; ++d) c[d] = coord(x[i], d);
        cellOf_[i] = cellIndex(c);
        ++cellStart_[cellOf_[i] + 1];
    }
    for (std::int64_t c = 0; c < totalCells; ++c) cellStart_[c + 1] += cellStart_[c];
    // Counting sort: within a cell the particles in index order.
    cellFill_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::int64_t i = 0; i < n; ++i) cellParticles_[cellFill_[cellOf_[i]]++] = static_cast<std::int32_t>(i);
    // Each particle's neighbours within d_ij + skin, counted first, then written and sorted by index.
    auto visit = [&](std::int64_t i, auto&& take) {
        std::array<std::int64_t, 3> c{0, 0, 0};
        for (int d = 0; d < Dim; ++d) c[d] = coord(x[i], d);
        std::array<std::int64_t, 3> from{0, 0, 0}, to{0, 0, 0};
        for (int d = 0; d < Dim; ++d) {
            from[d] = std::max<std::int64_t>(0, c[d] - 1);
            to[d] = std::min(nCells[d] - 1, c[d] + 1);
        }
        for (std::int64_t cz = from[2]; cz <= to[2]; ++cz)
            for (std::int64_t cy = from[1]; cy <= to[1]; ++cy)
                for (std::int64_t cx = from[0]; cx <= to[0]; ++cx) {
                    const std::int64_t k = cellIndex({cx, cy, cz});
                    for (std::int64_t p = cellStart_[k]; p < cellStart_[k + 1]; ++p) {
                        const std::int32_t j = cellParticles_[p];
                        if (j == i) continue;
                        const double d = contactDistance(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
                        const double reach = d + skin_;
                        if ((x[j] - x[i]).squaredNorm() < reach * reach) take(j, d);
                    }
                }
    };
#pragma omp parallel for schedule(static) if (n >= parallelThreshold)
    for (std::int64_t i = 0; i < n; ++i) {
        std::int64_t count = 0;
        visit(i, [&](std::int32_t, double) { ++count; });
        offsets_[i + 1] = count;
    }
    offsets_[0] = 0;
    for (std::int64_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
    neighbours_.resize(static_cast<std::size_t>(offsets_[n]));
#pragma omp parallel for schedule(static) if (n >= parallelThreshold)
    for (std::int64_t i = 0; i < n; ++i) {
        Neighbour* out = neighbours_.data() + offsets_[i];
        std::int64_t k = 0;
        visit(i, [&](std::int32_t j, double d) { out[k++] = Neighbour{j, -1, d}; });
        std::sort(out, out + k, [](const Neighbour& a, const Neighbour& b) { return a.j < b.j; });
        // The bond i -> j, if j is in i's family (both sorted by index: one merge).
        const std::int64_t first = families_.offsets[i], last = families_.offsets[i + 1];
        std::int64_t b = first;
        for (std::int64_t q = 0; q < k; ++q) {
            while (b < last && families_.neighbours[b] < out[q].j) ++b;
            if (b < last && families_.neighbours[b] == out[q].j) out[q].bond = b;
        }
    }
    xBuilt_ = x;
    built_ = true;
    ++nBuilds_;
}

template <int Dim> void ShortRangeContact<Dim>::prepare(const std::vector<Vec>& x, const std::vector<std::uint8_t>& intact)
{
    const std::int64_t n = static_cast<std::int64_t>(x.size());
    if (n == 0) return;
    // A pair's distance changes by at most twice the largest displacement: within skin / 2 of the
    // positions of the build, every pair now within d_ij is in the list.
    bool stale = !built_;
    if (!stale) {
        double moved = 0;
#pragma omp parallel for schedule(static) reduction(max : moved) if (n >= parallelThreshold)
        for (std::int64_t i = 0; i < n; ++i) moved = std::max(moved, (x[i] - xBuilt_[i]).squaredNorm());
        stale = moved > 0.25 * skin_ * skin_;
    }
    if (stale) build(x);
    // The contact distance of every bonded pair follows it while it is closer than d_ij and bonded
    // (or apart), so that a bond that breaks, or a particle that fails, under compression starts
    // its contact unloaded instead of releasing (d_ij - r)^2 of spring energy at once; a broken
    // pair's distance grows back to d_ij as the pair parts (only while r > its distance, where the
    // force is zero, so the update never does work). Both directions of a bond see the same r.
    const bool first = !pairDistanceSet_;
#pragma omp parallel for schedule(static) if (n >= parallelThreshold)
    for (std::int64_t i = 0; i < n; ++i)
        for (std::int64_t b = families_.offsets[i]; b < families_.offsets[i + 1]; ++b) {
            const std::int32_t j = families_.neighbours[b];
            const double r = (x[j] - x[i]).norm();
            if (first || intact[b] || r > pairDistance_[b]) pairDistance_[b] = std::min(referenceDistance_[b], r);
        }
    pairDistanceSet_ = true;
    std::int64_t total = 0;
#pragma omp parallel for schedule(static) reduction(+ : total) if (n >= parallelThreshold)
    for (std::int64_t i = 0; i < n; ++i) {
        std::int32_t count = 0;
        for (std::int64_t q = offsets_[i]; q < offsets_[i + 1]; ++q) {
            const Neighbour& e = neighbours_[q];
            if (e.bond >= 0 && intact[e.bond]) continue;
            const double d = e.bond >= 0 ? pairDistance_[e.bond] : e.d;
            const double r2 = (x[e.j] - x[i]).squaredNorm();
            if (r2 < d * d && r2 > 0) ++count;
        }
        contacts_[i] = count;
        total += count;
    }
    nContacts_ = total / 2;
}

template <int Dim>
void ShortRangeContact<Dim>::computeForces(const std::vector<Vec>& x, const std::vector<Vec>& v, const std::vector<std::uint8_t>& intact,
                                           double dt, std::vector<Vec>& f) const
{
    const std::int64_t n = static_cast<std::int64_t>(x.size());
    f.resize(x.size());
    const double mu = dt > 0 ? settings_.friction : 0.0;
#pragma omp parallel for schedule(static) if (n >= parallelThreshold)
    for (std::int64_t i = 0; i < n; ++i) {
        Vec force = Vec::Zero();
        for (std::int64_t q = offsets_[i]; q < offsets_[i + 1]; ++q) {
            const Neighbour& e = neighbours_[q];
            if (e.bond >= 0 && intact[e.bond]) continue;
            const double d = e.bond >= 0 ? pairDistance_[e.bond] : e.d;
            const Vec dy = x[e.j] - x[i];
            const double r2 = dy.squaredNorm();
            if (!(r2 < d * d) || r2 == 0) continue;
            const double r = std::sqrt(r2);
            const Vec normal = dy / r;
            // Every factor symmetric in i and j, so that the pair's forces on i and j cancel exactly.
            const double Fn = stiffnessOverHorizon_ * (volume_[i] * volume_[e.j]) * (d - r);
            force -= Fn * normal;
            if (mu > 0) {
                const Vec w = v[e.j] - v[i];
                const Vec wt = w - w.dot(normal) * normal;
                const double slip = wt.norm();
                if (slip > 0) {
                    const double cap = slip / (dt * (contacts_[i] * inverseMass_[i] + contacts_[e.j] * inverseMass_[e.j]));
                    force += (std::min(mu * Fn, cap) / slip) * wt;
                }
            }
        }
        f[i] = force * inverseVolume_[i];
    }
}

template <int Dim> double ShortRangeContact<Dim>::energy(const std::vector<Vec>& x, const std::vector<std::uint8_t>& intact) const
{
    // Serial, in pair order: the same bits for any number of threads.
    double e = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::int64_t q = offsets_[i]; q < offsets_[i + 1]; ++q) {
            const Neighbour& p = neighbours_[q];
            if (static_cast<std::size_t>(p.j) < i || (p.bond >= 0 && intact[p.bond])) continue;
            const double d = p.bond >= 0 ? pairDistance_[p.bond] : p.d;
            const double r = (x[p.j] - x[i]).norm();
            if (r < d) e += 0.5 * stiffnessOverHorizon_ * (volume_[i] * volume_[p.j]) * (d - r) * (d - r);
        }
    return e;
}

template <int Dim> int ShortRangeContact<Dim>::maxContacts() const
{
    // The points k dx of the square (cubic) lattice within radiusFactor (r_i + r_j) = radiusFactor dx
    // of the origin once compressed by a quarter: |k| (1 - 1/4) < radiusFactor.
    int count = 0;
    const int m = 3;
    for (int a = -m; a <= m; ++a)
        for (int b = -m; b <= m; ++b)
            for (int c = (Dim == 3 ? -m : 0); c <= (Dim == 3 ? m : 0); ++c) {
                const double k = std::sqrt(double(a * a + b * b + c * c));
                if (k > 0 && 0.75 * k < settings_.radiusFactor) ++count;
            }
    return count;
}

template <int Dim> double ShortRangeContact<Dim>::omegaSquaredBound() const
{
    const double nMax = maxContacts();
    const double vMax = *std::max_element(volume_.begin(), volume_.end());
    return 2.0 * nMax * stiffnessOverHorizon_ * vMax / density_;
}

template <int Dim> std::string ShortRangeContact<Dim>::describe() const
{
    std::ostringstream s;
    s << "short-range contact between unbonded particles: c_sr = " << stiffness_ << " (stiffnessFactor "
      << settings_.stiffnessFactor << "), d_ij = min(" << settings_.referenceFactor << " |X_j - X_i|, " << settings_.radiusFactor
      << " (r_i + r_j)) (" << maxDistance_ << " m at most), Coulomb friction " << settings_.friction << ", skin "
      << skin_ << " m";
    return s.str();
}

template class ShortRangeContact<2>;
template class ShortRangeContact<3>;

} // namespace periSlide
