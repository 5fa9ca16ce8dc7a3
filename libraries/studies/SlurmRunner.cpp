#include "core/AtomicFile.hpp"
#include "core/ShellQuoting.hpp"
#include "studies/Study.hpp"
#include "studies/StudyRunner.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <sys/wait.h>

namespace periSlide {

namespace fs = std::filesystem;

namespace {

std::string environmentOrError(const char* name)
{
    const char* v = std::getenv(name);
    if (!v || !*v) throw Error(std::string(name) + " is not set: 'source <PeriSlide>/etc/bashrc' before pdStudy run -slurm");
    return v;
}

} // namespace

fs::path runStudyWithSlurm(const fs::path& rootIn, const StudyManifest& manifest, const RunSelection& selection,
                           const SlurmOptions& o, std::ostream& log)
{
    fs::path root = fs::absolute(rootIn).lexically_normal();
    if (root.filename().empty()) root = root.parent_path(); // "study/" from "study/."
    const std::vector<std::size_t> selected = membersToRun(root, manifest, selection, true, &log);
    if (selected.empty()) {
        log << "Every member is finished (or failed: -retryFailed); nothing to submit\n";
        return {};
    }
    if (o.threads < 1) throw Error("-threads must be at least 1");
    const std::string periSlideDir = environmentOrError("PERISLIDE_DIR");
    const std::string buildDir = environmentOrError("PERISLIDE_BUILD_DIR");
    const fs::path dir = root / "slurm";
    fs::create_directories(dir);
    const fs::path script = dir / "pdStudy.sbatch";
    // The array's tasks name their members through slurm/members (task i: line i + 1), so that a
    // study made anew while the array waits in the queue cannot renumber what the tasks run, and
    // the array is as long as the members left to run (Slurm's MaxArraySize, 1001 by default).
    const fs::path members = dir / "members";
    writeFileAtomically(members, [&](std::ostream& os) {
        for (const std::size_t i : selected) os << manifest.members[i].name << "\n";
    });
    std::string array = "0-" + std::to_string(selected.size() - 1);
    if (o.maxConcurrent > 0) array += "%" + std::to_string(o.maxConcurrent);
    writeFileAtomically(script, [&](std::ostream& os) {
        os << "#!/bin/sh\n"
           << "# Made by pdStudy run -slurm: one member of the study " << manifest.studyName
           << " per task of a Slurm job array (task i runs\n"
           << "# the member on line i + 1 of " << members.string() << "). To run what is not finished after it:\n"
           << "# pdStudy -case " << root.string() << " run -slurm -submit\n"
           << "#SBATCH --job-name=pdStudy-" << manifest.studyName << "\n"
           << "#SBATCH --array=" << array << "\n"
           << "#SBATCH --ntasks=1\n"
           << "#SBATCH --cpus-per-task=" << o.threads << "\n"
           << "#SBATCH --output=" << (dir / "member-%a.out").string() << "\n";
        if (!o.partition.empty()) os << "#SBATCH --partition=" << o.partition << "\n";
        if (!o.timeLimit.empty()) os << "#SBATCH --time=" << o.timeLimit << "\n";
        if (!o.memoryPerTask.empty()) os << "#SBATCH --mem=" << o.memoryPerTask << "\n";
        os << "export PERISLIDE_DIR=" << shellQuoted(periSlideDir) << " PERISLIDE_BUILD_DIR=" << shellQuoted(buildDir) << "\n"
           << ". \"$PERISLIDE_DIR/etc/bashrc\"\n"
           << "export OMP_NUM_THREADS=" << o.threads << "\n"
           << "member=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << shellQuoted(members.string()) << ")\n"
           << "exec pdStudy -case " << shellQuoted(root.string()) << " runMember -member \"$member\" -threads " << o.threads << "\n";
    });
    fs::permissions(script, fs::perms::owner_exec, fs::perm_options::add);
    log << "Wrote " << script.string() << ": " << selected.size() << " members, --array=" << array << ", " << o.threads
        << " CPUs per task\n";
    if (!o.submit) {
        log << "Submit it with: sbatch " << script.string() << "   (or pdStudy run -slurm -submit)\n";
        return script;
    }
    std::string command = "sbatch --parsable";
    if (o.wait) command += " --wait";
    if (!o.extra.empty()) command += " " + o.extra;
    command += " " + shellQuoted(script.string()) + " 2>&1";
    log << "Submitting: " << command << std::endl;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) throw Error("cannot run sbatch (is Slurm's client installed?)");
    std::string output;
    std::array<char, 256> buf{};
    while (std::fgets(buf.data(), buf.size(), pipe)) output += buf.data();
    const int status = ::pclose(pipe);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    // --parsable prints "id" or "id;cluster"; warnings may come before it.
    std::string jobId;
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line) && jobId.empty();) {
        const std::string id = line.substr(0, line.find(';'));
        if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) jobId = id;
    }
    if (jobId.empty()) throw Error("sbatch failed:\n" + output);
    log << "Submitted job array " << jobId << (o.wait ? " and waited for it" : "") << "; pdStudy -case " << root.string()
        << " status shows its members\n";
    if (!ok) throw Error("sbatch --wait: some array tasks failed (pdStudy -case " + root.string() + " status lists them)");
    return script;
}

} // namespace periSlide
