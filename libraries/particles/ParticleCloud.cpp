#include "particles/ParticleCloud.hpp"

#include <algorithm>
#include <limits>

namespace periSlide {

double ParticleCloud::totalVolume() const
{
    double v = 0;
    for (double x : volumes) v += x;
    return v;
}

std::pair<Vector3, Vector3> ParticleCloud::boundingBox() const
{
    Vector3 lo = Vector3::Constant(std::numeric_limits<double>::max());
    Vector3 hi = Vector3::Constant(std::numeric_limits<double>::lowest());
    for (const auto& p : positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    if (positions.empty()) lo = hi = Vector3::Zero();
    return {lo, hi};
}

std::pair<Vector3, Vector3> ParticleCloud::cellsExtent() const
{
    auto [lo, hi] = boundingBox();
    if (positions.empty()) return {lo, hi};
    const double cell = dx > 0 ? dx : std::pow(totalVolume() / static_cast<double>(size()), 1.0 / nDim);
    Vector3 half = Vector3::Constant(cell / 2);
    half[1] = latticeRowSpacing(lattice == "hexagonal", cell) / 2;
    if (nDim == 2) half[2] = 0;
    return {lo - half, hi + half};
}

const std::vector<label>& ParticleCloud::set(const std::string& name) const
{
    auto it = sets.find(name);
    if (it != sets.end()) return it->second;
    std::string msg = "no particle set '" + name + "'; the sets are:";
    for (const auto& [n, s] : sets) msg += " " + n;
    if (sets.empty()) msg += " (none)";
    throw Error(msg);
}

void writeParticleCloud(const Case& c, const ParticleCloud& cloud)
{
    namespace fs = std::filesystem;
    const fs::path dir = c.particlesPath();
    const OutputSettings out = c.outputSettings();
    // Positions and volumes are the reference configuration for every later step: write them
    // in full precision whatever writePrecision says, so that nothing downstream sees rounding.
    FieldWriteOptions exact = out.fieldOptions("constant/particles");
    exact.precision = 17;

    writeField(dir / "positions", cloud.positions, exact);
    writeField(dir / "volume", cloud.volumes, exact);
    writeField(dir / "material", cloud.material, exact);
    writeField(dir / "globalId", cloud.globalId, exact);

    std::error_code ec;
    if (fs::is_directory(dir / "sets"))
        for (const auto& f : fs::directory_iterator(dir / "sets"))
            if (!cloud.sets.count(f.path().filename().string())) fs::remove(f.path(), ec);
    for (const auto& [name, members] : cloud.sets) {
        FieldWriteOptions o = exact;
        o.location = "constant/particles/sets";
        writeField(dir / "sets" / name, members, o);
    }

    Dictionary props("cloudProperties");
    props.setValue("nDim", cloud.nDim);
    props.setValue("nParticles", static_cast<label>(cloud.size()));
    props.setValue("dx", cloud.dx);
    props.setValue("lattice", cloud.lattice);
    props.setValue("totalVolume", cloud.totalVolume());
    auto [lo, hi] = cloud.boundingBox();
    props.set("boundingBox", {ValueConverter<Vector3>::to(lo), ValueConverter<Vector3>::to(hi)});
    props.setValue("materials", cloud.materialNames);
    std::vector<std::string> setNames;
    for (const auto& [name, members] : cloud.sets) setNames.push_back(name);
    props.setValue("sets", setNames);
    FoamFileHeader h;
    h.location = "constant/particles";
    // Written last: a cloud whose cloudProperties exists is complete.
    writeDictionaryFile(dir / "cloudProperties", props, h);
}

ParticleCloud readParticleCloud(const Case& c)
{
    namespace fs = std::filesystem;
    const fs::path dir = c.particlesPath();
    if (!fs::exists(dir / "cloudProperties"))
        throw IOError((dir / "cloudProperties").string(), "no particles in this case (run blockParticles first)");
    Dictionary props = readDictionaryFile(dir / "cloudProperties");
    ParticleCloud cloud;
    cloud.nDim = props.get<int>("nDim");
    if (cloud.nDim != 2 && cloud.nDim != 3)
        throw InputError(props.valueLocation("nDim"), "nDim must be 2 or 3");
    cloud.dx = props.get<double>("dx", Range::positive().meaning("(m)"));
    cloud.lattice = props.getOrDefault<std::string>("lattice", "square");
    cloud.materialNames = props.getOrDefault<std::vector<std::string>>("materials", {});
    const auto n = props.get<label>("nParticles", Range::nonNegative());

    cloud.positions = readField<Vector3>(dir / "positions");
    cloud.volumes = readField<double>(dir / "volume");
    cloud.material = readField<label>(dir / "material");
    cloud.globalId = fs::exists(dir / "globalId") ? readField<label>(dir / "globalId") : std::vector<label>();
    if (cloud.globalId.empty())
        for (label i = 0; i < n; ++i) cloud.globalId.push_back(i);

    auto checkSize = [&](std::size_t size, const char* file) {
        if (static_cast<label>(size) != n)
            throw IOError((dir / file).string(), "holds " + std::to_string(size) + " values, but cloudProperties says nParticles " +
                                                     std::to_string(n) + " (rerun blockParticles)");
    };
    checkSize(cloud.positions.size(), "positions");
    checkSize(cloud.volumes.size(), "volume");
    checkSize(cloud.material.size(), "material");
    checkSize(cloud.globalId.size(), "globalId");
    // A particle's volume is its mass over the density: one of zero or below would weigh nothing or
    // pull the wrong way.
    for (std::size_t i = 0; i < cloud.volumes.size(); ++i)
        if (!(cloud.volumes[i] > 0))
            throw IOError((dir / "volume").string(), "entry " + std::to_string(i) + " (counting from 0) of the " + std::to_string(cloud.volumes.size()) +
                                                         " volumes is " + formatNumber(cloud.volumes[i]) + ": every particle volume must be positive");
    for (std::size_t i = 0; i < cloud.material.size(); ++i)
        if (cloud.material[i] < 0 || (!cloud.materialNames.empty() && cloud.material[i] >= static_cast<label>(cloud.materialNames.size())))
            throw IOError((dir / "material").string(), "entry " + std::to_string(i) + " (counting from 0) is material " +
                                                           std::to_string(cloud.material[i]) + ", not one of the " +
                                                           std::to_string(cloud.materialNames.size()) + " materials of cloudProperties");

    for (const auto& name : props.getOrDefault<std::vector<std::string>>("sets", {})) {
        auto members = readField<label>(dir / "sets" / name);
        for (label m : members)
            if (m < 0 || m >= n)
                throw IOError((dir / "sets" / name).string(), "particle index " + std::to_string(m) + " is out of range");
        cloud.sets[name] = std::move(members);
    }
    props.markUsed("totalVolume");
    props.markUsed("boundingBox");
    return cloud;
}

} // namespace periSlide
