#include "core/ShellQuoting.hpp"

namespace periSlide {

std::string shellQuoted(const std::string& s)
{
    std::string out = "'";
    for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

} // namespace periSlide
