#include "particles/ParticleGenerator.hpp"

#include "core/MemoryEstimate.hpp"

#include "particles/ParticleOrdering.hpp"
#include "particles/ParticleSelector.hpp"
#include "particles/Region.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace periSlide {

namespace {

struct Lattice {
    int nDim = 2;
    std::string type = "square";
    double dx = 0;
    Vector3 origin = Vector3::Zero();

    double rowSpacing() const { return latticeRowSpacing(type == "hexagonal", dx); }
    double cellVolume() const { return nDim == 3 ? dx * dx * dx : dx * rowSpacing(); }

    /// Visit every lattice point in the box [lo, hi].
    template <class F> void forEachPoint(const Vector3& lo, const Vector3& hi, F&& visit) const
    {
        const double h = rowSpacing();
        auto firstIndex = [](double from, double o, double step) { return static_cast<long>(std::floor((from - o) / step - 0.5)); };
        auto lastIndex = [](double to, double o, double step) { return static_cast<long>(std::ceil((to - o) / step - 0.5)); };
        const long j0 = firstIndex(lo.y(), origin.y(), h), j1 = lastIndex(hi.y(), origin.y(), h);
        const long k0 = nDim == 3 ? firstIndex(lo.z(), origin.z(), dx) : 0;
        const long k1 = nDim == 3 ? lastIndex(hi.z(), origin.z(), dx) : 0;
        for (long k = k0; k <= k1; ++k) {
            for (long j = j0; j <= j1; ++j) {
                // Hexagonal rows alternate by half a spacing; j may be negative, so use a safe parity.
                const double shift = (type == "hexagonal" && (j % 2 + 2) % 2 == 1) ? 0.5 * dx : 0.0;
                const long i0 = firstIndex(lo.x() - shift, origin.x(), dx), i1 = lastIndex(hi.x() - shift, origin.x(), dx);
                for (long i = i0; i <= i1; ++i) {
                    Vector3 p(origin.x() + (i + 0.5) * dx + shift, origin.y() + (j + 0.5) * h,
                              nDim == 3 ? origin.z() + (k + 0.5) * dx : 0.0);
                    visit(p);
                }
            }
        }
    }
};

/// The faces of `region` normal to a lattice axis that miss the cells' faces. Along x a hexagonal
/// lattice's rows alternate by half a spacing, so no x-face fits them all; only y-faces are checked.
std::vector<LatticeMisfit> latticeMisfits(const Region& region, const Lattice& lattice)
{
    std::vector<LatticeMisfit> misfits;
    for (const AxisAlignedFace& face : region.axisAlignedFaces()) {
        if (lattice.type == "hexagonal" && face.axis == 0) continue;
        const double spacing = face.axis == 1 ? lattice.rowSpacing() : lattice.dx;
        const double cells = (face.coordinate - lattice.origin[face.axis]) / spacing;
        const double whole = std::round(cells);
        if (std::abs(cells - whole) <= latticeFitTolerance) continue;
        const double fittingCells = std::max(1.0, std::abs(whole));
        misfits.push_back({region.name(), face.name, face.axis, face.coordinate, cells - whole,
                           lattice.origin[face.axis] + whole * spacing,
                           std::abs(face.coordinate - lattice.origin[face.axis]) / fittingCells * lattice.dx / spacing});
    }
    return misfits;
}

} // namespace

