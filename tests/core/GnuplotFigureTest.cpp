// The gnuplot script kept beside a PNG redraws it as its first line says: `gnuplot NAME.gp` run in
// its folder writes NAME.png (no temporary output name, data paths valid from there), wherever
// the application that drew it ran.

#include "core/GnuplotFigure.hpp"

#include "core/ShellQuoting.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace periSlide;

TEST(GnuplotFigure, KeptScriptRedrawsThePngFromItsFolder)
{
    if (!gnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
    test::TemporaryDirectory dir;
    const auto folder = dir.path() / "case" / "postProcessing" / "figure";
    const auto data = dir.write("case/postProcessing/figure/line.dat", "0 0\n1 1\n2 4\n");
    const auto overlay = dir.write("case/overlay.dat", "0 1\n2 1\n");
    std::string why;
    // The paths as an application gives them: from its own working directory.
    ASSERT_TRUE(renderGnuplotPng(folder / "line.png",
                                 "set xlabel 'x [m]'\nset title 'it''s a title'\nplot " + gnuplotQuoted(data) + " using 1:2 with lines, " +
                                     gnuplotQuoted(overlay) + " using 1:2 with lines title 'overlay'",
                                 why, 300, 200))
        << why;
    ASSERT_TRUE(std::filesystem::exists(folder / "line.png"));

    std::ifstream in(folder / "line.gp");
    std::stringstream s;
    s << in.rdbuf();
    const std::string script = s.str();
    EXPECT_NE(script.find("run 'gnuplot line.gp' in this folder"), std::string::npos) << script;
    EXPECT_NE(script.find("set output 'line.png'"), std::string::npos) << script;
    EXPECT_EQ(script.find(".tmp"), std::string::npos) << script;
    EXPECT_NE(script.find("plot 'line.dat'"), std::string::npos) << script;
    EXPECT_NE(script.find("'../../overlay.dat'"), std::string::npos) << script;
    EXPECT_NE(script.find("'it''s a title'"), std::string::npos) << script; // not a file: as it was
    for (const auto& e : std::filesystem::directory_iterator(folder))
        EXPECT_NE(e.path().filename().string()[0], '.') << "left behind: " << e.path();

    std::filesystem::remove(folder / "line.png");
    const std::string redraw = "cd " + shellQuoted(folder.string()) + " && gnuplot line.gp 2>/dev/null";
    ASSERT_EQ(std::system(redraw.c_str()), 0);
    EXPECT_TRUE(std::filesystem::exists(folder / "line.png"));
    EXPECT_GT(std::filesystem::file_size(folder / "line.png"), 100u);
}
