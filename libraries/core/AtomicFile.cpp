#include "core/AtomicFile.hpp"

#include "core/Error.hpp"

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace periSlide {

void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer)
{
    namespace fs = std::filesystem;
    fs::path dir = path.parent_path();
    if (!dir.empty()) {
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) throw IOError(dir.string(), "cannot create the folder: " + ec.message());
    }
    // Same folder, so that the rename cannot cross file systems; pid in the name, so that two
    // processes writing the same case never share a temporary file.
    // A count as well, so that two writes of one file before a DeferredFiles publishes them
    // do not share one either.
    static std::atomic<std::uint64_t> writes{0};
    fs::path tmp = (dir.empty() ? fs::path(".") : dir) /
                   ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(writes++));
    try {
        {
            std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
            if (!out) throw IOError(tmp.string(), "cannot create the temporary file");
            writer(out);
            out.flush();
            if (!out) throw IOError(path.string(), "writing failed (disk full?)");
        }
    } catch (...) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw;
    }
    if (DeferredFiles* later = deferredFilesOnThisThread()) {
        try {
            later->add(tmp, path);
        } catch (...) {
            std::error_code ignored;
            fs::remove(tmp, ignored); // not taken: nobody would publish or remove it
            throw;
        }
        return;
    }
    publishTemporaryFile(tmp, path);
}

DeferredFiles*& deferredFilesOnThisThread()
{
    thread_local DeferredFiles* installed = nullptr;
    return installed;
}

void publishTemporaryFile(const std::filesystem::path& temporary, const std::filesystem::path& path)
{
    auto fail = [&](const std::string& why) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw IOError(path.string(), why);
    };
    // Make the data durable before the rename publishes it (a file system that cannot sync, EINVAL,
    // is taken as it is).
    const int fd = ::open(temporary.c_str(), O_RDONLY);
    if (fd < 0) fail("cannot reopen the temporary file to sync it: " + std::string(std::strerror(errno)));
    const int synced = ::fsync(fd), syncError = errno;
    ::close(fd);
    if (synced != 0 && syncError != EINVAL) fail("cannot sync the file to disk: " + std::string(std::strerror(syncError)));
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) fail("cannot rename the temporary file into place: " + ec.message());
}

std::string readFileToString(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IOError(path.string(), "cannot open the file (does it exist?)");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

} // namespace periSlide
