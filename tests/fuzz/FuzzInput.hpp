#pragma once
// The readers under test read files (as the applications do), so each fuzz input is written to a
// file of this process first: a folder of its own in $TMPDIR (or /tmp), removed at exit.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace periSlide::fuzz {

class FuzzInput {
public:
    FuzzInput()
    {
        const char* tmp = std::getenv("TMPDIR");
        dir_ = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("periSlideFuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
    }
    ~FuzzInput()
    {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    /// Writes the bytes to <dir>/name and returns the path.
    std::filesystem::path write(const std::string& name, const std::uint8_t* data, std::size_t size) const
    {
        auto path = dir_ / name;
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        return path;
    }
    const std::filesystem::path& dir() const { return dir_; }

private:
    std::filesystem::path dir_;
};

/// One per process (libFuzzer calls the target from one thread).
inline const FuzzInput& input()
{
    static const FuzzInput in;
    return in;
}

} // namespace periSlide::fuzz
