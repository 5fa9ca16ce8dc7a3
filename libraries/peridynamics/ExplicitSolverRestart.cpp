// The restart state of ExplicitSolver: every array of SolverState in binary, bit-exact, its
// restartProperties marker last; read back with checks that it belongs to this case.

#include "peridynamics/ExplicitSolver.hpp"

#include "parallel/ConcurrentJobs.hpp"
#include "core/FoamFile.hpp"
#include "peridynamics/DimensionVectors.hpp"

#include <cstdio>
#include <functional>

namespace periSlide {

// FNV-1a over the bytes of the reference positions and volumes, in particle order: the restart's
// per-particle and per-bond state belongs to these particles in this order only (a constant/particles
// rewritten since, by blockParticles or renumberParticles, has the same counts but other particles
// at the same indices).
template <int Dim>
std::string referenceFingerprint(const std::vector<Eigen::Matrix<double, Dim, 1>>& X, const std::vector<double>& volume)
{
    std::uint64_t hash = 14695981039346656037ull;
    auto add = [&](const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < bytes; ++k) hash = (hash ^ p[k]) * 1099511628211ull;
    };
    for (const auto& x : X) add(x.data(), Dim * sizeof(double));
    add(volume.data(), volume.size() * sizeof(double));
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

template <int Dim>
void ExplicitSolver<Dim>::writeRestart(const std::filesystem::path& dir, double time,
                                       const std::vector<std::function<void()>>& alsoWrite) const
{
    std::filesystem::create_directories(dir);
    removeRestartMarker(dir);
    // All files at once on the solver's threads, the per-bond arrays (about 6 MB of the tutorial's
    // 6.3 a write time) first; restartProperties, which marks the restart complete, after all of them.
    static const FieldWriteOptions bin{WriteFormat::binary, 17, "restart"};
    const auto& s = state_;
    std::vector<std::function<void()>> files;
    files.emplace_back([&] { writeField(dir / "bondInternal", s.bonds.internalByBond(), bin); });
    files.emplace_back([&] {
        std::vector<SymmTensor> stress(model_.nBonds());
        for (std::size_t b = 0; b < stress.size(); ++b)
            for (int k = 0; k < 6; ++k) stress[b].component[k] = s.bonds.stress[k * s.bonds.stride + b];
        writeField(dir / "bondStress", stress, bin);
    });
    files.emplace_back([&] { writeField(dir / "bondIntact", std::vector<label>(s.bonds.intact.begin(), s.bonds.intact.end()), bin); });
    files.emplace_back([&] { writeField(dir / "x", toVector3<Dim>(s.x), bin); });
    files.emplace_back([&] { writeField(dir / "v", toVector3<Dim>(s.v), bin); });
    files.emplace_back([&] { writeField(dir / "a", toVector3<Dim>(s.a), bin); });
    files.emplace_back([&] { writeField(dir / "origin", toVector3<Dim>(s.origin), bin); });
    files.emplace_back([&] { writeField(dir / "counters", std::vector<label>{s.step, s.stage, s.stageStartStep, s.shakingStartStep}, bin); });
    files.emplace_back([&] {
        writeField(dir / "scalars", std::vector<double>{s.peakKineticEnergy, time, s.partial, s.peakDynamicKineticEnergy, s.peakDynamicTime}, bin);
    });
    if (contact_) files.emplace_back([&] { writeField(dir / "contactDistance", contact_->pairDistances(), bin); });
    files.insert(files.end(), alsoWrite.begin(), alsoWrite.end());
    runConcurrently(files);
    writeRestartProperties(dir);
}

template <int Dim> void ExplicitSolver<Dim>::removeRestartMarker(const std::filesystem::path& dir) const
{
    // A restart/ rewritten in place (a run again over its own time folders) is incomplete until its
    // new restartProperties appears: the old one goes first, so that a rewrite that fails or is
    // killed half-way never leaves the old marker beside a mixture of old and new arrays.
    std::error_code ec;
    std::filesystem::remove(dir / "restartProperties", ec);
    if (ec) throw IOError((dir / "restartProperties").string(), "cannot remove the old restart marker: " + ec.message());
}

template <int Dim> void ExplicitSolver<Dim>::writeRestartProperties(const std::filesystem::path& dir) const
{
    const auto& s = state_;
    Dictionary info;
    info.setValue("nDim", Dim);
    info.setValue("nParticles", static_cast<std::int64_t>(model_.nParticles()));
    info.setValue("nBonds", static_cast<std::int64_t>(model_.nBonds()));
    info.setValue("model", material_->type());
    info.setValue("nInternalVariables", s.bonds.nInternal);
    info.setValue("referenceFingerprint", referenceFingerprint_);
    info.setValue("step", s.step);
    info.setValue("stage", s.stage);
    writeDictionaryFile(dir / "restartProperties", info, {"dictionary", "restartProperties", "restart"});
}

template <int Dim> void ExplicitSolver<Dim>::readRestart(const std::filesystem::path& dir)
{
    const Dictionary info = readDictionaryFile(dir / "restartProperties");
    auto expect = [&](const std::string& key, std::int64_t value) {
        if (info.get<std::int64_t>(key) != value)
            throw InputError(info.entry(key).where, "restart state has " + key + " " + std::to_string(info.get<std::int64_t>(key)) +
                                                        ", this case has " + std::to_string(value) + ": it belongs to another set-up");
    };
    expect("nDim", Dim);
    expect("nParticles", static_cast<std::int64_t>(model_.nParticles()));
    expect("nBonds", static_cast<std::int64_t>(model_.nBonds()));
    expect("nInternalVariables", state_.bonds.nInternal);
    if (ConstitutiveModelRegistry::currentName(info.get<std::string>("model")) != material_->type())
        throw InputError(info.entry("model").where, "restart state was written with model " + info.get<std::string>("model"));
    if (!info.found("referenceFingerprint"))
        throw IOError((dir / "restartProperties").string(),
                      "no referenceFingerprint: written by an earlier PeriSlide, for particles perhaps in another order "
                      "(blockParticles now writes them column by column); start again from t = 0 (Allclean)");
    if (info.get<std::string>("referenceFingerprint") != referenceFingerprint_)
        throw InputError(info.entry("referenceFingerprint").where,
                         "restart state was written for other reference particles (other positions, volumes or order: "
                         "constant/particles rewritten since, e.g. by blockParticles or renumberParticles); start again "
                         "from t = 0 (Allclean)");
    info.markUsed("step");
    info.markUsed("stage");
    auto& s = state_;
    s.x = fromVector3<Dim>(readField<Vector3>(dir / "x"));
    s.v = fromVector3<Dim>(readField<Vector3>(dir / "v"));
    s.a = fromVector3<Dim>(readField<Vector3>(dir / "a"));
    s.origin = fromVector3<Dim>(readField<Vector3>(dir / "origin"));
    const auto stress = readField<SymmTensor>(dir / "bondStress");
    if (stress.size() != model_.nBonds())
        throw IOError((dir / "bondStress").string(), "restart state has " + std::to_string(stress.size()) + " bonds, this case " +
                                                         std::to_string(model_.nBonds()));
    for (std::size_t b = 0; b < stress.size(); ++b) {
        // Plane strain has no out-of-plane shear, and its stress update relies on it (it neither
        // reads nor writes sigma_xz, sigma_yz).
        if (Dim == 2 && (stress[b].component[2] != 0.0 || stress[b].component[4] != 0.0))
            throw IOError((dir / "bondStress").string(), "bond " + std::to_string(b) +
                                                             " has an out-of-plane shear stress (xz or yz), impossible in plane strain");
        for (int k = 0; k < 6; ++k) s.bonds.stress[k * s.bonds.stride + b] = stress[b].component[k];
    }
    const auto internal = readField<double>(dir / "bondInternal");
    const auto intact = readField<label>(dir / "bondIntact");
    if (internal.size() != static_cast<std::size_t>(s.bonds.nInternal) * s.bonds.nBonds || intact.size() != s.bonds.intact.size())
        throw IOError(dir.string(), "restart state: bondInternal or bondIntact is of another size than this case's bonds");
    s.bonds.setInternalByBond(internal);
    for (std::size_t b = 0; b < intact.size(); ++b) s.bonds.intact[b] = static_cast<std::uint8_t>(intact[b]);
    const auto counters = readField<label>(dir / "counters");
    const auto scalars = readField<double>(dir / "scalars");
    // (3 counters and 2 scalars: written before the shortened last step and the shaking start.)
    if ((counters.size() != 3 && counters.size() != 4) || (scalars.size() != 2 && scalars.size() != 5) || s.x.size() != model_.nParticles())
        throw IOError((dir).string(), "restart state is incomplete or of another size");
    s.step = counters[0];
    s.stage = counters[1];
    s.stageStartStep = counters[2];
    s.shakingStartStep = counters.size() > 3 ? counters[3] : -1;
    s.peakKineticEnergy = scalars[0];
    restartTime_ = scalars[1];
    s.partial = scalars.size() > 2 ? scalars[2] : 0.0;
    s.peakDynamicKineticEnergy = scalars.size() > 2 ? scalars[3] : 0.0;
    s.peakDynamicTime = scalars.size() > 2 ? scalars[4] : 0.0;
    // The reference data of particles that lost bonds, rebuilt from the intact flags (each depends
    // on its own flags only: the same bits as in the run that wrote the state).
    const auto& fam = model_.families();
    for (std::size_t A = 0; A < fam.nParticles(); ++A) {
        bool lost = false;
        for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1] && !lost; ++b) lost = !s.bonds.intact[b];
        if (lost && !model_.rebuildReference(A, s.bonds.intact))
            throw IOError(dir.string(), "restart state: particle " + std::to_string(A) + " has intact bonds with a singular K_xi");
    }
    // The contact distances of the bonded pairs, when the run that wrote it had contact (else the
    // first step sets them from the positions, as at the start of a run).
    if (contact_ && std::filesystem::exists(dir / "contactDistance"))
        contact_->setPairDistances(readField<double>(dir / "contactDistance"));
    // F of the last step, recomputed from x by the same kernel that produced it: the same bits.
    std::vector<Vec> f;
    model_.forcesFromStress(s.x, s.bonds, f);
    restartRead_ = dir;
}

