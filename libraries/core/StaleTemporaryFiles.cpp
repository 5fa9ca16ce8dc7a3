#include "core/StaleTemporaryFiles.hpp"

#include "core/TimeDirectories.hpp"

#include <cerrno>
#include <csignal>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <vector>

namespace periSlide {

namespace fs = std::filesystem;

std::optional<long> temporaryFileWriter(const std::string& name)
{
    if (name.size() < 8 || name[0] != '.') return std::nullopt;
    const auto at = name.rfind(".tmp");
    if (at == std::string::npos || at < 2) return std::nullopt;
    const std::string rest = name.substr(at + 4); // PID-N
    const auto dash = rest.find('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 == rest.size()) return std::nullopt;
    auto digits = [](const std::string& s) { return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }); };
    if (!digits(rest.substr(0, dash)) || !digits(rest.substr(dash + 1)) || dash > 10) return std::nullopt;
    return std::stol(rest.substr(0, dash));
}

namespace {
bool running(long pid)
{
    if (pid <= 0) return true; // not a writer's: leave it
    if (pid == static_cast<long>(::getpid())) return true;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

void sweep(const fs::path& dir, bool recursive, int& removed, std::ostream& notes)
{
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> subFolders;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        std::error_code ignored;
        if (e.is_directory(ignored) && !e.is_symlink(ignored)) {
            if (recursive) subFolders.push_back(e.path());
            continue;
        }
        if (!e.is_regular_file(ignored)) continue;
        const auto pid = temporaryFileWriter(e.path().filename().string());
        if (!pid || running(*pid)) continue;
        const auto bytes = e.file_size(ignored);
        if (fs::remove(e.path(), ignored)) {
            ++removed;
            notes << "Note: removed " << e.path().string() << " (" << bytes << " bytes), the temporary copy of a write by process " << *pid
                  << ", which was stopped before it finished\n";
        }
    }
    for (const auto& sub : subFolders) sweep(sub, true, removed, notes);
}
} // namespace

int removeStaleTemporaryFiles(const fs::path& caseDir, std::ostream& notes)
{
    int removed = 0;
    sweep(caseDir, false, removed, notes);
    for (const char* sub : {"constant", "system", "postProcessing"}) sweep(caseDir / sub, true, removed, notes);
    for (const auto& t : listTimeDirectories(caseDir)) sweep(caseDir / t.name, true, removed, notes);
    return removed;
}

} // namespace periSlide
