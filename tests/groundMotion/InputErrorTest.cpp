// Bad input in the dictionaries of prepareGroundMotion is an InputError that names the file, the
// line and the key, and says what was expected (not a plain Error without a location). Each case below is parsed from text whose line numbers the
// test knows; a Butterworth corner at the record's Nyquist frequency is lowered with a note.

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "groundMotion/GroundMotionProcessing.hpp"
#include "groundMotion/GroundMotionSource.hpp"
#include "groundMotion/SyntheticMotion.hpp"
#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <functional>

using namespace periSlide;
using periSlide::test::TemporaryDirectory;

namespace {

/// The message of the InputError that `f` throws ("" and a test failure if it throws none or another).
std::string inputErrorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
        return "";
    }
    ADD_FAILURE() << "no error";
    return "";
}

void expectMentions(const std::string& message, const std::vector<std::string>& parts)
{
    for (const auto& p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

} // namespace

TEST(InputErrors, ProcessingSettingsNameLineAndKey)
{
    struct Case {
        std::string text, where, key;
    };
    const Case cases[] = {
        {"scaleTo none;\nendTime -1;", "processing:2", "endTime"},
        {"trimMargin -0.5;", "processing:1", "trimMargin"},
        {"taper 0;\nfilter\n{\n type bandPass; lowCorner 0.1; highCorner 20;\n order 0;\n}", "processing:5", "order"},
        {"filter { type highPass; lowCorner 0.1; order 13; }", "processing:1", "order"},
        {"filter { type bandPass;\n lowCorner 5;\n highCorner 2; }", "processing:3", "highCorner"},
        {"filter { type highPass;\n lowCorner 0; }", "processing:2", "lowCorner"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        expectMentions(inputErrorOf([&] { (void)ProcessingSettings::read(Dictionary::parse(c.text, "processing")); }),
                       {c.where, c.key});
    }
}

TEST(InputErrors, FilterCornerAtTheRecordsNyquistFrequency)
{
    // The tutorial's highCorner 25 Hz on a record of dt 0.02 s (Nyquist 25 Hz, as RSN1044): lowered
    // to 0.8 x Nyquist = 20 Hz with a note naming where it was set; the result is the filter at
    // 20 Hz exactly (the same series as asking for 20 Hz).
    StochasticParameters sp;
    const Accelerogram a = generateStochasticMotion(sp, 0.02);
    const ProcessingSettings at25 =
        ProcessingSettings::read(Dictionary::parse("filter\n{\n type bandPass; lowCorner 0.1;\n highCorner 25;\n}", "processing"));
    const ProcessingSettings at20 =
        ProcessingSettings::read(Dictionary::parse("filter { type bandPass; lowCorner 0.1; highCorner 20; }", "processing"));
    std::vector<std::string> log;
    const Accelerogram x = processGroundMotion(a, at25, &log);
    const Accelerogram y = processGroundMotion(a, at20);
    ASSERT_EQ(log.size(), 1u);
    expectMentions(log[0], {"processing:4", "lowered to 20 Hz", "Nyquist frequency 25 Hz"});
    EXPECT_EQ(x.values, y.values);
    // A high-pass corner above Nyquist cannot be lowered: an error at lowCorner.
    const ProcessingSettings hp = ProcessingSettings::read(Dictionary::parse("filter {\n type highPass;\n lowCorner 30; }", "processing"));
    expectMentions(inputErrorOf([&] { (void)processGroundMotion(a, hp); }), {"processing:3", "lowCorner 30 Hz", "Nyquist"});
}

TEST(InputErrors, SyntheticParametersNameLineAndKey)
{
    struct Case {
        std::string text, where, key;
    };
    const Case cases[] = {
        {"model pulse;\ngamma 1;", "synthetic:2", "gamma must be > 1"},
        {"model pulse;\nfrequency 0;", "synthetic:2", "frequency"},
        {"model pulse;\namplitude -1;", "synthetic:2", "amplitude"},
        {"model pulse; deltaT 0.01;\nfrequency (0.5 60);", "synthetic:2", "frequency"}, // 60 Hz > Nyquist 50 Hz
        {"model pulse;\nbackground -0.1;", "synthetic:2", "background"},
        {"model stochastic;\n\ngroundDamping 1.2;", "synthetic:3", "groundDamping"},
        {"model stochastic;\nduration -5;", "synthetic:2", "duration"},
        {"model stochastic;\ndeltaT 0;", "synthetic:2", "deltaT"},
        {"model stochastic;\nPGA 0;", "synthetic:2", "PGA"},
        {"model stochastic;\nenvelopePeakFraction (0.2 1.5);", "synthetic:2", "envelopePeakFraction"},
        {"model stochastic; deltaT 0.01;\ndominantFrequency 70;", "synthetic:2", "dominantFrequency"},
        {"model stochastic;\nhighPassFrequency -1;", "synthetic:2", "highPassFrequency"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        expectMentions(inputErrorOf([&] { (void)loadSyntheticMotion(Dictionary::parse(c.text, "synthetic")); }), {c.where, c.key});
    }
}

TEST(InputErrors, RecordUnitsAndValueListSettings)
{
    TemporaryDirectory tmp;
    tmp.write("motion.txt", "0 0.1\n0.01 0.2\n0.02 0.3\n");
    tmp.write("values.txt", "header\n0.1 0.2 0.3\n");
    struct Case {
        std::string text, where, what;
    };
    const Case cases[] = {
        {"file \"motion.txt\";", "record:1", "give 'units'"},                       // missing units: the dictionary
        {"file \"motion.txt\";\nunits furlongs;", "record:2", "furlongs"},         // unknown units: the key
        {"file \"motion.txt\";\nquantity velocity;\nunits g;", "record:3", "units 'g'"}, // units of another quantity
        {"file \"values.txt\"; format valueList; units g;", "record:1", "needs its time step"},
        {"file \"values.txt\"; format valueList; units g;\ndt -0.01;", "record:2", "dt (s) must be positive"},
        {"file \"values.txt\"; format valueList; units g; dt 0.01;\nheaderLines -1;", "record:2", "headerLines"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        expectMentions(inputErrorOf([&] { (void)loadRecordMotion(Dictionary::parse(c.text, "record"), tmp.path()); }),
                       {c.where, c.what});
    }
    // And the good ones read.
    EXPECT_EQ(loadRecordMotion(Dictionary::parse("file \"motion.txt\"; units g;", "record"), tmp.path()).acceleration.size(), 3u);
    EXPECT_EQ(loadRecordMotion(Dictionary::parse("file \"values.txt\"; format valueList; units g; dt 0.01; headerLines 1;", "record"),
                               tmp.path())
                  .acceleration.size(),
              3u);
}
