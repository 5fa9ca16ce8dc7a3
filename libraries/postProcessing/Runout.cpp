#include "postProcessing/Runout.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace periSlide {

RunoutDefinition RunoutDefinition::read(const Dictionary& dict, int nDim, double dx)
{
    RunoutDefinition def;
    const std::string method = dict.getWordOrDefault("method", "toeAdvance", {"toeAdvance", "maxHorizontalDisplacement"});
    def.method = method == "toeAdvance" ? Method::toeAdvance : Method::maxHorizontalDisplacement;
    def.up = nDim == 2 ? Vector3::UnitY() : Vector3::UnitZ();
    def.direction = dict.getOrDefault<Vector3>("direction", Vector3::UnitX());
    def.up = dict.getOrDefault<Vector3>("up", def.up);
    if (def.direction.norm() == 0 || def.up.norm() == 0)
        throw InputError(dict.where(), "computeRunoutDict: direction and up must not be zero vectors");
    def.direction.normalize();
    def.up.normalize();
    if (std::abs(def.direction.dot(def.up)) > 1e-9)
        throw InputError(dict.found("direction") ? dict.valueLocation("direction") : dict.where(),
                         "the run-out direction must be horizontal (perpendicular to up)");
    def.percentile = dict.getOrDefault<double>("percentile", def.method == Method::toeAdvance ? 99.0 : 100.0, Range::inRange(0, 100));
    def.groundLevel = dict.getOrDefault<double>("groundLevel", 0.0);
    // Default band: two lattice rows, enough to hold the particles that touch the ground.
    def.frontBand = dict.getOrDefault<double>("frontBand", 2.0 * dx, Range::positive().meaning("(m)"));
    return def;
}

std::string RunoutDefinition::methodName() const
{
    return method == Method::toeAdvance ? "toeAdvance" : "maxHorizontalDisplacement";
}

std::string RunoutDefinition::describe() const
{
    std::ostringstream os;
    if (method == Method::toeAdvance)
        os << "toeAdvance: advance of the " << percentile << "th percentile of x.e of the particles within " << frontBand
           << " m of the ground (level " << groundLevel << "), e = (" << direction.transpose() << ")";
    else
        os << "maxHorizontalDisplacement: " << percentile << "th percentile of D.e over all particles, e = ("
           << direction.transpose() << ")";
    return os.str();
}

double percentile(std::vector<double> values, double p)
{
    if (values.empty()) throw Error("percentile of an empty set");
    std::sort(values.begin(), values.end());
    const double rank = p / 100.0 * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(rank));
    const auto hi = std::min(lo + 1, values.size() - 1);
    const double w = rank - static_cast<double>(lo);
    return (1.0 - w) * values[lo] + w * values[hi];
}

namespace {

std::vector<double> frontCoordinates(const std::vector<Vector3>& reference, const std::vector<Vector3>* displacement,
                                     const RunoutDefinition& d)
{
    std::vector<double> xs;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        const Vector3 x = displacement ? Vector3(reference[i] + (*displacement)[i]) : reference[i];
        if (x.dot(d.up) - d.groundLevel <= d.frontBand) xs.push_back(x.dot(d.direction));
    }
    return xs;
}

} // namespace

double runoutDistance(const std::vector<Vector3>& reference, const std::vector<Vector3>& displacement,
                      const RunoutDefinition& d)
{
    if (reference.size() != displacement.size())
        throw Error("run-out: " + std::to_string(displacement.size()) + " displacements for " +
                    std::to_string(reference.size()) + " particles");
    if (d.method == RunoutDefinition::Method::maxHorizontalDisplacement) {
        std::vector<double> h(displacement.size());
        for (std::size_t i = 0; i < h.size(); ++i) h[i] = displacement[i].dot(d.direction);
        return percentile(std::move(h), d.percentile);
    }
    auto before = frontCoordinates(reference, nullptr, d);
    auto now = frontCoordinates(reference, &displacement, d);
    if (before.empty())
        throw Error("run-out: no particle lies within frontBand = " + formatNumber(d.frontBand) +
                    " m of the ground in the reference configuration (check groundLevel)");
    if (now.empty()) return 0.0; // nothing near the ground any more: no front to follow
    return percentile(std::move(now), d.percentile) - percentile(std::move(before), d.percentile);
}

} // namespace periSlide