ParticleCloud generateParticles(const Dictionary& dict, GenerationSummary* summary)
{
    const Dictionary& regionsDict = dict.subDict("regions");
    std::vector<std::unique_ptr<Region>> regions;
    for (const auto& name : regionsDict.keys()) {
        const Entry& e = regionsDict.entry(name);
        if (!e.isDictionary()) throw InputError(e.where, "regions: '" + name + "' must be a dictionary { type ...; }");
        regions.push_back(Region::create(name, *e.dict));
    }
    if (regions.empty()) throw InputError(regionsDict.where(), "regions: no region is defined");

    Lattice lattice;
    lattice.nDim = regions.front()->nDim();
    for (const auto& r : regions)
        if (r->nDim() != lattice.nDim)
            throw InputError(regionsDict.subDict(r->name()).where(),
                             "region '" + r->name() + "' is " + std::to_string(r->nDim()) + "D but region '" +
                                 regions.front()->name() + "' is " + std::to_string(lattice.nDim) + "D");
    if (dict.found("dimension")) {
        int d = dict.get<int>("dimension");
        if (d != lattice.nDim)
            throw InputError(dict.valueLocation("dimension"), "dimension " + std::to_string(d) + " but the regions are " +
                                                                 std::to_string(lattice.nDim) + "D");
    }
    lattice.dx = dict.get<double>("dx", Range::positive().meaning("(the lattice spacing, m)"));
    lattice.type = dict.getWordOrDefault("lattice", "square", {"square", "hexagonal", "cubic"});
    if (lattice.nDim == 3 && lattice.type == "hexagonal")
        throw InputError(dict.valueLocation("lattice"), "a hexagonal lattice is 2D only; 3D uses the simple cubic lattice");
    if (lattice.nDim == 2 && lattice.type == "cubic") lattice.type = "square";
    if (lattice.nDim == 3) lattice.type = "cubic";

    Vector3 lo = regions.front()->lower(), hi = regions.front()->upper();
    for (const auto& r : regions) {
        lo = lo.cwiseMin(r->lower());
        hi = hi.cwiseMax(r->upper());
    }
    lattice.origin = lo;
    if (dict.found("origin")) lattice.origin = readPoint(dict, "origin", lattice.nDim);

    // The particle count from the regions' measures before a point is made: a dx far too small
    // is refused with the numbers instead of filling the memory (overlapping regions counted
    // twice: an over-estimate). PeriSlide indexes neighbours in 32 bits.
    {
        double estimate = 0;
        for (const auto& r : regions) estimate += r->measure() / lattice.cellVolume();
        constexpr double bytesPerParticle = 128; // positions, volume, material, id, owner and the reordering's copies
        std::ostringstream count;
        count << std::setprecision(3) << estimate << " particles (the regions' " << (lattice.nDim == 2 ? "area" : "volume") << " / dx^"
              << lattice.nDim << " at dx = " << formatNumber(lattice.dx) << ")";
        requireMemory(estimate * bytesPerParticle, count.str() + " x " + formatNumber(bytesPerParticle) + " B", dict.valueLocation("dx"),
                      "a larger dx");
        if (!(estimate < 0x1p31))
            throw InputError(dict.valueLocation("dx"), "about " + count.str() + ": more than the 2^31 particles PeriSlide indexes (a larger dx)");
    }

    ParticleCloud cloud;
    cloud.nDim = lattice.nDim;
    cloud.dx = lattice.dx;
    cloud.lattice = lattice.type;
    std::map<std::string, label> materialTag;
    std::vector<label> regionTag(regions.size());
    for (std::size_t r = 0; r < regions.size(); ++r) {
        const std::string& m = regions[r]->material();
        if (!materialTag.count(m)) {
            materialTag[m] = static_cast<label>(cloud.materialNames.size());
            cloud.materialNames.push_back(m);
        }
        regionTag[r] = materialTag[m];
    }

    std::vector<std::size_t> ownerRegion;
    lattice.forEachPoint(lo, hi, [&](const Vector3& p) {
        for (std::size_t r = 0; r < regions.size(); ++r) {
            if (regions[r]->contains(p)) {
                cloud.positions.push_back(p);
                ownerRegion.push_back(r);
                return;
            }
        }
    });

    // In memory column by column along the longest side (ParticleOrdering: neighbours close in
    // index, a short cut between the threads' ranges); the regions' order of precedence is kept.
    {
        const std::vector<std::size_t> order = bandwidthReducingOrder(cloud);
        cloud.positions = permuted(cloud.positions, order);
        ownerRegion = permuted(ownerRegion, order);
    }

    // Volumes: each region's measure shared by its particles (eq. the paper's V^B), so that the
    // total mass is right whatever the lattice does at sloping edges.
    std::vector<std::size_t> count(regions.size(), 0);
    for (std::size_t r : ownerRegion) ++count[r];
    for (std::size_t r = 0; r < regions.size(); ++r)
        if (count[r] == 0)
            throw InputError(regionsDict.subDict(regions[r]->name()).where(),
                             "region '" + regions[r]->name() + "' holds no lattice point at dx = " + formatNumber(lattice.dx) +
                                 " (is it smaller than dx, or hidden behind an earlier region?)");
    cloud.volumes.resize(cloud.positions.size());
    cloud.material.resize(cloud.positions.size());
    cloud.globalId.resize(cloud.positions.size());
    for (std::size_t i = 0; i < cloud.positions.size(); ++i) {
        const std::size_t r = ownerRegion[i];
        cloud.volumes[i] = regions[r]->measure() / static_cast<double>(count[r]);
        cloud.material[i] = regionTag[r];
        cloud.globalId[i] = static_cast<label>(i);
    }

    if (summary) {
        summary->regions.clear();
        for (std::size_t r = 0; r < regions.size(); ++r)
            summary->regions.push_back({regions[r]->name(), regions[r]->material(), count[r], regions[r]->measure(), lattice.cellVolume()});
        summary->misfits.clear();
        for (const auto& r : regions)
            for (const LatticeMisfit& m : latticeMisfits(*r, lattice)) summary->misfits.push_back(m);
    }

    if (dict.found("sets")) {
        const Dictionary& setsDict = dict.subDict("sets");
        std::map<std::string, const Region*> byName;
        for (const auto& r : regions) byName[r->name()] = r.get();
        SelectorContext context{lattice.nDim, &byName, cloud.materialNames};
        for (const auto& name : setsDict.keys()) {
            const Entry& e = setsDict.entry(name);
            if (!e.isDictionary()) throw InputError(e.where, "sets: '" + name + "' must be a dictionary { type ...; }");
            auto selector = ParticleSelector::create(*e.dict, context);
            cloud.sets[name] = selector->select(cloud);
            if (cloud.sets[name].empty())
                throw InputError(e.where, "the set '" + name + "' selects no particle; check its geometry against the regions");
        }
    }
    return cloud;
}

