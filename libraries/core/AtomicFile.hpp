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
/// DeferredPublication is open on the calling thread, only the temporary copy is written here; the
/// file appears when that publication publishes it.)
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer);

/// The second half of writeFileAtomically: sync the complete, closed `temporary` to disk, then
/// rename it to `path` (an IOError naming `path` if that fails; the temporary file is removed then).
void publishTemporaryFile(const std::filesystem::path& temporary, const std::filesystem::path& path);

/// Read a whole file into a string (binary-safe); an IOError names the file if it cannot.
std::string readFileToString(const std::filesystem::path& path);

} // namespace periSlide
