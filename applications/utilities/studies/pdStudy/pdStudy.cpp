// pdStudy: studies (ensembles of cases) as a first-class thing, as a case is. A study folder's
// system/studyDict names a base case and the factors that vary (libraries/studies/Study.hpp);
//
//   pdStudy create       make the member cases (cases/<member>/) and the studyManifest
//   pdStudy run          run the members that are not finished: here (-workers N -threads T),
//                        as a Slurm job array (-slurm [-submit] [-wait]), or under mpirun (-parallel)
//   pdStudy runMember    run one member (-member NAME or -index I), e.g. a failed one, or a Slurm task
//   pdStudy status       every member's state; the failed ones with the end of their log
//   pdStudy collect      postProcessing/study/: statistics, tables, figures of the finished members
//
// The same command resumes a study: finished members are not run again, interrupted ones resume
// from their latest restart.

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "studies/MemberRun.hpp"
#include "studies/Study.hpp"
#include "studies/StudyCollection.hpp"
#include "studies/StudyRunner.hpp"

#include <iostream>
#include <sstream>
#include <thread>

#include <sched.h>

using namespace periSlide;

namespace {

/// The cores this process may use (its affinity: a Slurm allocation, taskset, a container), not
/// the machine's.
int usableCores()
{
    cpu_set_t set;
    CPU_ZERO(&set);
    if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int positiveOption(const ArgumentParser& args, const std::string& name, int fallback)
{
    if (!args.found(name)) return fallback;
    const long n = args.optionInteger(name);
    if (n < 1 || n > 4096) throw Error("-" + name + " " + std::to_string(n) + ": must be a whole number in [1, 4096]");
    return static_cast<int>(n);
}

std::vector<std::string> commaList(const std::string& s)
{
    std::vector<std::string> out;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

int printStatus(const std::filesystem::path& root)
{
    const StudyManifest manifest = StudyManifest::read(root);
    std::size_t counts[5] = {};
    for (const auto& m : manifest.members) {
        const auto dir = memberPath(root, m.name);
        const MemberState s = memberState(dir);
        ++counts[static_cast<int>(s)];
        std::cout << "    " << m.index << "  " << m.name << (m.group.empty() ? "" : "  [" + m.group + "]") << "  " << toString(s) << "\n";
        if (s == MemberState::failed) std::cout << memberLogTail(dir);
    }
    std::cout << manifest.members.size() << " members: " << counts[4] << " finished, " << counts[2] << " running, " << counts[1]
              << " interrupted, " << counts[0] << " pending, " << counts[3] << " failed\n";
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return runApplication("pdStudy", [&] {
        ArgumentParser args("pdStudy",
                            "studies: Monte Carlo over random fields, ground-motion suites, sweeps of any entry.\n"
                            "COMMAND is create | run | runMember | status | collect (the study is -case DIR; see system/studyDict)");
        args.addArgument("COMMAND", "create | run | runMember | status | collect");
        args.addOption("endTime", "T", "create: every member's run ends at T s of simulated time (PERISLIDE_END_TIME)");
        args.addOption("workers", "N", "run: members at once on this machine (default: the cores / the threads per member)");
        args.addOption("threads", "T", "run, runMember: OpenMP threads per member (default: 2 where there are 2 cores)");
        args.addBoolOption("retryFailed", "run: run the members that failed before too");
        args.addOption("member", "NAMES", "run: only these members (comma-separated); runMember: the member");
        args.addOption("index", "I", "runMember: the member of that index in studyManifest");
        args.addBoolOption("slurm", "run: write a Slurm job-array script (slurm/pdStudy.sbatch), one member per task");
        args.addBoolOption("submit", "run -slurm: submit it with sbatch");
        args.addBoolOption("wait", "run -slurm -submit: wait until the array has ended (sbatch --wait)");
        args.addOption("partition", "P", "run -slurm: the partition");
        args.addOption("timeLimit", "HH:MM:SS", "run -slurm: the time limit of a task");
        args.addOption("mem", "SIZE", "run -slurm: the memory of a task (e.g. 2G)");
        args.addOption("maxConcurrent", "M", "run -slurm: at most M tasks at once (the array's %M)");
        args.addOption("sbatchOptions", "\"...\"", "run -slurm -submit: further options for sbatch");
        args.addBoolOption("parallel", "run: under mpirun, hand the members out to the MPI ranks (a task farm)");
        args.parse(argc, argv);
        const std::string command = args.arguments().at(0);
        const std::filesystem::path root = args.casePath();
        if (command != "runMember" && !args.found("parallel")) args.printBanner(std::cout);

        const int cores = usableCores();
        const LocalRunOptions defaults = defaultLocalRunOptions(cores);
        RunSelection selection;
        selection.retryFailed = args.found("retryFailed");
        if (command != "runMember" && args.found("member")) selection.only = commaList(args.option("member"));

        if (command == "create") {
            StudyCreateOptions options;
            if (args.found("endTime")) options.endTime = args.optionDouble("endTime");
            if (options.endTime && !(*options.endTime > 0)) throw Error("-endTime must be a positive time (s)");
            const Study study = Study::read(root, options, std::cout);
            study.createMembers(std::cout);
        } else if (command == "run") {
            const StudyManifest manifest = StudyManifest::read(root);
            if (args.found("parallel")) {
                const int failed =
                    runStudyWithMpi(root, manifest, selection, positiveOption(args, "threads", 1), &argc, &argv, std::cout);
                return failed ? 1 : 0;
            }
            if (args.found("slurm")) {
                SlurmOptions o;
                o.threads = positiveOption(args, "threads", 1);
                o.maxConcurrent = args.found("maxConcurrent") ? positiveOption(args, "maxConcurrent", 1) : 0;
                o.partition = args.optionOrDefault("partition", "");
                o.timeLimit = args.optionOrDefault("timeLimit", "");
                o.memoryPerTask = args.optionOrDefault("mem", "");
                o.extra = args.optionOrDefault("sbatchOptions", "");
                o.submit = args.found("submit");
                o.wait = args.found("wait");
                runStudyWithSlurm(root, manifest, selection, o, std::cout);
                return 0;
            }
            LocalRunOptions o;
            o.threads = positiveOption(args, "threads", defaults.threads);
            o.workers = positiveOption(args, "workers", args.found("threads") ? std::max(1, cores / o.threads) : defaults.workers);
            return runStudyLocally(root, manifest, selection, o, std::cout) ? 1 : 0;
        } else if (command == "runMember") {
            const StudyManifest manifest = StudyManifest::read(root);
            const StudyMemberSpec* m = nullptr;
            if (args.found("index")) {
                const long i = args.optionInteger("index");
                if (i < 0 || i >= static_cast<long>(manifest.members.size()))
                    throw Error("-index " + std::to_string(i) + ": the study has members 0 to " + std::to_string(manifest.members.size() - 1));
                m = &manifest.members[static_cast<std::size_t>(i)];
            } else if (args.found("member")) {
                m = &manifest.member(args.option("member"));
            } else {
                throw Error("runMember: give -member NAME or -index I");
            }
            const int threads = positiveOption(args, "threads", defaults.threads);
            const auto dir = memberPath(root, m->name);
            std::cout << "Member " << m->index << " " << m->name << ": " << toString(memberState(dir)) << "; running it with " << threads
                      << " thread" << (threads > 1 ? "s" : "") << " (log: " << (dir / "log.Allrun").string() << ")" << std::endl;
            const MemberState s = runMemberNow(dir, threads, manifest.keep);
            std::cout << "Member " << m->name << ": " << toString(s) << "\n";
            if (s != MemberState::finished) std::cout << memberLogTail(dir);
            return s == MemberState::finished ? 0 : 1;
        } else if (command == "status") {
            return printStatus(root);
        } else if (command == "collect") {
            collectStudy(root, std::cout);
        } else {
            throw Error("unknown command '" + command + "': create | run | runMember | status | collect");
        }
        std::cout << "End\n";
        return 0;
    });
}
