// The inputs that made the fuzz targets of core (tests/fuzz) crash, exhaust memory or overflow the
// stack, kept in tests/fuzz/regressions/<target>/: each must now be refused with an InputError
// that names the file, in the ordinary build as under the sanitizers. (timeSeriesTableFuzzer has
// found nothing of its own: the table is a dictionary, whose findings are dictionaryFuzzer's.)

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/Field.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace periSlide;

namespace {

std::vector<std::filesystem::path> reproducers(const std::string& target)
{
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() / "tests/fuzz/regressions" / target))
        if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string bytesOf(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Runs `read` and expects an InputError whose message names `file`.
template <class Read> void expectInputError(Read read, const std::filesystem::path& file, const std::string& what)
{
    try {
        read();
        ADD_FAILURE() << what << ": " << file << " was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << what << ": " << e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": " << file << " gave a " << typeid(e).name() << ", not an InputError: " << e.what();
    }
}

} // namespace

TEST(FuzzRegression, dictionaryParserRefusesEachReproducer)
{
    const auto files = reproducers("dictionaryFuzzer");
    ASSERT_FALSE(files.empty());
    test::TemporaryDirectory dir;
    for (const auto& f : files) {
        const auto copy = dir.write(f.filename().string(), bytesOf(f));
        expectInputError([&] { (void)Dictionary::readFile(copy); }, copy, "Dictionary::readFile");
        // As written (for editing), substitutions are kept as words: only the nesting is refused.
        try {
            (void)Dictionary::parseAsWritten(bytesOf(copy), copy.string());
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(copy.string()), std::string::npos) << e.what();
        }
    }
}

TEST(FuzzRegression, fieldReaderRefusesEachReproducerAsEveryType)
{
    const auto files = reproducers("fieldFuzzer");
    ASSERT_FALSE(files.empty());
    test::TemporaryDirectory dir;
    for (const auto& f : files) {
        const auto copy = dir.write(f.filename().string(), bytesOf(f));
        expectInputError([&] { (void)readField<double>(copy); }, copy, "readField<double>");
        expectInputError([&] { (void)readField<label>(copy); }, copy, "readField<label>");
        expectInputError([&] { (void)readField<Vector3>(copy); }, copy, "readField<Vector3>");
        expectInputError([&] { (void)readField<SymmTensor>(copy); }, copy, "readField<SymmTensor>");
    }
}

// dictionaryFuzzer also writes what parsed and reads it back: the inputs in roundTrip/ once gave a
// text that did not read back (`1 [a b]` written as `1 (a b)`, a sized list of 1 holding 2; a
// key holding a comment mark written bare).
TEST(FuzzRegression, writtenDictionaryReadsBackToTheSameText)
{
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() / "tests/fuzz/regressions/dictionaryFuzzer/roundTrip")) {
        const std::string text = bytesOf(e.path());
        std::ostringstream first, second;
        Dictionary::parse(text, e.path().string()).write(first);
        ASSERT_NO_THROW(Dictionary::parse(first.str(), "written").write(second)) << e.path() << ":\n" << first.str();
        EXPECT_EQ(first.str(), second.str()) << e.path();
        ++n;
    }
    EXPECT_GT(n, 0u);
}

TEST(FuzzRegression, numberBeforeListIsWrittenSoThatItReadsBackAsTwoValues)
{
    const Dictionary d = Dictionary::parse("a 2 [x y z];\nb (1 [4 5] 6);\n");
    std::ostringstream os;
    d.write(os);
    const Dictionary again = Dictionary::parse(os.str());
    ASSERT_EQ(again.entry("a").values.size(), 2u) << os.str();
    EXPECT_EQ(again.entry("a").values[0].text, "2");
    EXPECT_EQ(again.entry("a").values[1].items.size(), 3u);
    const Value& b = again.entry("b").values.at(0);
    ASSERT_EQ(b.items.size(), 3u) << os.str();
    EXPECT_EQ(b.items[1].items.size(), 2u);
}

TEST(FuzzRegression, keysAndWordsThatABareWordWouldNotReadBackAreQuoted)
{
    const Dictionary d = Dictionary::parse("\"x // y\" 1;\n\"#include\" 2;\n\"$a\" (\"/*w\");\n\"a b\" { c 3; }\n");
    std::ostringstream os;
    d.write(os);
    const Dictionary again = Dictionary::parse(os.str());
    EXPECT_EQ(again.keys(), (std::vector<std::string>{"x // y", "#include", "$a", "a b"})) << os.str();
    EXPECT_EQ(again.get<std::vector<std::string>>("$a"), std::vector<std::string>{"/*w"});
    EXPECT_EQ(again.subDict("a b").get<int>("c"), 3);
}
