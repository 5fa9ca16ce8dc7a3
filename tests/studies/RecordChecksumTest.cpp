// The record checksum is the standard CRC-32 (ISO-HDLC, as zlib's crc32): its published check
// value for "123456789" is cbf43926, and the empty input gives 00000000.

#include "TemporaryDirectory.hpp"
#include "core/Error.hpp"
#include "studies/RecordChecksum.hpp"

#include <gtest/gtest.h>

using namespace periSlide;

TEST(RecordChecksum, IsTheStandardCrc32)
{
    test::TemporaryDirectory dir;
    EXPECT_EQ(recordChecksum(dir.write("check.txt", "123456789")), "cbf43926");
    EXPECT_EQ(recordChecksum(dir.write("empty.txt", "")), "00000000");
    // "The quick brown fox jumps over the lazy dog": 414fa339 (the common reference value).
    EXPECT_EQ(recordChecksum(dir.write("fox.txt", "The quick brown fox jumps over the lazy dog")), "414fa339");
    EXPECT_THROW(recordChecksum(dir.path() / "missing.AT2"), Error);
}
