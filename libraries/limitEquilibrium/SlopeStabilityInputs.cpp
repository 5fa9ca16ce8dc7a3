#include "limitEquilibrium/SlopeStabilityInputs.hpp"

#include "core/Field.hpp"
#include "particles/Polygon.hpp"
#include "particles/Region.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace periSlide {

namespace fs = std::filesystem;

namespace {

bool same(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

std::string surfaceText(const std::vector<Eigen::Vector2d>& s)
{
    std::ostringstream os;
    os << '(';
    for (std::size_t i = 0; i < s.size(); ++i) os << (i ? " (" : "(") << s[i].x() << ' ' << s[i].y() << ')';
    os << ')';
    return os.str();
}

/// The largest |y_a(x) - y_b(x)| over the x both profiles cover, at the vertices of both (where the
/// difference of two polylines is largest), and where.
std::pair<double, double> largestDifference(const GroundProfile& a, const GroundProfile& b)
{
    const double lo = std::max(a.xMin(), b.xMin()), hi = std::min(a.xMax(), b.xMax());
    std::pair<double, double> worst{0, lo};
    for (const auto* p : {&a, &b})
        for (const auto& q : p->surface()) {
            if (q.x() < lo || q.x() > hi) continue;
            const double d = std::abs(a.surfaceHeight(q.x()) - b.surfaceHeight(q.x()));
            if (d > worst.first) worst = {d, q.x()};
        }
    return worst;
}

struct Ground {
    std::optional<GroundProfile> profile;
    std::string source;
};

Ground readGround(const Dictionary& dict, const fs::path& caseRoot, std::ostream& log)
{
    const fs::path bpFile = caseRoot / "system" / "blockParticlesDict";
    const std::string bpName = "system/blockParticlesDict";
    std::optional<GroundProfile> body;
    if (fs::exists(bpFile)) {
        try {
            body = groundOfBlockParticlesDict(readDictionaryFile(bpFile));
        } catch (const InputError& e) {
            // Only an error where the regions are the ground's only source.
            if (!dict.found("surface")) throw;
            log << "Note: the surface of slopeStabilityDict is not compared with " << bpName << ": " << e.what() << "\n";
        }
    }

    if (!dict.found("surface")) {
        if (!body)
            throw InputError(dict.where(), "no ground surface: the case has no " + bpName +
                                               " to take it from; give surface ((x y) ...) and baseLevel");
        double base = body->baseLevel();
        std::string baseSource = "its lowest point";
        if (dict.found("baseLevel")) {
            const double b = dict.get<double>("baseLevel");
            if (!same(b, base))
                log << "--> WARNING: " << dict.valueLocation("baseLevel").str() << ": baseLevel " << b << " differs from the lowest point y = "
                    << base << " of the regions of " << bpName << " (the particle model's base); slopeStability uses " << b << "\n";
            base = b;
            baseSource = dict.valueLocation("baseLevel").str();
        }
        Ground g;
        try {
            g.profile.emplace(body->surface(), base);
        } catch (const Error& e) {
            throw InputError(dict.valueLocation("baseLevel"), e.what());
        }
        g.source = "ground surface " + surfaceText(g.profile->surface()) + " from " + bpName + " (the upper boundary of its regions), firm base y = " +
                   formatNumber(base) + " (" + baseSource + ")";
        return g;
    }

    // Explicit: it wins; where the case has a blockParticlesDict, say where the two disagree.
    const auto surface = dict.get<std::vector<Eigen::Vector2d>>("surface");
    double base = 0;
    std::string baseSource;
    if (dict.found("baseLevel")) {
        base = dict.get<double>("baseLevel");
        baseSource = dict.valueLocation("baseLevel").str();
    } else if (body) {
        base = body->baseLevel();
        baseSource = "the lowest point of the regions of " + bpName;
    } else {
        throw InputError(dict.valueLocation("surface"), "surface given without baseLevel, and no " + bpName + " to take the base from");
    }
    Ground g;
    try {
        g.profile.emplace(surface, base);
    } catch (const InputError&) {
        throw;
    } catch (const Error& e) {
        throw InputError(dict.valueLocation("surface"), e.what());
    }
    if (body) {
        const auto [d, x] = largestDifference(*g.profile, *body);
        const double scale = std::max(1.0, body->yMax() - body->baseLevel());
        if (d > 1e-9 * scale)
            log << "--> WARNING: " << dict.valueLocation("surface").str() << ": surface differs from the upper boundary "
                << surfaceText(body->surface()) << " of the regions of " << bpName << " by up to " << d << " m (at x = " << x
                << "); slopeStability uses the surface of slopeStabilityDict, the particle model the regions\n";
        if (g.profile->xMin() < body->xMin() - 1e-9 * scale || g.profile->xMax() > body->xMax() + 1e-9 * scale)
            log << "Note: the surface (x from " << g.profile->xMin() << " to " << g.profile->xMax() << ") reaches beyond the regions of "
                << bpName << " (x from " << body->xMin() << " to " << body->xMax() << ")\n";
        if (dict.found("baseLevel") && !same(base, body->baseLevel()))
            log << "--> WARNING: " << dict.valueLocation("baseLevel").str() << ": baseLevel " << base << " differs from the lowest point y = "
                << body->baseLevel() << " of the regions of " << bpName << "\n";
    }
    g.source = "ground surface " + surfaceText(surface) + " from " + dict.valueLocation("surface").str() + ", firm base y = " +
               formatNumber(base) + " (" + baseSource + ")";
    return g;
}

/// One soil value: the override of slopeStabilityDict's soil { } where given, else the case file's.
struct Sourced {
    double value = 0;
    std::string source;
};

Sourced soilValue(const Dictionary* soil, const std::string& key, const Dictionary* materials, const std::string& materialKey,
                  const std::string& materialsName, const std::string& units, const Range& range, std::ostream& log, const Dictionary& dict)
{
    const bool inCase = materials && materials->found(materialKey);
    if (soil && soil->found(key)) {
        const double v = soil->get<double>(key, range);
        if (inCase) {
            const double m = materials->get<double>(materialKey, range);
            if (!same(v, m))
                log << "--> WARNING: " << soil->valueLocation(key).str() << ": soil/" << key << " " << v << " " << units << " differs from "
                    << materials->valueLocation(materialKey).str() << ": " << materialKey << " " << m << " " << units
                    << "; the limit equilibrium uses " << v << ", the particle model " << m << "\n";
        }
        return {v, soil->valueLocation(key).str()};
    }
    if (!inCase)
        throw InputError(soil ? soil->where() : dict.where(),
                         "no " + key + ": " + materialsName + (materials ? " has no '" + materialKey + "'" : " does not exist") +
                             "; give it in slopeStabilityDict as soil { " + key + " ...; }");
    return {materials->get<double>(materialKey, range), materials->valueLocation(materialKey).str()};
}

Sourced gravity(const Dictionary* soil, const fs::path& caseRoot)
{
    const fs::path file = caseRoot / "constant" / "g";
    std::optional<Sourced> fromCase;
    if (fs::exists(file)) {
        const Dictionary d = readDictionaryFile(file);
        const Eigen::Vector3d v = d.get<Eigen::Vector3d>("value");
        if (!(v.norm() > 0)) throw InputError(d.valueLocation("value"), "g must not be zero");
        if (std::abs(v.x()) > 1e-12 * v.norm() || !(v.y() < 0))
            throw InputError(d.valueLocation("value"), "slopeStability takes gravity along -y (the 2D section x-y), got (" + formatNumber(v.x()) +
                                                           " " + formatNumber(v.y()) + " " + formatNumber(v.z()) + ")");
        fromCase = Sourced{v.norm(), d.valueLocation("value").str()};
    }
    if (soil && soil->found("g")) {
        const double g = soil->get<double>("g", Range::positive().meaning("(m/s^2)"));
        if (fromCase && !same(g, fromCase->value))
            throw InputError(soil->valueLocation("g"), "soil/g " + formatNumber(g) + " m/s^2 differs from |g| = " + formatNumber(fromCase->value) +
                                                           " m/s^2 of " + fromCase->source +
                                                           " (the particle model's): the slope's weight must be the same; remove soil/g");
        return {g, soil->valueLocation("g").str()};
    }
    if (fromCase) return *fromCase;
    return {9.81, "the default: the case has no constant/g"};
}

CircleSearch readSearch(const Dictionary* d, const GroundProfile& ground, std::ostream& log)
{
    CircleSearch s;
    const double h = ground.yMax() - ground.baseLevel();
    if (d && d->found("centreMin") != d->found("centreMax"))
        throw InputError(d->where(), "search: give both centreMin and centreMax, or neither (a box above the ground)");
    if (d && d->found("centreMin")) {
        s.centreMin = d->get<Eigen::Vector2d>("centreMin");
        s.centreMax = d->get<Eigen::Vector2d>("centreMax");
        if (!(s.centreMax.x() >= s.centreMin.x() && s.centreMax.y() >= s.centreMin.y()))
            throw InputError(d->valueLocation("centreMax"), "search: centreMax must not be below or left of centreMin");
        // Centres inside the soil: the box was left where it was when the slope was raised or moved.
        double top = -1e300;
        for (const auto& p : ground.surface())
            if (p.x() >= s.centreMin.x() && p.x() <= s.centreMax.x()) top = std::max(top, p.y());
        for (double x : {s.centreMin.x(), s.centreMax.x()})
            if (x >= ground.xMin() && x <= ground.xMax()) top = std::max(top, ground.surfaceHeight(x));
        if (s.centreMin.y() <= top)
            log << "--> WARNING: " << d->valueLocation("centreMin").str() << ": the box of trial centres reaches down to y = "
                << s.centreMin.y() << ", into the ground (its surface is up to y = " << top
                << " over the box's x): centres belong above the slope\n";
    } else {
        // The default box: over the ground's width, from a tenth of the slope's height (top - base)
        // above its highest point to three heights above it. (One height wider at each end found
        // worse circles on the tutorials' slopes: the search refines only around the grid's best.)
        s.centreMin = {ground.xMin(), ground.yMax() + 0.1 * h};
        s.centreMax = {ground.xMax(), ground.yMax() + 3 * h};
        log << "Search box of trial centres (default: over the ground's width, 0.1 to 3 heights above its top): (" << s.centreMin.x() << ' '
            << s.centreMin.y() << ") to (" << s.centreMax.x() << ' ' << s.centreMax.y() << ")\n";
    }
    if (d) {
        const auto n = d->getOrDefault<Eigen::Vector2i>("nCentres", Eigen::Vector2i(20, 20), Range::inRange(1, 10000));
        s.nx = n.x();
        s.ny = n.y();
        s.nRadii = d->getOrDefault<int>("nRadii", 20, Range::inRange(1, 10000));
        s.nSlices = d->getOrDefault<int>("slices", 50, Range::inRange(4, 100000));
        s.minimumDepth = d->getOrDefault<double>("minimumDepth", 0.1, Range::nonNegative().meaning("(m)"));
    }
    return s;
}

void noteStrengthFields(const fs::path& caseRoot, double cohesion, std::ostream& log)
{
    for (const char* name : {"cohesion", "frictionAngle"}) {
        const fs::path file = caseRoot / "0" / name;
        if (!fs::exists(file)) continue;
        const std::vector<double> v = readField<double>(file);
        if (v.empty()) continue;
        double sum = 0;
        for (double x : v) sum += x;
        log << "Note: 0/" << name << " (a per-particle field, mean " << sum / static_cast<double>(v.size()) << " over " << v.size()
            << " particles) is not used: Bishop's method takes the uniform strength above"
            << (std::string(name) == "cohesion" ? " (c' = " + formatNumber(cohesion) + " Pa)" : std::string()) << "\n";
    }
}

} // namespace

GroundProfile groundOfBlockParticlesDict(const Dictionary& bp)
{
    const Dictionary& regions = bp.subDict("regions");
    std::vector<std::vector<Eigen::Vector2d>> polygons;
    for (const auto& name : regions.keys()) {
        const Entry& e = regions.entry(name);
        if (!e.isDictionary()) throw InputError(e.where, "regions: '" + name + "' must be a dictionary { type ...; }");
        const auto region = Region::create(name, *e.dict);
        if (region->nDim() != 2)
            throw InputError(e.where, "slopeStability is 2D: region '" + name + "' is 3D; give surface and baseLevel in slopeStabilityDict");
        if (const Polygon* p = region->polygon()) {
            polygons.push_back(p->vertices());
        } else {
            const Vector3 lo = region->lower(), hi = region->upper();
            polygons.push_back({{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}});
        }
    }
    bp.markAllUsed();
    try {
        return GroundProfile::ofPolygons(polygons);
    } catch (const InputError&) {
        throw;
    } catch (const Error& e) {
        throw InputError(regions.where(), std::string(e.what()) + "; give surface ((x y) ...) and baseLevel in slopeStabilityDict");
    }
}

SlopeStabilityInputs readSlopeStabilityInputs(const Dictionary& dict, const fs::path& caseRoot, std::ostream& log)
{
    const Ground ground = readGround(dict, caseRoot, log);

    const fs::path materialsFile = caseRoot / "constant" / "materialProperties";
    std::optional<Dictionary> materials;
    if (fs::exists(materialsFile)) materials = readDictionaryFile(materialsFile);
    const Dictionary* soil = dict.found("soil") ? &dict.subDict("soil") : nullptr;
    const Dictionary* m = materials ? &*materials : nullptr;
    const std::string mName = "constant/materialProperties";
    // Bishop's method needs tan(phi') finite and a slope that weighs something; phi' = 0 is a
    // purely cohesive (undrained) soil.
    const Sourced c = soilValue(soil, "cohesion", m, "cohesion", mName, "Pa", Range::nonNegative().meaning("(Pa)"), log, dict);
    const Sourced phi = soilValue(soil, "frictionAngle", m, "frictionAngle", mName, "deg", Range::inRange(0, 90).openAbove().meaning("(degrees)"), log, dict);
    const Sourced rho = soilValue(soil, "density", m, "rho", mName, "kg/m^3", Range::positive().meaning("(kg/m^3)"), log, dict);
    const Sourced g = gravity(soil, caseRoot);

    SoilStrength strength;
    strength.cohesion = c.value;
    strength.frictionAngle = phi.value * std::acos(-1.0) / 180.0;
    strength.unitWeight = rho.value * g.value;
    const CircleSearch search = readSearch(dict.found("search") ? &dict.subDict("search") : nullptr, *ground.profile, log);

    log << "Read the " << ground.source << "\n"
        << "Soil: c' = " << c.value << " Pa (" << c.source << "), phi' = " << phi.value << " deg (" << phi.source << "), rho = " << rho.value
        << " kg/m^3 (" << rho.source << "), g = " << g.value << " m/s^2 (" << g.source << "): gamma = " << strength.unitWeight << " N/m^3\n";
    noteStrengthFields(caseRoot, c.value, log);
    return SlopeStabilityInputs{*ground.profile, strength, rho.value, g.value, search};
}

} // namespace periSlide
