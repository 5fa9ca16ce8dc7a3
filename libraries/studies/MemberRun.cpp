#include "studies/MemberRun.hpp"

#include "core/AtomicFile.hpp"
#include "core/FoamFile.hpp"
#include "core/TimeDirectories.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

namespace periSlide {

namespace fs = std::filesystem;

namespace {

fs::path summaryFile(const fs::path& dir) { return dir / "postProcessing" / "study" / "memberSummary"; }
fs::path failedFile(const fs::path& dir) { return dir / "postProcessing" / "study" / "memberFailed"; }
fs::path lockFile(const fs::path& dir) { return dir / ".pdStudy.lock"; }

/// The lock's file descriptor when it could be taken (held until closed by every process that
/// inherits it), or -1 when another process holds it.
int tryLock(const fs::path& dir)
{
    const int fd = ::open(lockFile(dir).c_str(), O_RDWR | O_CREAT, 0644);
    if (fd < 0) throw IOError(lockFile(dir).string(), "cannot open the member's lock file");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd);
        return -1;
    }
    return fd;
}

bool lockedElsewhere(const fs::path& dir)
{
    if (!fs::exists(lockFile(dir))) return false;
    const int fd = tryLock(dir);
    if (fd < 0) return true;
    ::close(fd);
    return false;
}

std::string tail(const fs::path& file, int lines)
{
    std::ifstream in(file);
    std::deque<std::string> last;
    for (std::string line; std::getline(in, line);) {
        last.push_back(line);
        if (static_cast<int>(last.size()) > lines) last.pop_front();
    }
    std::string out;
    for (const auto& l : last) out += "    " + l + "\n";
    return out;
}

/// Remove what a finished member need not keep: every time directory but the latest, the latest's
/// restart/, the ground-motion table (prepareGroundMotion makes it again).
void trimFinishedMember(const fs::path& dir)
{
    const auto times = listTimeDirectories(dir);
    for (std::size_t i = 0; i + 1 < times.size(); ++i)
        if (times[i].value != 0) fs::remove_all(dir / times[i].name);
    if (!times.empty()) fs::remove_all(dir / times.back().name / "restart");
    fs::remove(dir / "constant" / "groundMotion");
}

} // namespace

const char* toString(MemberState s)
{
    switch (s) {
    case MemberState::pending: return "pending";
    case MemberState::interrupted: return "interrupted";
    case MemberState::running: return "running";
    case MemberState::failed: return "failed";
    case MemberState::finished: return "finished";
    }
    return "?";
}

MemberState memberState(const fs::path& dir)
{
    if (fs::exists(summaryFile(dir))) return MemberState::finished;
    if (lockedElsewhere(dir)) return MemberState::running;
    if (fs::exists(failedFile(dir))) return MemberState::failed;
    for (const auto& t : listTimeDirectories(dir))
        if (fs::exists(dir / t.name / "restart" / "restartProperties")) return MemberState::interrupted;
    return MemberState::pending;
}

std::string memberLogTail(const fs::path& dir, int lines)
{
    std::string out = "  the end of " + (dir / "log.Allrun").string() + ":\n" + tail(dir / "log.Allrun", lines);
    // runApplication prints "--> APP failed; the end of log.APP:" and that log's end already.
    return out;
}

double monotonicSeconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string formatDuration(double seconds)
{
    const long s = std::lround(std::max(0.0, seconds));
    char buf[64];
    if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
    else if (s >= 60) std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
    else std::snprintf(buf, sizeof buf, "%ld s", s);
    return buf;
}

std::optional<MemberProcess> MemberProcess::start(const fs::path& dir, int threads)
{
    if (!fs::is_regular_file(dir / "Allrun")) throw Error("the member case " + dir.string() + " has no Allrun");
    const int lock = tryLock(dir);
    if (lock < 0) return std::nullopt;
    fs::remove(failedFile(dir));
    const fs::path log = dir / "log.Allrun";
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(lock);
        throw Error("cannot start the member " + dir.string() + " (fork failed)");
    }
    if (pid == 0) {
        // The child: the lock stays open (it is inherited by everything the Allrun starts).
        if (::chdir(dir.c_str()) != 0) ::_exit(126);
        const int out = ::open("log.Allrun", O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (out < 0) ::_exit(126);
        ::dup2(out, STDOUT_FILENO);
        ::dup2(out, STDERR_FILENO);
        ::close(out);
        const int devNull = ::open("/dev/null", O_RDONLY);
        if (devNull >= 0) ::dup2(devNull, STDIN_FILENO);
        ::setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
        ::execl("/bin/sh", "sh", "./Allrun", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(lock);
    MemberProcess p;
    p.pid_ = pid;
    p.dir_ = dir;
    p.started_ = monotonicSeconds();
    return p;
}

bool MemberProcess::complete(int waitStatus, const std::string& keep, int threads) const
{
    const double seconds = monotonicSeconds() - started_;
    const bool exited = WIFEXITED(waitStatus);
    const int code = exited ? WEXITSTATUS(waitStatus) : -1;
    const fs::path runout = dir_ / "postProcessing" / "runout" / "runoutSummary";
    std::string why;
    if (!exited) why = "its Allrun was ended by signal " + std::to_string(WTERMSIG(waitStatus));
    else if (code != 0) why = "its Allrun exited with status " + std::to_string(code);
    else if (!fs::exists(runout)) why = "its Allrun succeeded but wrote no " + runout.string() + " (computeRunout)";
    FoamFileHeader h;
    h.location = "postProcessing/study";
    if (!why.empty()) {
        Dictionary d;
        d.set("reason", Value::string(why));
        d.setValue("exitStatus", code);
        d.setValue("wallTime", seconds);
        h.object = "memberFailed";
        writeDictionaryFile(failedFile(dir_), d, h);
        return false;
    }
    Dictionary d = readDictionaryFile(runout);
    d.remove("FoamFile");
    d.setValue("wallTime", seconds);
    d.setValue("threads", threads);
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    d.set("host", Value::string(host));
    h.object = "memberSummary";
    writeDictionaryFile(summaryFile(dir_), d, h);
    if (keep == "summary") trimFinishedMember(dir_);
    return true;
}

MemberState runMemberNow(const fs::path& dir, int threads, const std::string& keep)
{
    while (true) {
        if (fs::exists(summaryFile(dir))) return MemberState::finished;
        auto p = MemberProcess::start(dir, threads);
        if (!p) {
            std::this_thread::sleep_for(std::chrono::seconds(1));
            continue;
        }
        int status = 0;
        while (::waitpid(p->pid(), &status, 0) < 0 && errno == EINTR) {
        }
        return p->complete(status, keep, threads) ? MemberState::finished : MemberState::failed;
    }
}

} // namespace periSlide
