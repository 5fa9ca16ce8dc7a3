// Fields: binary round-trips bit for bit; ascii round-trips to the written precision; malformed
// field files fail with a message that names the file and line.

#include "core/Field.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <utility>

using namespace periSlide;

namespace {

std::vector<double> randomScalars(std::size_t n)
{
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    std::vector<double> v(n);
    for (auto& x : v) x = u(rng) * std::pow(10.0, static_cast<int>(u(rng)) % 20);
    v[0] = 0.1;
    v[1] = -0.0;
    v[2] = 1e-310; // subnormal
    return v;
}

/// |a - b| within the rounding of `digits` significant digits of a.
bool equalToDigits(double a, double b, int digits)
{
    double scale = std::max(std::abs(a), std::numeric_limits<double>::min());
    return std::abs(a - b) <= 0.5 * std::pow(10.0, 1 - digits) * scale * (1 + 1e-12);
}

template <class T> std::string firstErrorOf(const std::filesystem::path& p)
{
    try {
        readField<T>(p);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(Field, BinaryRoundTripsBitForBitForEveryType)
{
    test::TemporaryDirectory dir;
    FieldWriteOptions bin{WriteFormat::binary, 6, "0"};

    auto scalars = randomScalars(1000);
    writeField(dir.path() / "s", scalars, bin);
    auto s = readField<double>(dir.path() / "s");
    ASSERT_EQ(s.size(), scalars.size());
    for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(std::memcmp(&s[i], &scalars[i], 8), 0) << i;

    std::vector<Vector3> vectors;
    for (std::size_t i = 0; i + 2 < scalars.size(); i += 3) vectors.emplace_back(scalars[i], scalars[i + 1], scalars[i + 2]);
    writeField(dir.path() / "v", vectors, bin);
    EXPECT_EQ(readField<Vector3>(dir.path() / "v"), vectors);

    std::vector<SymmTensor> tensors(100);
    for (std::size_t i = 0; i < tensors.size(); ++i)
        for (int c = 0; c < 6; ++c) tensors[i].component[c] = scalars[6 * i + c];
    writeField(dir.path() / "t", tensors, bin);
    EXPECT_EQ(readField<SymmTensor>(dir.path() / "t"), tensors);

    std::vector<label> labels{0, -1, 42, std::numeric_limits<label>::max(), std::numeric_limits<label>::min()};
    writeField(dir.path() / "l", labels, bin);
    EXPECT_EQ(readField<label>(dir.path() / "l"), labels);
    EXPECT_EQ(fieldClass(dir.path() / "l"), "labelField");
}

TEST(Field, AsciiRoundTripsToTheWrittenPrecision)
{
    test::TemporaryDirectory dir;
    auto scalars = randomScalars(500);
    for (int digits : {3, 6, 10}) {
        writeField(dir.path() / "s", scalars, {WriteFormat::ascii, digits, "0"});
        auto back = readField<double>(dir.path() / "s");
        ASSERT_EQ(back.size(), scalars.size());
        for (std::size_t i = 0; i < back.size(); ++i)
            EXPECT_TRUE(equalToDigits(scalars[i], back[i], digits)) << digits << " digits: " << scalars[i] << " vs " << back[i];
    }
    // 17 significant digits identify every double exactly.
    writeField(dir.path() / "s", scalars, {WriteFormat::ascii, 17, "0"});
    EXPECT_EQ(readField<double>(dir.path() / "s"), scalars);

    std::vector<Vector3> vectors{{0.1, -2.5, 0}, {1e-9, 3, 7}};
    writeField(dir.path() / "v", vectors, {WriteFormat::ascii, 17, "0"});
    EXPECT_EQ(readField<Vector3>(dir.path() / "v"), vectors);
    std::vector<SymmTensor> tensors(2);
    tensors[1].component = {1, 2, 3, 4, 5, 6};
    writeField(dir.path() / "t", tensors, {WriteFormat::ascii, 6, "0"});
    EXPECT_EQ(readField<SymmTensor>(dir.path() / "t"), tensors);
    std::vector<label> labels{3, 1, 4, 1, 5};
    writeField(dir.path() / "l", labels);
    EXPECT_EQ(readField<label>(dir.path() / "l"), labels);
}

TEST(Field, AsciiNumbersAreWhatPrintfGivesAtTheWrittenPrecision)
{
    // The text of each number is C's printf("%.*g") (what an iostream with setprecision writes),
    // whichever way the writer formats it; a precision of 120 is past the writer's buffer.
    test::TemporaryDirectory dir;
    std::vector<double> values = randomScalars(200);
    for (const double x : {0.0, -0.0, 1.0, -2.5, 1e-300, 4.9e-324, 1.7976931348623157e308, 123456789.0, 0.1, 1e21, -3e-7,
                           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()})
        values.push_back(x);
    for (int digits : {3, 8, 17, 40, 120}) {
        writeField(dir.path() / "s", values, {WriteFormat::ascii, digits, "0"});
        std::ifstream in(dir.path() / "s");
        std::string line;
        while (std::getline(in, line) && line != "(") {
        }
        for (const double x : values) {
            ASSERT_TRUE(std::getline(in, line));
            std::vector<char> expected(std::snprintf(nullptr, 0, "%.*g", digits, x) + 1);
            std::snprintf(expected.data(), expected.size(), "%.*g", digits, x);
            EXPECT_EQ(line, std::string(expected.data())) << digits << " digits";
        }
        ASSERT_TRUE(std::getline(in, line));
        EXPECT_EQ(line, ")");
    }
    std::vector<Vector3> vectors{{0.1, -2.5, 1e-9}};
    writeField(dir.path() / "v", vectors, {WriteFormat::ascii, 4, "0"});
    std::ifstream in(dir.path() / "v");
    std::string line;
    while (std::getline(in, line) && line != "(") {
    }
    std::getline(in, line);
    EXPECT_EQ(line, "(0.1 -2.5 1e-09)");
    std::vector<SymmTensor> tensors(1);
    tensors[0].component = {1.5, -0.0, 2e-300, 123456, 0.25, -7};
    std::vector<label> labels{0, -3, std::numeric_limits<label>::min()};
    writeField(dir.path() / "t", tensors, {WriteFormat::ascii, 3, "0"});
    writeField(dir.path() / "l", labels, {WriteFormat::ascii, 3, "0"});
    for (const auto& [file, expected] : {std::pair<std::string, std::string>{"t", "(1.5 -0 2e-300 1.23e+05 0.25 -7)"},
                                         {"l", "-9223372036854775808"}}) {
        std::ifstream f(dir.path() / file);
        std::string last, text;
        while (std::getline(f, text) && text != ")") last = text;
        EXPECT_EQ(last, expected) << file;
    }
}

TEST(Field, UniformListsRead)
{
    test::TemporaryDirectory dir;
    auto p = dir.write("u", "FoamFile { version 2.0; format ascii; class scalarField; object u; }\n4{2.5}\n");
    EXPECT_EQ(readField<double>(p), (std::vector<double>{2.5, 2.5, 2.5, 2.5}));
}

TEST(Field, MalformedFilesNameFileAndLine)
{
    test::TemporaryDirectory dir;
    const std::string header = "FoamFile { version 2.0; format ascii; class scalarField; object f; }\n";
    auto shortField = dir.write("short", header + "3\n(\n1\n2\n)\n");
    EXPECT_NE(firstErrorOf<double>(shortField).find("short:6:1: the field holds 2 values, but declares 3"), std::string::npos)
        << firstErrorOf<double>(shortField);
    auto longField = dir.write("long", header + "1\n(\n1\n2\n)\n");
    EXPECT_NE(firstErrorOf<double>(longField).find("long:5:1"), std::string::npos) << firstErrorOf<double>(longField);
    auto letter = dir.write("letter", header + "2\n(\n1\nx\n)\n");
    EXPECT_NE(firstErrorOf<double>(letter).find("letter:5:1: expected a number"), std::string::npos) << firstErrorOf<double>(letter);
    auto wrongClass = dir.write("wrong", header);
    EXPECT_NE(firstErrorOf<Vector3>(wrongClass).find("expected 'vectorField'"), std::string::npos);
    auto noHeader = dir.write("noheader", "2(1 2)");
    EXPECT_NE(firstErrorOf<double>(noHeader).find("FoamFile header"), std::string::npos);

    // A binary file cut short (a killed writer would leave this; the atomic writer never does).
    writeField(dir.path() / "b", std::vector<double>(10, 1.0), {WriteFormat::binary, 6, ""});
    std::ifstream in(dir.path() / "b", std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t dataStart = text.find("10\n(") + 4;
    std::filesystem::resize_file(dir.path() / "b", dataStart + 40); // 5 of the 10 values
    EXPECT_NE(firstErrorOf<double>(dir.path() / "b").find("shorter than the 10 values"), std::string::npos);
}

TEST(Field, WritingLeavesNoTemporaryFilesAndReplacesAtomically)
{
    test::TemporaryDirectory dir;
    writeField(dir.path() / "f", std::vector<double>{1, 2, 3});
    writeField(dir.path() / "f", std::vector<double>{4, 5});
    EXPECT_EQ(readField<double>(dir.path() / "f"), (std::vector<double>{4, 5}));
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 1);
}
