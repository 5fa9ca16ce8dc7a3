// renumberParticles: constant/particles/ and every per-particle field of 0/ in the order
// blockParticles writes (particles/ParticleOrdering: column by column along the longest side of
// the bounding box), for a particle cloud made elsewhere; OpenFOAM's renumberMesh for particles.
// Neighbours close in memory make pdFoam faster, on two threads most.

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "particles/ParticleCloud.hpp"
#include "particles/ParticleOrdering.hpp"
#include "peridynamics/Families.hpp"

#include <algorithm>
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

// The renumbered files are written into a staging folder first and only then renamed into place,
// constant/particles/cloudProperties last; the folder's `complete` file says that everything is
// staged. A run stopped while staging leaves the case as it was (the next run starts again); one
// stopped while renaming is finished by the next run (otherwise the fields already moved would be
// renumbered a second time).
const char* const stagingName = ".renumberParticles";

// Renames the staged files into the case (the 0/ fields, then constant/particles/ with sets/,
// cloudProperties last) and removes the staging folder.
void moveStagedFiles(const fs::path& staging, const fs::path& caseRoot)
{
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(staging))
        if (entry.is_regular_file() && entry.path().filename() != "complete") files.push_back(fs::relative(entry.path(), staging));
    std::stable_partition(files.begin(), files.end(), [](const fs::path& f) { return *f.begin() == "0"; });
    std::stable_partition(files.begin(), files.end(), [](const fs::path& f) { return f.filename() != "cloudProperties"; });
    for (const fs::path& f : files) {
        fs::create_directories((caseRoot / f).parent_path());
        fs::rename(staging / f, caseRoot / f);
        std::cout << "Wrote " << (caseRoot / f).string() << "\n";
    }
    fs::remove_all(staging);
}

} // namespace

int main(int argc, char** argv)
{
    return runApplication("renumberParticles", [&] {
        ArgumentParser args("renumberParticles",
                            "Put the particles of constant/particles/ and every per-particle field of 0/ in the order\n"
                            "blockParticles writes: column by column along the longest side of the bounding box, so\n"
                            "that a particle's neighbours lie close to it in memory (pdFoam runs faster). Run it before\n"
                            "pdFoam: a case with results in other time directories is refused. Stopped half-way, it\n"
                            "leaves the case as it was, or the next run finishes it.");
        args.parse(argc, argv);
        args.printBanner(std::cout);

        const Case c(args.casePath());
        const fs::path staging = c.root() / stagingName;
        if (fs::exists(staging / "complete")) {
            std::cout << "Finishing the renumbering that " << staging.string() << " holds\n";
            moveStagedFiles(staging, c.root());
            std::cout << "End\n";
            return 0;
        }
        fs::remove_all(staging); // an unfinished staging: nothing of it is in the case

        for (const TimeDirectory& t : c.times())
            if (t.value != 0.0)
                throw IOError(c.timePath(t.name).string(), "holds results of a run, whose per-bond restart state cannot be "
                                                           "renumbered: renumber the particles before running pdFoam");
        const ParticleCloud cloud = readParticleCloud(c);
        if (inBandwidthReducingOrder(cloud)) {
            std::cout << "The " << cloud.size() << " particles are in order already: nothing written\nEnd\n";
            return 0;
        }
        const std::vector<std::size_t> order = bandwidthReducingOrder(cloud);
        const ParticleCloud renumbered = reorderedCloud(cloud, order);
        if (cloud.dx > 0)
            std::cout << "Neighbours within 3 dx up to " << indexBandwidth(cloud) << " indices apart; renumbered "
                      << indexBandwidth(renumbered) << "\n";

        // Everything read and checked before anything is written.
        std::vector<std::pair<fs::path, AnyField>> fields;
        if (fs::is_directory(c.timePath("0")))
            for (const auto& entry : fs::directory_iterator(c.timePath("0"))) {
                const std::string name = entry.path().filename().string();
                if (name.front() == '.') continue;
                if (!entry.is_regular_file())
                    throw IOError(entry.path().string(), "is not a per-particle field (a folder in 0/, e.g. the restart of a run "
                                                         "with endTime 0, cannot be renumbered): remove it first");
                AnyField values = readParticleField(entry.path());
                const std::size_t n = std::visit([](const auto& v) { return v.size(); }, values);
                if (n != cloud.size())
                    throw IOError(entry.path().string(), std::to_string(n) + " values, expected one per particle (" +
                                                             std::to_string(cloud.size()) + ")");
                fields.emplace_back(name, std::move(values));
            }

        // Staged: the fields in the case's format with every digit, the cloud as writeParticleCloud
        // writes it (with the case's controlDict, for its output settings).
        const Case staged(staging);
        if (c.hasControlDict()) {
            fs::create_directories(staged.system());
            fs::copy_file(c.system() / "controlDict", staged.system() / "controlDict");
        }
        FieldWriteOptions options = c.outputSettings().fieldOptions("0");
        options.precision = 17; // every value kept exactly
        for (const auto& [name, values] : fields)
            std::visit([&](const auto& v) { writeField(staged.timePath("0") / name, permuted(v, order), options); }, values);
        writeParticleCloud(staged, renumbered);
        fs::remove_all(staged.system());
        writeFileAtomically(staging / "complete", [](std::ostream& os) { os << "renumberParticles: every file staged\n"; });
        moveStagedFiles(staging, c.root());
        std::cout << cloud.size() << " particles renumbered (globalId kept with each particle)\nEnd\n";
        return 0;
    });
}
