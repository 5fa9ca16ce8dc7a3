#pragma once
// Text put into a shell command line or script as one word, whatever it holds.

#include <string>

namespace periSlide {

/// `s` in single quotes, each ' in it written '\'' (POSIX sh).
std::string shellQuoted(const std::string& s);

} // namespace periSlide
