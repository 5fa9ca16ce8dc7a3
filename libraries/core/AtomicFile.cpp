#include "core/AtomicFile.hpp"

#include "core/DeferredPublication.hpp"
#include "core/Error.hpp"

#include <cstdio>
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
    fs::path tmp = (dir.empty() ? fs::path(".") : dir) / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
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
    if (DeferredPublication* later = DeferredPublication::current()) {
        later->add(tmp, path);
        return;
    }
    publishTemporaryFile(tmp, path);
}

void publishTemporaryFile(const std::filesystem::path& temporary, const std::filesystem::path& path)
{
    // Make the data durable before the rename publishes it.
    int fd = ::open(temporary.c_str(), O_RDONLY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw IOError(path.string(), "cannot rename the temporary file into place: " + ec.message());
    }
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