template <int Dim> std::string ExplicitSolver<Dim>::resumedTimeIn(const Case& c) const
{
    if (restartRead_.empty()) return "";
    auto restart = std::filesystem::absolute(restartRead_).lexically_normal();
    if (restart.filename().empty()) restart = restart.parent_path(); // written with a trailing '/'
    const auto timeDir = restart.parent_path();
    std::error_code ec;
    if (!std::filesystem::equivalent(timeDir.parent_path(), c.root(), ec) || ec) return "";
    return timeDir.filename().string();
}

template std::string referenceFingerprint<2>(const std::vector<Eigen::Matrix<double, 2, 1>>&, const std::vector<double>&);
template void ExplicitSolver<2>::writeRestart(const std::filesystem::path&, double, const std::vector<std::function<void()>>&) const;
template void ExplicitSolver<2>::readRestart(const std::filesystem::path&);
template std::string ExplicitSolver<2>::resumedTimeIn(const Case&) const;
template std::string referenceFingerprint<3>(const std::vector<Eigen::Matrix<double, 3, 1>>&, const std::vector<double>&);
template void ExplicitSolver<3>::writeRestart(const std::filesystem::path&, double, const std::vector<std::function<void()>>&) const;
template void ExplicitSolver<3>::readRestart(const std::filesystem::path&);
template std::string ExplicitSolver<3>::resumedTimeIn(const Case&) const;

template void ExplicitSolver<2>::removeRestartMarker(const std::filesystem::path&) const;
template void ExplicitSolver<2>::writeRestartProperties(const std::filesystem::path&) const;
template void ExplicitSolver<3>::removeRestartMarker(const std::filesystem::path&) const;
template void ExplicitSolver<3>::writeRestartProperties(const std::filesystem::path&) const;
} // namespace periSlide
