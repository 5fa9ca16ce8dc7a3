#include "core/MemoryEstimate.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace periSlide {

std::uint64_t availableMemoryBytes()
{
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::uint64_t kB = 0;
    std::string unit;
    while (in >> key >> kB) {
        std::getline(in, unit);
        if (key == "MemAvailable:") return kB * 1024;
    }
    const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
    if (pages > 0 && size > 0) return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(size);
    return 0;
}

std::string formatBytes(double bytes)
{
    static const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
    int u = 0;
    while (u < 4 && bytes >= 1024) {
        bytes /= 1024;
        ++u;
    }
    char text[32];
    std::snprintf(text, sizeof text, bytes < 1e4 ? "%.3g %s" : "%.2g %s", bytes, units[u]);
    return text;
}

void requireMemory(double bytes, const std::string& what, const SourceLocation& where, const std::string& advice)
{
    const std::uint64_t available = availableMemoryBytes();
    if (available == 0 || (std::isfinite(bytes) && bytes <= static_cast<double>(available))) return;
    const std::string message = what + " need about " + formatBytes(bytes) + " of memory; this machine has " +
                                formatBytes(static_cast<double>(available)) + " available" + (advice.empty() ? "" : ": " + advice);
    if (where.file.empty()) throw Error(message);
    throw InputError(where, message);
}

} // namespace periSlide
