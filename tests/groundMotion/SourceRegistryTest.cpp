// Ground-motion sources and record formats chosen by name: the `harmonic` source against its
// closed form, a source and a format registered by the test alone used through the dictionary
// (the format also by `auto`, from the extension it claims), and the errors for unknown names.

#include "ErrorOf.hpp"
#include "TemporaryDirectory.hpp"
#include "core/Dictionary.hpp"
#include "groundMotion/GroundMotionSource.hpp"
#include "groundMotion/RecordFormat.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

using namespace periSlide;

namespace {

// A test-only source: a constant acceleration `value` (m/s^2) for `samples` samples at 0.01 s.
class ConstantMotion final : public GroundMotionSource {
public:
    explicit ConstantMotion(const Dictionary& d) : dict_(d) {}
    LoadedMotion load(std::optional<std::uint64_t>) const override
    {
        LoadedMotion m;
        m.acceleration.dt = 0.01;
        m.acceleration.values.assign(dict_.get<int>("samples"), dict_.get<double>("value"));
        m.name = "constant";
        return m;
    }

private:
    const Dictionary& dict_;
};
const bool sourceRegistered = GroundMotionSourceRegistry::add(
    "testConstant", "a constant acceleration (test only)",
    [](const Dictionary& d, const std::filesystem::path&) { return std::make_unique<ConstantMotion>(d); });

// A test-only format: `time;value` lines, claiming the extension .TST.
class SemicolonFormat final : public RecordFormat {
public:
    std::vector<std::string> extensions() const override { return {".TST"}; }
    GroundMotionRecord read(const std::filesystem::path& file, const RecordFileOptions& o) const override
    {
        GroundMotionRecord r;
        r.source = file;
        r.format = "semicolon";
        r.units = o.units;
        r.quantity = o.quantity;
        std::ifstream in(file);
        std::string line;
        std::vector<double> t;
        while (std::getline(in, line)) {
            std::istringstream is(line);
            double time = 0, value = 0;
            char semicolon = 0;
            is >> time >> semicolon >> value;
            t.push_back(time);
            r.values.push_back(value);
        }
        r.dt = t.at(1) - t.at(0);
        return r;
    }
};
const bool formatRegistered =
    RecordFormatRegistry::add("testSemicolon", "time;value lines (test only)", [] { return std::make_unique<SemicolonFormat>(); });

} // namespace

TEST(GroundMotionSources, HarmonicIsTheSineOfItsDictionary)
{
    // a_i = A g sin(2 pi f i dt) over whole cycles: 3 cycles of 0.5 s at 0.01 s are 151 samples,
    // and the base velocity (the trapezoidal integral) is back to zero at the end.
    const Dictionary dict = Dictionary::parse("motion harmonic;\nharmonic { amplitude 0.2; frequency 2; cycles 3; deltaT 0.01; }");
    const std::string source = dict.getWord("motion", GroundMotionSourceRegistry::names());
    const LoadedMotion m = loadMotion(source, dict.entry("motion").where, dict.subDict(source), ".");
    ASSERT_EQ(m.acceleration.size(), 151u);
    EXPECT_EQ(m.acceleration.dt, 0.01);
    double v = 0;
    for (std::size_t i = 0; i < m.acceleration.size(); ++i) {
        const double expected = 0.2 * 9.80665 * std::sin(2 * std::numbers::pi * 2 * 0.01 * static_cast<double>(i));
        EXPECT_NEAR(m.acceleration.values[i], expected, 1e-13) << i;
        if (i > 0) v += 0.5 * 0.01 * (m.acceleration.values[i - 1] + m.acceleration.values[i]);
    }
    EXPECT_NEAR(v, 0.0, 1e-13);
    EXPECT_NE(test::errorOf([&] { (void)loadMotion("harmonic", {}, Dictionary::parse("amplitude 0.2; frequency 150;"), "."); })
                  .find("Nyquist"),
              std::string::npos);
}

TEST(GroundMotionSources, ASourceRegisteredElsewhereIsLoadedByName)
{
    ASSERT_TRUE(sourceRegistered);
    const Dictionary dict = Dictionary::parse("motion testConstant;\ntestConstant { value 0.7; samples 5; }");
    const std::string source = dict.getWord("motion", GroundMotionSourceRegistry::names());
    const LoadedMotion m = loadMotion(source, dict.entry("motion").where, dict.subDict(source), ".");
    EXPECT_EQ(m.acceleration.values, std::vector<double>(5, 0.7));
}

TEST(GroundMotionSources, AFormatRegisteredElsewhereReadsByNameAndByItsExtension)
{
    ASSERT_TRUE(formatRegistered);
    test::TemporaryDirectory tmp;
    tmp.write("motion.tst", "0;0.1\n0.02;-0.2\n0.04;0.05\n");
    for (const char* format : {"format testSemicolon;", "format auto;", ""}) {
        SCOPED_TRACE(format);
        const LoadedMotion m = loadRecordMotion(Dictionary::parse(std::string("file \"motion.tst\"; units g; ") + format, "record"), tmp.path());
        ASSERT_EQ(m.acceleration.size(), 3u);
        EXPECT_NEAR(m.acceleration.dt, 0.02, 1e-15);
        EXPECT_NEAR(m.acceleration.values[1], -0.2 * 9.80665, 1e-14);
        EXPECT_EQ(m.record.format, "semicolon");
    }
    EXPECT_EQ(resolvedRecordFormat("x.AT2", "auto"), "peer");
    EXPECT_EQ(resolvedRecordFormat("x.txt", "auto"), "twoColumn");
}

TEST(GroundMotionSources, UnknownNamesListTheKnownOnes)
{
    const std::string source = test::errorOf([] { (void)loadMotion("synthetc", {}, Dictionary::parse(""), "."); });
    for (const char* known : {"harmonic", "record", "synthetic"}) EXPECT_NE(source.find(known), std::string::npos) << source;
    test::TemporaryDirectory tmp;
    tmp.write("motion.txt", "0 0\n0.01 1\n");
    const std::string format =
        test::errorOf([&] { (void)loadRecordMotion(Dictionary::parse("file \"motion.txt\"; units g; format csv;", "record"), tmp.path()); });
    for (const char* known : {"auto", "peer", "twoColumn", "valueList"}) EXPECT_NE(format.find(known), std::string::npos) << format;
}
