#pragma once
// What a run will need, estimated before it allocates: a dx or a bin width a million times too
// small asks for terabytes, and without a limit on the process the machine swaps to a halt long
// before std::bad_alloc. The estimate is compared with the memory the machine has free.

#include "core/Error.hpp"

#include <cstdint>
#include <string>

namespace periSlide {

/// The memory a process may take now: MemAvailable of /proc/meminfo (Linux), else the physical
/// memory (sysconf), else 0 (unknown).
std::uint64_t availableMemoryBytes();

/// "3.2 GiB", "512 MiB", "1.5e+04 TiB".
std::string formatBytes(double bytes);

/// An InputError at `where` when `bytes` (the estimate of `what`, e.g. "4.1e+12 particles x 160 B")
/// is more than the machine has available (an Error where `where` names no file); nothing when
/// it fits or the memory is unknown.
void requireMemory(double bytes, const std::string& what, const SourceLocation& where, const std::string& advice);

} // namespace periSlide
