// renumberParticles: constant/particles/ and every per-particle field of 0/ in the order
// blockParticles writes (particles/ParticleOrdering: column by column along the longest side of
// the bounding box), for a particle cloud made elsewhere; OpenFOAM's renumberMesh for particles.
// Neighbours close in memory make pdFoam faster, on two threads most.

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/Error.hpp"
#include "particles/ParticleCloud.hpp"
#include "particles/ParticleOrdering.hpp"
#include "peridynamics/Families.hpp"

#include <iostream>
#include <variant>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {

using AnyField = std::variant<std::vector<double>, std::vector<label>, std::vector<Vector3>, std::vector<SymmTensor>>;

AnyField readParticleField(const fs::path& path)
{
    const std::string cls = fieldClass(path);
    if (cls == "scalarField") return readField<double>(path);
    if (cls == "labelField") return readField<label>(path);
    if (cls == "vectorField") return readField<Vector3>(path);
    if (cls == "symmTensorField") return readField<SymmTensor>(path);
    throw IOError(path.string(), "class '" + cls + "' is not a per-particle field (scalarField, labelField, vectorField or "
                                 "symmTensorField); move it out of 0/ to renumber the particles");
}

// How far in memory the families reach: the largest |A - B| of a bond A-B within 3 dx.
std::size_t indexBandwidth(const ParticleCloud& cloud)
{
    const Families families = buildFamilies(cloud.positions, cloud.nDim, 3 * cloud.dx);
    std::size_t widest = 0;
    for (std::size_t A = 0; A < families.nParticles(); ++A)
        for (std::int64_t b = families.offsets[A]; b < families.offsets[A + 1]; ++b) {
            const auto B = static_cast<std::size_t>(families.neighbours[b]);
            widest = std::max(widest, B > A ? B - A : A - B);
        }
    return widest;
}

} // namespace

int main(int argc, char** argv)
{
    return runApplication("renumberParticles", [&] {
        ArgumentParser args("renumberParticles",
                            "Put the particles of constant/particles/ and every per-particle field of 0/ in the order\n"
                            "blockParticles writes: column by column along the longest side of the bounding box, so\n"
                            "that a particle's neighbours lie close to it in memory (pdFoam runs faster). Run it before\n"
                            "pdFoam: a case with results in other time directories is refused.");
        args.parse(argc, argv);
        args.printBanner(std::cout);

        const Case c(args.casePath());
        for (const TimeDirectory& t : c.times())
            if (t.value != 0.0)
                throw IOError(c.timePath(t.name).string(), "holds results of a run, whose per-bond restart state cannot be "
                                                           "renumbered: renumber the particles before running pdFoam");
        const ParticleCloud cloud = readParticleCloud(c);
        if (inBandwidthReducingOrder(cloud)) {
            std::cout << "The " << cloud.size() << " particles are in order already: nothing written\nEnd\n";
            return 0;
        }

        const std::vector<std::size_t> order = bandwidthReducingOrder(cloud.positions, cloud.nDim, cloud.dx);
        const ParticleCloud renumbered = reorderedCloud(cloud, order);
        if (cloud.dx > 0)
            std::cout << "Neighbours within 3 dx up to " << indexBandwidth(cloud) << " indices apart; renumbered "
                      << indexBandwidth(renumbered) << "\n";

        // Everything read and checked before anything is written.
        std::vector<std::pair<fs::path, AnyField>> fields;
        if (fs::is_directory(c.timePath("0")))
            for (const auto& entry : fs::directory_iterator(c.timePath("0"))) {
                if (!entry.is_regular_file() || entry.path().filename().string().front() == '.') continue;
                AnyField values = readParticleField(entry.path());
                const std::size_t n = std::visit([](const auto& v) { return v.size(); }, values);
                if (n != cloud.size())
                    throw IOError(entry.path().string(), std::to_string(n) + " values, expected one per particle (" +
                                                             std::to_string(cloud.size()) + ")");
                fields.emplace_back(entry.path(), std::move(values));
            }

        FieldWriteOptions options = c.outputSettings().fieldOptions("0");
        options.precision = 17; // every value kept exactly
        for (auto& [path, values] : fields) {
            std::visit(
                [&](auto& v) {
                    auto permuted = v;
                    for (std::size_t k = 0; k < order.size(); ++k) permuted[k] = v[order[k]];
                    writeField(path, permuted, options);
                },
                values);
            std::cout << "Wrote " << path.string() << "\n";
        }
        writeParticleCloud(c, renumbered);
        std::cout << "Wrote " << c.particlesPath().string() << "/ (" << cloud.size() << " particles renumbered; globalId "
                  << "kept with each particle)\nEnd\n";
        return 0;
    });
}
