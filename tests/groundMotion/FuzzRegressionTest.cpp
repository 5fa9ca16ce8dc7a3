// The inputs that made recordFuzzer (tests/fuzz) crash, kept in
// tests/fuzz/regressions/recordFuzzer/: each must now be refused by the PEER reader with an
// InputError that names the file, in the ordinary build as under the sanitizers.

#include "core/Error.hpp"
#include "groundMotion/RecordReader.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace periSlide;

TEST(FuzzRegression, peerReaderRefusesEachReproducer)
{
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() / "tests/fuzz/regressions/recordFuzzer"))
        if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty());
    for (const auto& f : files) {
        try {
            (void)readPeerRecord(f);
            ADD_FAILURE() << f << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
        } catch (const std::exception& e) {
            ADD_FAILURE() << f << ": not an InputError but " << e.what();
        }
    }
}
