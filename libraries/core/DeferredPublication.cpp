#include "core/DeferredPublication.hpp"

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"

namespace periSlide {

namespace {
thread_local DeferredPublication* openOnThisThread = nullptr;
}

DeferredPublication::DeferredPublication()
{
    if (openOnThisThread) throw Error("DeferredPublication: one is already open on this thread");
    openOnThisThread = this;
}

DeferredPublication::~DeferredPublication()
{
    try {
        if (open_) publishInBackground();
        if (worker_.joinable()) worker_.join();
    } catch (...) {
        // (A destructor does not throw; wait() is where the caller learns of a failure.)
    }
}

DeferredPublication* DeferredPublication::current() { return openOnThisThread; }

void DeferredPublication::add(std::filesystem::path temporary, std::filesystem::path path)
{
    if (!open_) throw Error("DeferredPublication: a file added after publishInBackground()");
    files_.emplace_back(std::move(temporary), std::move(path));
}

void DeferredPublication::publishInBackground()
{
    if (!open_) return;
    open_ = false;
    if (openOnThisThread == this) openOnThisThread = nullptr;
    worker_ = std::thread([this] {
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
    });
}

void DeferredPublication::wait()
{
    if (open_) publishInBackground();
    if (worker_.joinable()) worker_.join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

} // namespace periSlide
