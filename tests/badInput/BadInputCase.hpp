#pragma once
// The bad-input suite's case: the seismic slope tutorial at dx 2 m (125 particles), its particles
// made and a short run of the solver written once per test program, copied for each test. A test
// spoils one input, runs an application, and checks what a careful user would: a non-zero exit, a
// message naming the file, the line and the key, and every file of the case as it was.

#include "TemporaryDirectory.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace periSlide::test {

class BadInputCase {
public:
    /// A fresh copy of the prepared case (made on first use).
    BadInputCase();

    const std::filesystem::path& root() const { return root_; }
    /// Replace the first line whose first word is `key` (any indentation) in `relative` by
    /// `key value;` (or, when `value` is empty, by `replacement` as it is); returns its line.
    int setEntry(const std::string& relative, const std::string& key, const std::string& value);
    int replaceLine(const std::string& relative, const std::string& key, const std::string& replacement);
    /// Run `app` on the case; the exit status (as std::system gives it) and the log (kept outside
    /// the case, so that it does not count as a change).
    int run(const std::string& app, const std::string& arguments = "");
    const std::string& log() const { return log_; }
    /// Every regular file of the case (hidden ones too), path -> contents.
    std::map<std::string, std::string> files() const;

private:
    TemporaryDirectory dir_;
    std::filesystem::path root_;
    std::string log_;
};

} // namespace periSlide::test
