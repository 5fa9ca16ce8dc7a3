#include "BadInputCase.hpp"

#include "core/AtomicFile.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace periSlide::test {

namespace fs = std::filesystem;

namespace {

int runApp(const fs::path& caseDir, const std::string& app, const std::string& arguments, const fs::path& logFile)
{
    const fs::path exe = binaryDir() / "bin" / app;
    const std::string cmd = "cd '" + caseDir.string() + "' && '" + exe.string() + "' -case '" + caseDir.string() + "' " + arguments + " > '" +
                            logFile.string() + "' 2>&1";
    return std::system(cmd.c_str());
}

void rewrite(const fs::path& file, const std::vector<std::pair<std::string, std::string>>& entries)
{
    std::string text = readFileToString(file);
    for (const auto& [from, to] : entries) {
        const auto at = text.find(from);
        if (at == std::string::npos) throw std::runtime_error(file.string() + " has no '" + from + "'");
        text.replace(at, from.size(), to);
    }
    std::ofstream(file, std::ios::binary) << text;
}

// The prepared case, made once per test program: particles, the properties and two write times.
const fs::path& preparedCase()
{
    static TemporaryDirectory holder;
    static fs::path root;
    if (!root.empty()) return root;
    root = holder.path() / "slope";
    fs::copy(sourceDir() / "tutorials" / "landslide" / "seismicSlope", root, fs::copy_options::recursive);
    rewrite(root / "system" / "blockParticlesDict",
            {{"dx      0.5;", "dx      2;"}, {"twoRows 1.0;", "twoRows 4;"}, {"oneRow  0.5;", "oneRow  2;"}});
    // A short dynamic run of its own: two write times of 5 steps, no ground motion.
    std::ofstream(root / "system" / "controlDict") << "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
                                                      "writeFormat     ascii;\n"
                                                      "writePrecision  8;\n"
                                                      "timePrecision   6;\n"
                                                      "deltaT          1e-3;\n"
                                                      "endTime         0.01;\n"
                                                      "writeControl    timeStep;\n"
                                                      "writeInterval   5;\n"
                                                      "logInterval     5;\n"
                                                      "boundaryConditions\n{\n    base { set base; type fixed; }\n}\n";
    std::ofstream(root / "system" / "surfaceProfileDict") << "binWidth      4;\nminimumCount  1;\n";
    for (const char* app : {"blockParticles", "pdFoam"})
        if (runApp(root, app, "", holder.path() / ("log." + std::string(app))) != 0)
            throw std::runtime_error(std::string("the prepared case: ") + app + " failed:\n" +
                                     readFileToString(holder.path() / ("log." + std::string(app))));
    return root;
}

} // namespace

BadInputCase::BadInputCase() : root_(dir_.path() / "slope")
{
    fs::copy(preparedCase(), root_, fs::copy_options::recursive);
}

int BadInputCase::replaceLine(const std::string& relative, const std::string& key, const std::string& replacement)
{
    const fs::path file = root_ / relative;
    std::istringstream in(readFileToString(file));
    std::string line, out;
    int number = 0, found = 0;
    while (std::getline(in, line)) {
        ++number;
        std::istringstream words(line);
        std::string first;
        words >> first;
        if (!found && first == key) {
            found = number;
            out += replacement + "\n";
        } else {
            out += line + "\n";
        }
    }
    if (!found) throw std::runtime_error(file.string() + " has no line of key " + key);
    std::ofstream(file, std::ios::binary) << out;
    return found;
}

int BadInputCase::setEntry(const std::string& relative, const std::string& key, const std::string& value)
{
    return replaceLine(relative, key, key + " " + value + ";");
}

int BadInputCase::run(const std::string& app, const std::string& arguments)
{
    const fs::path logFile = dir_.path() / ("log." + app);
    const int rc = runApp(root_, app, arguments, logFile);
    log_ = readFileToString(logFile);
    return rc;
}

std::map<std::string, std::string> BadInputCase::files() const
{
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root_))
        if (e.is_regular_file()) out[e.path().lexically_relative(root_).string()] = readFileToString(e.path());
    return out;
}

} // namespace periSlide::test
