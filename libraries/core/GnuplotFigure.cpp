#include "core/GnuplotFigure.hpp"

#include "core/AtomicFile.hpp"
#include "core/ShellQuoting.hpp"

#include <cstdlib>
#include <sstream>
#include <unistd.h>

namespace periSlide {

std::string gnuplotQuoted(const std::filesystem::path& p)
{
    std::string s = "'";
    for (char c : p.string()) {
        if (c == '\'') s += "''";
        else s += c;
    }
    return s + "'";
}

bool gnuplotAvailable()
{
    static const bool available = std::system("command -v gnuplot > /dev/null 2>&1") == 0;
    return available;
}

bool renderGnuplotPng(const std::filesystem::path& png, const std::string& commands, std::string& why, int width, int height)
{
    namespace fs = std::filesystem;
    const fs::path script = fs::path(png).replace_extension(".gp");
    const fs::path tmp = png.parent_path() / ("." + png.filename().string() + ".tmp" + std::to_string(::getpid()));
    std::ostringstream body;
    body << "# Made by PeriSlide; run 'gnuplot " << script.filename().string() << "' in this folder to redraw.\n"
         << "set terminal pngcairo size " << width << "," << height << " enhanced font 'Sans,11'\n"
         << "set output " << gnuplotQuoted(tmp) << "\n"
         << commands << "\nunset output\n";
    writeFileAtomically(script, [&](std::ostream& os) { os << body.str(); });

    if (!gnuplotAvailable()) {
        why = "gnuplot is not installed (apt-get install gnuplot-nox); the data and " + script.string() + " are written";
        return false;
    }
    const std::string command = "gnuplot " + shellQuoted(script.string()) + " 2>" + shellQuoted(fs::path(script).replace_extension(".log").string());
    if (std::system(command.c_str()) != 0 || !fs::exists(tmp)) {
        std::error_code ec;
        fs::remove(tmp, ec);
        why = "gnuplot failed on " + script.string() + " (see " + fs::path(script).replace_extension(".log").string() + ")";
        return false;
    }
    std::error_code ec;
    fs::rename(tmp, png, ec);
    if (ec) {
        why = "cannot rename the figure into place: " + ec.message();
        return false;
    }
    fs::remove(fs::path(script).replace_extension(".log"), ec);
    return true;
}

} // namespace periSlide
