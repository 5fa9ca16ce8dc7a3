#include "core/GnuplotFigure.hpp"

#include "core/AtomicFile.hpp"
#include "core/ShellQuoting.hpp"

#include <cstdlib>
#include <fstream>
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

namespace {

/// `commands` with every quoted string that names an existing file rewritten as that file's path
/// relative to `dir`: the script beside the PNG then finds its data from its own folder, wherever
/// the application ran (titles and labels name no file and stay as they are).
std::string pathsRelativeTo(const std::string& commands, const std::filesystem::path& dir)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path base = fs::weakly_canonical(fs::absolute(dir), ec);
    std::string out;
    std::size_t i = 0;
    while (i < commands.size()) {
        if (commands[i] != '\'') {
            out += commands[i++];
            continue;
        }
        // A single-quoted gnuplot string: '' inside stands for one quote.
        std::string text;
        std::size_t j = i + 1;
        bool closed = false;
        while (j < commands.size()) {
            if (commands[j] == '\'') {
                if (j + 1 < commands.size() && commands[j + 1] == '\'') {
                    text += '\'';
                    j += 2;
                    continue;
                }
                closed = true;
                break;
            }
            text += commands[j++];
        }
        if (!closed) {
            out += commands.substr(i);
            break;
        }
        const std::string original = commands.substr(i, j + 1 - i);
        i = j + 1;
        if (text.empty() || text.find('\n') != std::string::npos || !fs::is_regular_file(text, ec)) {
            out += original;
            continue;
        }
        const fs::path file = fs::weakly_canonical(fs::absolute(text), ec);
        const fs::path relative = ec ? fs::path() : file.lexically_relative(base);
        out += relative.empty() ? original : gnuplotQuoted(relative);
    }
    return out;
}

} // namespace

bool renderGnuplotPng(const std::filesystem::path& png, const std::string& commands, std::string& why, int width, int height)
{
    namespace fs = std::filesystem;
    const fs::path script = fs::path(png).replace_extension(".gp");
    const fs::path dir = png.parent_path().empty() ? fs::path(".") : png.parent_path();
    // The kept script draws the PNG itself, run from its folder as its first line says; gnuplot
    // renders a copy of it that writes a temporary PNG, renamed into place once complete.
    const std::string tmp = "." + png.filename().string() + ".tmp" + std::to_string(::getpid());
    const std::string renderScript = "." + script.filename().string() + ".tmp" + std::to_string(::getpid());
    const std::string body = pathsRelativeTo(commands, dir) + "\nunset output\n";
    auto header = [&](const std::string& output) {
        std::ostringstream os;
        os << "# Made by PeriSlide; run 'gnuplot " << script.filename().string() << "' in this folder to redraw "
           << png.filename().string() << ".\n"
           << "set terminal pngcairo size " << width << "," << height << " enhanced font 'Sans,11'\n"
           << "set output " << gnuplotQuoted(output) << "\n";
        return os.str();
    };
    writeFileAtomically(script, [&](std::ostream& os) { os << header(png.filename().string()) << body; });

    if (!gnuplotAvailable()) {
        why = "gnuplot is not installed (apt-get install gnuplot-nox); the data and " + script.string() + " are written";
        return false;
    }
    std::error_code ec;
    { // a scratch file, removed below: written in place (not deferred, whatever the thread does)
        std::ofstream os(dir / renderScript);
        os << header(tmp) << body;
        if (!os.flush()) {
            why = "cannot write " + (dir / renderScript).string();
            return false;
        }
    }
    const fs::path log = fs::path(script).replace_extension(".log");
    const std::string command = "cd " + shellQuoted(dir.string()) + " && gnuplot " + shellQuoted(renderScript) + " 2>" +
                                shellQuoted(log.filename().string());
    const bool ran = std::system(command.c_str()) == 0;
    fs::remove(dir / renderScript, ec);
    if (!ran || !fs::exists(dir / tmp)) {
        fs::remove(dir / tmp, ec);
        why = "gnuplot failed on " + script.string() + " (see " + log.string() + ")";
        return false;
    }
    fs::rename(dir / tmp, png, ec);
    if (ec) {
        why = "cannot rename the figure into place: " + ec.message();
        return false;
    }
    fs::remove(log, ec);
    return true;
}

} // namespace periSlide
