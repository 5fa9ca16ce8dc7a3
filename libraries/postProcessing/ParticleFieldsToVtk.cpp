#include "postProcessing/ParticleFieldsToVtk.hpp"

#include "postProcessing/VtkWriter.hpp"

#include <algorithm>

namespace periSlide {

std::string caseName(const Case& c)
{
    std::error_code ec;
    auto abs = std::filesystem::weakly_canonical(std::filesystem::absolute(c.root()), ec);
    std::string name = (ec ? c.root() : abs).filename().string();
    if (name.empty() || name == ".") name = "case";
    return name;
}

namespace {

/// The reference fields shown at every time: material tag, volume, and one 0/1 flag per set,
/// so that boundary sets can be checked by eye in ParaView.
std::vector<PointDataArray> referenceArrays(const ParticleCloud& cloud)
{
    std::vector<PointDataArray> arrays;
    arrays.push_back({"material", cloud.material});
    arrays.push_back({"volume", cloud.volumes, unitOf("volume", std::nullopt)});
    arrays.push_back({"globalId", cloud.globalId});
    for (const auto& [name, members] : cloud.sets) {
        std::vector<label> flag(cloud.size(), 0);
        for (label i : members) flag[static_cast<std::size_t>(i)] = 1;
        arrays.push_back({"set:" + name, std::move(flag)});
    }
    return arrays;
}

/// Read one field file, or nothing if it is not a per-particle field of this cloud.
std::optional<PointDataArray> readParticleField(const std::filesystem::path& file, std::size_t nParticles, std::string& why)
{
    std::string cls;
    try {
        cls = fieldClass(file);
    } catch (const Error&) {
        why = "not a field file";
        return std::nullopt;
    }
    PointDataArray a;
    a.name = file.filename().string();
    if (cls == "scalarField") a.values = readField<double>(file);
    else if (cls == "vectorField") a.values = readField<Vector3>(file);
    else if (cls == "symmTensorField") a.values = readField<SymmTensor>(file);
    else if (cls == "labelField") a.values = readField<label>(file);
    else {
        why = "class '" + cls + "' is not a particle field";
        return std::nullopt;
    }
    if (a.size() != nParticles) {
        why = std::to_string(a.size()) + " values for " + std::to_string(nParticles) + " particles";
        return std::nullopt;
    }
    if (cls != "labelField") a.unit = unitOf(a.name, fieldDimensions(file));
    return a;
}

/// D and U of a frame at rest (zero), where the frame has none of its own.
void addZeroMotion(std::vector<PointDataArray>& arrays, std::vector<std::string>& names, std::size_t nParticles)
{
    for (const char* zero : {"D", "U"})
        if (std::none_of(arrays.begin(), arrays.end(), [&](const PointDataArray& a) { return a.name == zero; })) {
            arrays.push_back({zero, std::vector<Vector3>(nParticles, Vector3::Zero()), unitOf(zero, std::nullopt)});
            names.push_back(std::string(zero) + "(zero)");
        }
}

} // namespace

void exportCaseToVtk(const Case& c, const ParticleCloud& cloud, const VtkExportOptions& options, std::ostream& log)
{
    namespace fs = std::filesystem;
    const fs::path vtkDir = c.root() / "VTK";
    const std::string name = caseName(c);
    const auto reference = referenceArrays(cloud);

    const std::string referenceFile = name + "_reference.vtu";
    writeVtu(vtkDir / referenceFile, cloud.positions, reference);
    log << "Wrote " << (vtkDir / referenceFile).string() << " (reference configuration)\n";

    // The ground motion's record time 0 with every frame of a case that shook (record time = time -
    // shakingStartTime); nothing without it, as before.
    std::vector<FieldDataValue> fieldData;
    if (const auto start = caseShakingStartTime(c.root())) {
        fieldData.push_back({"shakingStartTime", *start});
        log << "shakingStartTime " << *start << " s (the ground motion's record time 0) as field data of every frame\n";
    }
    std::vector<PvdEntry> series;
    for (const auto& t : options.times) {
        const fs::path dir = c.timePath(t.name);
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
        std::sort(files.begin(), files.end());

        std::vector<PointDataArray> arrays = reference;
        std::vector<std::string> names;
        for (const auto& f : files) {
            std::string why;
            auto a = readParticleField(f, cloud.size(), why);
            if (!a) {
                log << "    skipping " << f.string() << ": " << why << "\n";
                continue;
            }
            names.push_back(a->name);
            arrays.push_back(std::move(*a));
        }
        // At t = 0 the particles are at rest in the reference configuration: D and U are zero.
        // Written there (0/ holds the inputs only), so that ParaView's reader, which lists the
        // arrays of the first frame, offers them from the start.
        if (t.value == 0.0) addZeroMotion(arrays, names, cloud.size());

        std::vector<Vector3> points = cloud.positions;
        bool moved = false;
        if (!options.referencePositions) {
            for (const auto& a : arrays) {
                if (a.name == "D" && std::holds_alternative<std::vector<Vector3>>(a.values)) {
                    const auto& d = std::get<std::vector<Vector3>>(a.values);
                    for (std::size_t i = 0; i < points.size(); ++i) points[i] += d[i];
                    moved = true;
                }
            }
        }
        const std::string file = name + "_" + t.name + ".vtu";
        writeVtu(vtkDir / file, points, arrays, fieldData);
        series.push_back({t.value, file});
        log << "Time " << t.name << ": wrote " << (vtkDir / file).string() << " (" << (moved ? "current" : "reference")
            << " positions; fields:";
        for (const auto& n : names) log << ' ' << n;
        if (names.empty()) log << " none";
        log << ")\n";
    }
    // With no time directory yet, the series holds the reference configuration alone, at rest (D
    // and U zero, as at t = 0), so that the arrays a run will write are listed from the start.
    if (series.empty()) {
        std::vector<PointDataArray> arrays = reference;
        std::vector<std::string> names;
        addZeroMotion(arrays, names, cloud.size());
        const std::string file = name + "_0.vtu";
        writeVtu(vtkDir / file, cloud.positions, arrays, fieldData);
        series.push_back({0.0, file});
        log << "No time directory: wrote " << (vtkDir / file).string() << " (reference positions at rest; fields: D U zero)\n";
    }
    writePvd(vtkDir / (name + ".pvd"), series);
    log << "Wrote " << (vtkDir / (name + ".pvd")).string() << " (" << series.size() << " time"
        << (series.size() == 1 ? "" : "s") << "): open it in ParaView\n";
}

} // namespace periSlide
