#pragma once
// Atomic writes whose wait for the disk leaves the writer's path. While a DeferredPublication is
// open on a thread, writeFileAtomically() on that thread writes each file's temporary copy as
// always and leaves the rest (fsync, then the rename that publishes the file) to
// publishInBackground(), which does it on a background thread, file by file in the order written.
// The solver's time steps go on meanwhile instead of waiting for the disk at every write time.
// What a killed process leaves: the files published so far, the hidden temporary copies
// (.name.tmpPID-N) of the others, and every older file untouched. The solver writes
// restart/restartProperties last, and resumes only from a restart/ that has it: a restart is read
// complete and on disk, or not at all.

#include "core/AtomicFile.hpp"

#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace periSlide {

class DeferredPublication final : public DeferredFiles {
public:
    /// Opens it on this thread (at most one at a time on a thread: an Error otherwise).
    DeferredPublication();
    /// Publishes what is complete and waits for it; a failure of that (when wait() was not called)
    /// is written to std::cerr.
    ~DeferredPublication();
    DeferredPublication(const DeferredPublication&) = delete;
    DeferredPublication& operator=(const DeferredPublication&) = delete;

    /// Closes it on this thread and publishes the files written since it was opened, in the background.
    void publishInBackground();
    /// Waits until they are published; rethrows the first error (an IOError naming the file).
    void wait();

    /// The publication open on this thread, or nullptr.
    static DeferredPublication* current();
    /// For writeFileAtomically: the complete, closed temporary file `temporary` is to become `path`
    /// (from any thread that joined it).
    void add(std::filesystem::path temporary, std::filesystem::path path) override;

    /// While it lives on a thread, the files written there join `publication` (when not null), as
    /// if written on the thread that opened it: for one write time's files written by several
    /// threads at once. They are published in the order they were completed.
    class Joined {
    public:
        explicit Joined(DeferredPublication* publication);
        ~Joined();
        Joined(const Joined&) = delete;
        Joined& operator=(const Joined&) = delete;

    private:
        DeferredFiles* previous_;
    };

private:
    std::mutex addMutex_;
    std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;
    std::thread worker_;
    std::exception_ptr error_;
    bool open_ = true;
};

} // namespace periSlide