void printCloudSummary(std::ostream& os, const ParticleCloud& cloud, const GenerationSummary& summary)
{
    auto [lo, hi] = cloud.boundingBox();
    const char* measureName = cloud.nDim == 2 ? "area" : "volume";
    os << "Particles       : " << cloud.size() << " (" << cloud.nDim << "D, " << cloud.lattice << " lattice, dx = " << cloud.dx << ")\n";
    os << "Bounding box    : (" << lo.x() << ' ' << lo.y();
    if (cloud.nDim == 3) os << ' ' << lo.z();
    os << ") (" << hi.x() << ' ' << hi.y();
    if (cloud.nDim == 3) os << ' ' << hi.z();
    os << ")\n";
    os << "Total " << measureName << (cloud.nDim == 2 ? "      : " : "    : ") << std::setprecision(10) << cloud.totalVolume()
       << std::setprecision(6) << (cloud.nDim == 2 ? " m^2" : " m^3") << "\n";
    os << "Regions:\n";
    for (const auto& r : summary.regions) {
        os << "    " << std::left << std::setw(16) << r.name << " material " << std::setw(12) << r.material << std::right
           << std::setw(8) << r.particles << " particles, " << measureName << ' ' << r.measure << ", volume/particle "
           << r.measure / static_cast<double>(r.particles) << " (lattice cell " << r.nominalVolume << ")\n";
    }
    for (const LatticeMisfit& m : summary.misfits) {
        const char axis = "xyz"[m.axis];
        os << "Warning: region '" << m.region << "' " << m.face << " (" << axis << " = " << m.coordinate << ") lies "
           << std::abs(m.offset) << " of a lattice spacing off the cells' faces: the particles' cells end at " << axis << " = "
           << m.cellsEndAt << " instead, " << std::abs(m.coordinate - m.cellsEndAt) << " m from it. dx = " << m.fittingDx << " fits it (or an origin that does).\n";
    }
    os << "Sets:\n";
    if (cloud.sets.empty()) os << "    (none)\n";
    for (const auto& [name, members] : cloud.sets) os << "    " << std::left << std::setw(16) << name << std::right << std::setw(8) << members.size() << " particles\n";
    os << std::left;
}

} // namespace periSlide
