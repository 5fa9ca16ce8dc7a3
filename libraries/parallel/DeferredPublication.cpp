#include "parallel/DeferredPublication.hpp"

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"

#include <iostream>
#include <system_error>

namespace periSlide {

DeferredPublication::DeferredPublication()
{
    DeferredFiles*& installed = deferredFilesOnThisThread();
    if (installed) throw Error("DeferredPublication: one is already open on this thread");
    installed = this;
}

DeferredPublication::~DeferredPublication()
{
    // Reached without wait() when the writer leaves by an exception of its own: that one goes on,
    // and a failure of the publication is said here (a destructor does not throw).
    try {
        wait();
    } catch (const std::exception& e) {
        std::cerr << "--> FILES NOT PUBLISHED: " << e.what() << std::endl;
    } catch (...) {
        std::cerr << "--> FILES NOT PUBLISHED (unknown error)" << std::endl;
    }
}

DeferredPublication* DeferredPublication::current()
{
    return dynamic_cast<DeferredPublication*>(deferredFilesOnThisThread());
}

void DeferredPublication::add(std::filesystem::path temporary, std::filesystem::path path)
{
    const std::lock_guard<std::mutex> lock(addMutex_);
    if (!open_) throw Error("DeferredPublication: a file added after publishInBackground()");
    files_.emplace_back(std::move(temporary), std::move(path));
}

DeferredPublication::Joined::Joined(DeferredPublication* publication) : previous_(deferredFilesOnThisThread())
{
    if (publication) deferredFilesOnThisThread() = publication;
}

DeferredPublication::Joined::~Joined() { deferredFilesOnThisThread() = previous_; }

void DeferredPublication::publishInBackground()
{
    {
        const std::lock_guard<std::mutex> lock(addMutex_);
        if (!open_) return;
        open_ = false;
    }
    if (deferredFilesOnThisThread() == this) deferredFilesOnThisThread() = nullptr;
    auto publishAll = [this] {
        // In the order written, each synced before its rename; after a failure the rest are not
        // published (their temporary copies removed), as a synchronous write would have stopped there.
        for (std::size_t i = 0; i < files_.size(); ++i) {
            try {
                if (!error_) {
                    publishTemporaryFile(files_[i].first, files_[i].second);
                    continue;
                }
            } catch (...) {
                error_ = std::current_exception();
                continue; // publishTemporaryFile removed its own temporary copy
            }
            std::error_code ignored;
            std::filesystem::remove(files_[i].first, ignored);
        }
    };
    try {
        worker_ = std::thread(publishAll);
    } catch (const std::system_error&) {
        publishAll(); // no thread to be had: here and now
    }
}

void DeferredPublication::wait()
{
    if (open_) publishInBackground();
    if (worker_.joinable()) worker_.join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

} // namespace periSlide
