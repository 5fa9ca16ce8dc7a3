#include "studies/MemberRun.hpp"
#include "studies/Study.hpp"
#include "studies/StudyRunner.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <deque>
#include <map>
#include <set>
#include <thread>

#include <sys/wait.h>

namespace periSlide {

namespace fs = std::filesystem;

std::vector<std::size_t> membersToRun(const fs::path& root, const StudyManifest& manifest, const RunSelection& selection,
                                      bool skipRunning, std::ostream* log)
{
    std::set<std::string> only(selection.only.begin(), selection.only.end());
    for (const auto& name : only) manifest.member(name); // an unknown name is an error here
    std::vector<std::size_t> out;
    for (const auto& m : manifest.members) {
        if (!only.empty() && !only.count(m.name)) continue;
        const fs::path dir = memberPath(root, m.name);
        const MemberState s = memberState(dir);
        if (s == MemberState::finished) {
            if (manifest.keep == "summary") trimFinishedMember(dir); // in case a kill came between marking and trimming
            continue;
        }
        if (s == MemberState::failed && !selection.retryFailed && only.empty()) continue;
        if (s == MemberState::running && skipRunning) {
            if (log) *log << "    " << m.name << " is running in another process: left to it\n";
            continue;
        }
        out.push_back(m.index);
    }
    return out;
}

LocalRunOptions defaultLocalRunOptions(int cores)
{
    // Members of two threads: on two cores one member on two threads and two on one thread each
    // were measured alike (doc/studies.md), and one member at a time finishes sooner, so a kill
    // loses less; on more cores, as many such members as fit.
    LocalRunOptions o;
    o.threads = cores >= 2 ? 2 : 1;
    o.workers = std::max(1, cores / o.threads);
    return o;
}

namespace {

std::string clock()
{
    const std::time_t now = std::time(nullptr);
    char buf[16];
    std::strftime(buf, sizeof buf, "%H:%M:%S", std::localtime(&now));
    return buf;
}

} // namespace

int runStudyLocally(const fs::path& root, const StudyManifest& manifest, const RunSelection& selection, const LocalRunOptions& options,
                    std::ostream& log)
{
    const std::vector<std::size_t> selected = membersToRun(root, manifest, selection);
    std::size_t finishedBefore = 0, failedBefore = 0;
    for (const auto& m : manifest.members) {
        const MemberState s = memberState(memberPath(root, m.name));
        finishedBefore += s == MemberState::finished;
        failedBefore += s == MemberState::failed && (selection.retryFailed ? 0 : 1);
    }
    log << "Running " << selected.size() << " of " << manifest.members.size() << " members (" << finishedBefore
        << " finished already" << (failedBefore && selection.only.empty() ? ", " + std::to_string(failedBefore) + " failed before, left: -retryFailed runs them" : "")
        << "), " << options.workers << " at once, " << options.threads << " thread" << (options.threads > 1 ? "s" : "")
        << " each; each member's output in cases/<member>/log.Allrun" << std::endl;

    std::deque<std::size_t> queue(selected.begin(), selected.end());
    std::vector<std::size_t> elsewhere; // members whose lock another process holds
    std::map<pid_t, std::pair<std::size_t, MemberProcess>> active;
    std::size_t done = 0, failed = 0;
    std::vector<std::string> failures;
    double memberSeconds = 0; // of the members finished in this run
    double lastLine = monotonicSeconds(), lastLockCheck = lastLine;

    auto progress = [&] {
        const std::size_t left = queue.size() + elsewhere.size();
        log << "[" << clock() << "] " << finishedBefore + done << " of " << manifest.members.size() << " done, " << active.size()
            << " running" << (elsewhere.empty() ? "" : " (+" + std::to_string(elsewhere.size()) + " elsewhere)") << ", " << failed
            << " failed, " << left << " waiting";
        if (done > 0)
            log << "; ETA " << formatDuration(memberSeconds / static_cast<double>(done) * static_cast<double>(left + active.size()) /
                                              static_cast<double>(options.workers));
        log << std::endl;
        lastLine = monotonicSeconds();
    };

    while (!queue.empty() || !active.empty() || !elsewhere.empty()) {
        while (static_cast<int>(active.size()) < options.workers && !queue.empty()) {
            const std::size_t i = queue.front();
            queue.pop_front();
            const auto& m = manifest.members[i];
            const fs::path dir = memberPath(root, m.name);
            if (memberState(dir) == MemberState::finished) {
                ++done;
                continue;
            }
            MemberProcess::NotStarted why;
            auto p = MemberProcess::start(dir, options.threads, &why);
            if (!p && why == MemberProcess::NotStarted::finished) {
                ++done;
                continue;
            }
            if (!p) {
                log << "    " << m.name << " is running in another process: waiting for it" << std::endl;
                elsewhere.push_back(i);
                continue;
            }
            log << "    started " << m.name << " (" << i + 1 << " of " << manifest.members.size() << ")" << std::endl;
            const pid_t pid = p->pid();
            active.emplace(pid, std::make_pair(i, std::move(*p)));
        }
        int status = 0;
        pid_t pid;
        bool changed = false;
        while (!active.empty() && (pid = ::waitpid(-1, &status, WNOHANG)) > 0) {
            auto it = active.find(pid);
            if (it == active.end()) continue;
            auto& [i, p] = it->second;
            const auto& m = manifest.members[i];
            const double seconds = monotonicSeconds() - p.startedAt();
            if (p.complete(status, manifest.keep, options.threads)) {
                ++done;
                memberSeconds += seconds;
                log << "    finished " << m.name << " in " << formatDuration(seconds) << std::endl;
            } else {
                ++failed;
                failures.push_back(m.name);
                log << "    FAILED " << m.name << " after " << formatDuration(seconds) << "\n"
                    << memberLogTail(memberPath(root, m.name)) << std::flush;
            }
            active.erase(it);
            changed = true;
        }
        if (monotonicSeconds() - lastLockCheck > 2) {
            // A member another process ran: when its lock is free, run it here (its Allrun resumes
            // where it stopped, or finds it finished).
            for (auto it = elsewhere.begin(); it != elsewhere.end();) {
                const fs::path dir = memberPath(root, manifest.members[*it].name);
                if (memberState(dir) != MemberState::running) {
                    queue.push_front(*it);
                    it = elsewhere.erase(it);
                } else {
                    ++it;
                }
            }
            lastLockCheck = monotonicSeconds();
        }
        if (changed || monotonicSeconds() - lastLine > options.progressInterval) progress();
        if (!changed) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    progress();
    if (!failures.empty()) {
        log << failed << " member" << (failed > 1 ? "s" : "") << " failed:";
        for (const auto& f : failures) log << " " << f;
        log << "\n  run one again alone: pdStudy -case " << root.string() << " runMember -member NAME (its log: cases/NAME/log.Allrun)\n";
    }
    return static_cast<int>(failed);
}

} // namespace periSlide
