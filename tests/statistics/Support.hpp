#pragma once
// Helpers of the statistics tests: python3 run from the test (its standard library is the
// independent reference), samples drawn with the test's own generator, the tables read back.

#include "TemporaryDirectory.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace periSlide::test {

inline bool pythonAvailable()
{
    static const bool available = std::system("command -v python3 > /dev/null 2>&1") == 0;
    return available;
}

/// The standard output of `python3 script`; fails the test (and returns "") if python3 fails.
inline std::string runPython(const std::string& script)
{
    TemporaryDirectory dir;
    const auto file = dir.write("check.py", script);
    const std::string command = "python3 '" + file.string() + "' 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) {
        ADD_FAILURE() << "cannot run python3";
        return "";
    }
    std::string out;
    char buffer[4096];
    while (std::size_t got = std::fread(buffer, 1, sizeof(buffer), pipe)) out.append(buffer, got);
    const int status = ::pclose(pipe);
    EXPECT_EQ(status, 0) << "python3 failed:\n" << out;
    return out;
}

/// A python list literal holding exactly these doubles (repr-exact: 17 significant digits).
inline std::string pythonList(const std::vector<double>& x)
{
    std::ostringstream os;
    os.precision(17);
    os << "[";
    for (std::size_t i = 0; i < x.size(); ++i) os << (i ? ", " : "") << x[i];
    return os.str() + "]";
}

inline std::vector<double> parseNumbers(const std::string& text)
{
    std::istringstream is(text);
    std::vector<double> out;
    std::string word;
    while (is >> word) out.push_back(std::stod(word));
    return out;
}

/// Uniform in [0, 1) from the top 53 bits (the test's own mapping, not the library's).
inline double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

inline std::vector<double> uniformSample(std::size_t n, std::uint64_t seed)
{
    std::mt19937_64 g(seed);
    std::vector<double> x(n);
    for (double& v : x) v = uniform01(g);
    return x;
}

/// Standard normal draws (Box-Muller on the test's uniforms), times sd plus mean.
inline std::vector<double> normalSample(std::size_t n, std::uint64_t seed, double mean = 0, double sd = 1)
{
    std::mt19937_64 g(seed);
    std::vector<double> x;
    while (x.size() < n) {
        const double u1 = 1 - uniform01(g), u2 = uniform01(g);
        const double r = std::sqrt(-2 * std::log(u1));
        x.push_back(mean + sd * r * std::cos(2 * M_PI * u2));
        if (x.size() < n) x.push_back(mean + sd * r * std::sin(2 * M_PI * u2));
    }
    return x;
}

/// A gnuplot table: blocks (separated by blank lines) of rows of words; comment lines skipped.
using Row = std::vector<std::string>;
inline std::vector<std::vector<Row>> readBlocks(const std::filesystem::path& file)
{
    std::ifstream in(file);
    EXPECT_TRUE(in.good()) << "cannot read " << file;
    std::vector<std::vector<Row>> blocks(1);
    std::string line;
    int blank = 0;
    while (std::getline(in, line)) {
        if (line.empty()) {
            ++blank;
            continue;
        }
        if (line[0] == '#') continue;
        if (blank >= 2 && !blocks.back().empty()) blocks.emplace_back();
        blank = 0;
        std::istringstream ls(line);
        Row row;
        std::string w;
        while (ls >> w) row.push_back(w);
        blocks.back().push_back(row);
    }
    return blocks;
}

inline double number(const std::string& word) { return word == "nan" ? std::numeric_limits<double>::quiet_NaN() : std::stod(word); }

inline std::string errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

inline bool isPng(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    char magic[8] = {};
    in.read(magic, 8);
    return in.gcount() == 8 && std::string(magic, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

} // namespace periSlide::test
