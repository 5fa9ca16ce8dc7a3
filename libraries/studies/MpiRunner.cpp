// The MPI task farm: rank 0 hands out member indices to the ranks that ask for one, and runs
// members itself between answering (it polls, so that it neither spins in MPI nor idles a core).

#include "studies/MemberRun.hpp"
#include "studies/Study.hpp"
#include "studies/StudyRunner.hpp"

#include <mpi.h>

#include <chrono>
#include <optional>
#include <thread>

#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

namespace periSlide {

namespace fs = std::filesystem;

namespace {

constexpr int requestTag = 1, assignTag = 2;
constexpr int noMember = -1;

struct Report {
    int index = noMember; // the member just run, or noMember on the first request
    int failed = 0;
};

} // namespace

int runStudyWithMpi(const fs::path& root, const StudyManifest& manifest, const RunSelection& selection, int threads, int* argc,
                    char*** argv, std::ostream& log)
{
    int provided = 0;
    MPI_Init_thread(argc, argv, MPI_THREAD_SINGLE, &provided);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const std::string me = "[rank " + std::to_string(rank) + "] ";
    int failures = 0;
    try {
        cpu_set_t set;
        CPU_ZERO(&set);
        if (::sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) < threads)
            log << me << "note: this rank may use " << CPU_COUNT(&set) << " core(s) for members of " << threads
                << " threads (mpirun binds each rank to a core by default: mpirun --bind-to none)" << std::endl;

    if (rank == 0) {
        const std::vector<std::size_t> selected = membersToRun(root, manifest, selection, true, &log);
        log << "Running " << selected.size() << " of " << manifest.members.size() << " members on " << size << " MPI ranks, "
            << threads << " thread" << (threads > 1 ? "s" : "") << " each" << std::endl;
        std::size_t next = 0, done = 0;
        int stopped = 0;
        std::optional<MemberProcess> own;
        std::size_t ownIndex = 0;
        const double t0 = monotonicSeconds();
        auto note = [&](std::size_t index, bool ok, int from) {
            ++done;
            failures += ok ? 0 : 1;
            log << me << (ok ? "finished " : "FAILED ") << manifest.members[index].name << " (rank " << from << "); " << done
                << " of " << selected.size() << " done, " << failures << " failed, " << formatDuration(monotonicSeconds() - t0)
                << std::endl;
            if (!ok) log << memberLogTail(memberPath(root, manifest.members[index].name));
        };
        while (stopped < size - 1 || next < selected.size() || own) {
            bool busy = false;
            if (!own && next < selected.size()) {
                ownIndex = selected[next++];
                const fs::path dir = memberPath(root, manifest.members[ownIndex].name);
                MemberProcess::NotStarted why;
                own = MemberProcess::start(dir, threads, &why);
                if (!own && why == MemberProcess::NotStarted::finished) {
                    note(ownIndex, true, 0);
                } else if (!own) {
                    log << me << manifest.members[ownIndex].name << " started in another process meanwhile: left to it" << std::endl;
                } else {
                    log << me << "started " << manifest.members[ownIndex].name << std::endl;
                }
                busy = true;
            }
            if (own) {
                int status = 0;
                if (::waitpid(own->pid(), &status, WNOHANG) == own->pid()) {
                    note(ownIndex, own->complete(status, manifest.keep, threads), 0);
                    own.reset();
                    busy = true;
                }
            }
            int flag = 0;
            MPI_Status st;
            MPI_Iprobe(MPI_ANY_SOURCE, requestTag, MPI_COMM_WORLD, &flag, &st);
            if (flag) {
                int report[2];
                MPI_Recv(report, 2, MPI_INT, st.MPI_SOURCE, requestTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                if (report[0] != noMember) note(static_cast<std::size_t>(report[0]), report[1] == 0, st.MPI_SOURCE);
                int assign = noMember;
                if (next < selected.size()) assign = static_cast<int>(selected[next++]);
                else ++stopped;
                MPI_Send(&assign, 1, MPI_INT, st.MPI_SOURCE, assignTag, MPI_COMM_WORLD);
                if (assign != noMember)
                    log << me << "member " << manifest.members[assign].name << " to rank " << st.MPI_SOURCE << std::endl;
                busy = true;
            }
            if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    } else {
        Report r;
        while (true) {
            int report[2] = {r.index, r.failed};
            MPI_Send(report, 2, MPI_INT, 0, requestTag, MPI_COMM_WORLD);
            int assign = noMember;
            MPI_Recv(&assign, 1, MPI_INT, 0, assignTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (assign == noMember) break;
            const fs::path dir = memberPath(root, manifest.members[assign].name);
            r.index = assign;
            r.failed = runMemberNow(dir, threads, manifest.keep) == MemberState::finished ? 0 : 1;
        }
    }
    } catch (const std::exception& e) {
        // One rank's error would leave the others waiting for it: end them all.
        log << me << "--> FATAL ERROR: " << e.what() << std::endl;
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    MPI_Bcast(&failures, 1, MPI_INT, 0, MPI_COMM_WORLD);
    MPI_Finalize();
    return failures;
}

} // namespace periSlide
