// A quoted word reads back as itself through a real POSIX shell, whatever characters it holds.

#include "core/ShellQuoting.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>

using namespace periSlide;

TEST(ShellQuoting, AQuotedWordIsOneWordToShAndReadsBackAsItself)
{
    EXPECT_EQ(shellQuoted("it's"), "'it'\\''s'");
    for (const std::string word : {"plain", "two words", "it's", "$HOME and `date`", "semi;colon \"dq\" \\ back", ""}) {
        const std::string command = "printf '%s|' " + shellQuoted(word) + " 2>&1";
        FILE* pipe = ::popen(command.c_str(), "r");
        ASSERT_NE(pipe, nullptr);
        std::string out;
        std::array<char, 256> buf{};
        while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
        ::pclose(pipe);
        EXPECT_EQ(out, word + "|") << command;
    }
}
