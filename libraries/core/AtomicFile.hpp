#pragma once
// Files are written to a temporary file in the same folder and renamed over the target only when
// complete, so a run killed at any moment leaves either the old file or the new one, never half.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace periSlide {

/// Write `path` atomically: `writer` fills a stream; on success the file appears at once, on any
/// failure (exception, full disk) the target is untouched and the temporary file removed. (While a
/// DeferredFiles is installed on the calling thread, e.g. parallel/DeferredPublication, only the
/// temporary copy is written here; the file appears when that one publishes it.)
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer);

/// Takes over the second half of writeFileAtomically (sync and rename) for the files written on the
/// threads where it is installed. It lives here so that the files of core need no threads of their own.
class DeferredFiles {
public:
    /// The complete, closed temporary file `temporary` is to become `path`.
    virtual void add(std::filesystem::path temporary, std::filesystem::path path) = 0;

protected:
    ~DeferredFiles() = default;
};

/// The DeferredFiles installed on this thread (nullptr: writeFileAtomically publishes at once).
DeferredFiles*& deferredFilesOnThisThread();

/// The second half of writeFileAtomically: sync the complete, closed `temporary` to disk, then
/// rename it to `path` (an IOError naming `path` if that fails; the temporary file is removed then).
void publishTemporaryFile(const std::filesystem::path& temporary, const std::filesystem::path& path);

/// Read a whole file into a string (binary-safe); an IOError names the file if it cannot.
std::string readFileToString(const std::filesystem::path& path);

} // namespace periSlide
