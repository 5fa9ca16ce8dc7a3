#include "core/AtomicFile.hpp"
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

/// "0-3,5,7-9": the indices as Slurm's --array ranges.
std::string arraySpec(const std::vector<std::size_t>& indices)
{
    std::string out;
    for (std::size_t k = 0; k < indices.size();) {
        std::size_t j = k;
        while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
        out += (out.empty() ? "" : ",") + std::to_string(indices[k]) + (j > k ? "-" + std::to_string(indices[j]) : "");
        k = j + 1;
    }
    return out;
}

std::string shellQuoted(const std::string& s)
{
    std::string out = "'";
    for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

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
    const fs::path root = fs::absolute(rootIn).lexically_normal();
    const std::vector<std::size_t> selected = membersToRun(root, manifest, selection);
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
    std::string array = arraySpec(selected);
    if (o.maxConcurrent > 0) array += "%" + std::to_string(o.maxConcurrent);
    writeFileAtomically(script, [&](std::ostream& os) {
        os << "#!/bin/sh\n"
           << "# Made by pdStudy run -slurm: one member of the study " << manifest.studyName
           << " per task of a Slurm job array (the\n"
           << "# array index is the member's index in studyManifest). Submitting it again runs only what is not finished:\n"
           << "# pdStudy -case " << root.string() << " run -slurm -submit\n"
           << "#SBATCH --job-name=pdStudy-" << manifest.studyName << "\n"
           << "#SBATCH --array=" << array << "\n"
           << "#SBATCH --ntasks=1\n"
           << "#SBATCH --cpus-per-task=" << o.threads << "\n"
           << "#SBATCH --output=" << (dir / "member-%a.out").string() << "\n";
        if (!o.partition.empty()) os << "#SBATCH --partition=" << o.partition << "\n";
        if (!o.timeLimit.empty()) os << "#SBATCH --time=" << o.timeLimit << "\n";
        if (!o.memoryPerTask.empty()) os << "#SBATCH --mem=" << o.memoryPerTask << "\n";
        os << "export PERISLIDE_BUILD_DIR=" << shellQuoted(buildDir) << "\n"
           << ". " << shellQuoted(periSlideDir + "/etc/bashrc") << "\n"
           << "export OMP_NUM_THREADS=" << o.threads << "\n"
           << "exec pdStudy -case " << shellQuoted(root.string()) << " runMember -index \"$SLURM_ARRAY_TASK_ID\" -threads "
           << o.threads << "\n";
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
    std::istringstream first(output);
    std::string jobId;
    std::getline(first, jobId);
    if (!ok && (!o.wait || jobId.empty() || jobId.find_first_not_of("0123456789;") != std::string::npos))
        throw Error("sbatch failed:\n" + output);
    log << "Submitted job array " << jobId << (o.wait ? " and waited for it" : "") << "; pdStudy -case " << root.string()
        << " status shows its members\n";
    if (!ok) log << "sbatch --wait: some array tasks failed (pdStudy status lists them)\n";
    return script;
}

} // namespace periSlide
