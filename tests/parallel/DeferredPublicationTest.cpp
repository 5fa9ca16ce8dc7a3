// DeferredPublication: files written while it is open appear only when it publishes them, in the
// order written; a failure stops the rest and is reported by wait(), naming the file.

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "parallel/DeferredPublication.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {
std::vector<std::string> namesIn(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}
void write(const fs::path& path, const std::string& text)
{
    writeFileAtomically(path, [&](std::ostream& os) { os << text; });
}
} // namespace

TEST(DeferredPublication, FilesAppearWhenPublishedAndNotBefore)
{
    test::TemporaryDirectory dir;
    write(dir.path() / "a", "old a");
    {
        DeferredPublication publication;
        EXPECT_EQ(DeferredPublication::current(), &publication);
        write(dir.path() / "a", "new a");
        write(dir.path() / "b", "b");
        // Not yet: the old a, no b, and the two hidden temporary copies.
        EXPECT_EQ(readFileToString(dir.path() / "a"), "old a");
        EXPECT_FALSE(fs::exists(dir.path() / "b"));
        EXPECT_EQ(namesIn(dir.path()).size(), 3u);
        publication.publishInBackground();
        EXPECT_EQ(DeferredPublication::current(), nullptr);
        publication.wait();
        EXPECT_EQ(readFileToString(dir.path() / "a"), "new a");
        EXPECT_EQ(readFileToString(dir.path() / "b"), "b");
        EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"a", "b"}));
        // Closed: a write now is published at once.
        write(dir.path() / "c", "c");
        EXPECT_EQ(readFileToString(dir.path() / "c"), "c");
    }
    // The destructor publishes what was written, without a wait().
    {
        DeferredPublication publication;
        write(dir.path() / "d", "d");
    }
    EXPECT_EQ(readFileToString(dir.path() / "d"), "d");
    EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"a", "b", "c", "d"}));
}

TEST(DeferredPublication, AFailureStopsTheRestAndIsReportedWithTheFile)
{
    test::TemporaryDirectory dir;
    DeferredPublication publication;
    write(dir.path() / "first", "1");
    write(dir.path() / "gone" / "second", "2");
    write(dir.path() / "third", "3");
    // The second one's folder moved away before publication: its rename must fail.
    fs::rename(dir.path() / "gone", dir.path() / "moved");
    write(dir.path() / "fourth", "4");
    try {
        publication.wait();
        FAIL() << "no error";
    } catch (const IOError& e) {
        EXPECT_NE(std::string(e.what()).find("second"), std::string::npos) << e.what();
    }
    EXPECT_EQ(readFileToString(dir.path() / "first"), "1");
    EXPECT_FALSE(fs::exists(dir.path() / "third")) << "published after a failure";
    // No temporary copy left behind of the ones not published.
    EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"first", "moved"}));
    EXPECT_EQ(namesIn(dir.path() / "moved").size(), 1u); // the second one's temporary copy moved with its folder
}

TEST(DeferredPublication, OneAtATimeOnAThread)
{
    DeferredPublication publication;
    EXPECT_THROW(DeferredPublication(), Error);
}
