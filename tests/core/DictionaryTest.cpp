// Dictionaries: every syntax element parses to the values written in the text, and each kind of
// malformed input fails with an error that names file:line.

#include "ErrorOf.hpp"
#include "core/Dictionary.hpp"
#include "core/DictionaryEditor.hpp"
#include "core/FoamFile.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include <sys/stat.h>

using namespace periSlide;

namespace {

using test::errorOf;

} // namespace

TEST(Dictionary, ScalarsWordsStringsAndSwitches)
{
    auto d = Dictionary::parse(R"(
        FoamFile { version 2.0; format ascii; class dictionary; object test; }
        deltaT      1.2e-3;
        steps       500;
        negative    -7;
        model       druckerPrager;
        title       "a quoted; string";
        on1 on; off1 off; yes1 yes; no1 no; t1 true; f1 false;
    )", "test");
    EXPECT_DOUBLE_EQ(d.get<double>("deltaT"), 1.2e-3);
    EXPECT_EQ(d.get<int>("steps"), 500);
    EXPECT_EQ(d.get<long>("negative"), -7);
    EXPECT_EQ(d.get<std::string>("model"), "druckerPrager");
    EXPECT_EQ(d.get<std::string>("title"), "a quoted; string");
    EXPECT_TRUE(d.get<bool>("on1"));
    EXPECT_FALSE(d.get<bool>("off1"));
    EXPECT_TRUE(d.get<bool>("yes1"));
    EXPECT_FALSE(d.get<bool>("no1"));
    EXPECT_TRUE(d.get<bool>("t1"));
    EXPECT_FALSE(d.get<bool>("f1"));
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("class"), "dictionary");
    EXPECT_DOUBLE_EQ(d.subDict("FoamFile").get<double>("version"), 2.0);
}

TEST(Dictionary, NestedSubDictionariesKeepOrder)
{
    auto d = Dictionary::parse("stages { geostatic { endTime 5; damping 0.1; } shaking { endTime 40; } }", "t");
    const auto& stages = d.subDict("stages");
    EXPECT_EQ(stages.subDictKeys(), (std::vector<std::string>{"geostatic", "shaking"}));
    EXPECT_DOUBLE_EQ(stages.subDict("geostatic").get<double>("damping"), 0.1);
    EXPECT_DOUBLE_EQ(stages.subDict("shaking").get<double>("endTime"), 40.0);
}

TEST(Dictionary, ListsSizedListsUniformListsVectorsAndTensors)
{
    auto d = Dictionary::parse(R"(
        plain   (1 2 3.5);
        sized   3(4 5 6);
        uniform 4{2.5};
        square  [0 1 -2 0 0 0 0];
        g       (0 -9.81 0);
        g2      (0.5 -1);
        tensor  (1 2 3 4 5 6 7 8 9);
        words   (left right "base plate");
        nested  ((0 0) (60 0) (60 5));
        empty   ();
    )", "t");
    EXPECT_EQ(d.get<std::vector<double>>("plain"), (std::vector<double>{1, 2, 3.5}));
    EXPECT_EQ(d.get<std::vector<int>>("sized"), (std::vector<int>{4, 5, 6}));
    EXPECT_EQ(d.get<std::vector<double>>("uniform"), (std::vector<double>{2.5, 2.5, 2.5, 2.5}));
    EXPECT_EQ(d.get<std::vector<int>>("square"), (std::vector<int>{0, 1, -2, 0, 0, 0, 0}));
    EXPECT_EQ(d.get<Eigen::Vector3d>("g"), Eigen::Vector3d(0, -9.81, 0));
    // A 2D vector reads from (x y) and from the OpenFOAM-style (x y 0).
    EXPECT_EQ(d.get<Eigen::Vector2d>("g2"), Eigen::Vector2d(0.5, -1));
    EXPECT_EQ(d.get<Eigen::Vector2d>("g"), Eigen::Vector2d(0, -9.81));
    Eigen::Matrix3d t = d.get<Eigen::Matrix3d>("tensor");
    EXPECT_EQ(t(0, 1), 2);  // row-major, as OpenFOAM writes (xx xy xz yx ...)
    EXPECT_EQ(t(1, 0), 4);
    EXPECT_EQ(t(2, 2), 9);
    EXPECT_EQ(d.get<std::vector<std::string>>("words"), (std::vector<std::string>{"left", "right", "base plate"}));
    auto polygon = d.get<std::vector<Eigen::Vector2d>>("nested");
    ASSERT_EQ(polygon.size(), 3u);
    EXPECT_EQ(polygon[2], Eigen::Vector2d(60, 5));
    EXPECT_TRUE(d.get<std::vector<double>>("empty").empty());
}

TEST(Dictionary, CommentsAreIgnored)
{
    auto d = Dictionary::parse("a 1; // line comment b 2;\n/* block\n comment c 3; */ d /* inline */ 4;", "t");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "d"}));
    EXPECT_EQ(d.get<int>("d"), 4);
}

TEST(Dictionary, SubstitutionOfVariablesAndScopedVariables)
{
    auto d = Dictionary::parse(R"(
        H       10;
        geometry { L 60; crest (0 $H); }
        top     $H;
        length  $geometry.L;
        braced  ${geometry.L};
        inner   { copy $H; }
        vertex  $geometry.crest;
        base    { E 3e7; nu 0.25; }
        clay    { $base; nu 0.3; }
    )", "t");
    EXPECT_EQ(d.get<double>("top"), 10);
    EXPECT_EQ(d.get<double>("length"), 60);
    EXPECT_EQ(d.get<double>("braced"), 60);
    EXPECT_EQ(d.subDict("inner").get<double>("copy"), 10);  // resolved through the enclosing scope
    EXPECT_EQ(d.get<Eigen::Vector2d>("vertex"), Eigen::Vector2d(0, 10));
    EXPECT_EQ(d.subDict("clay").get<double>("E"), 3e7);     // merged from $base
    EXPECT_EQ(d.subDict("clay").get<double>("nu"), 0.3);    // and overridden after it
}

TEST(Dictionary, IncludeIsRelativeToTheIncludingFile)
{
    test::TemporaryDirectory dir;
    dir.write("case/constant/common/soil", "rho 2500; E 3e7;\n");
    auto main = dir.write("case/constant/materialProperties", "#include \"common/soil\"\nnu 0.25; Ecopy $E;\n");
    auto d = Dictionary::readFile(main);
    EXPECT_EQ(d.get<double>("rho"), 2500);
    EXPECT_EQ(d.get<double>("nu"), 0.25);
    EXPECT_EQ(d.get<double>("Ecopy"), 3e7);
    // Entries from the included file keep their own file for messages.
    EXPECT_NE(d.entry("rho").where.file.find("common/soil"), std::string::npos);
}

TEST(Dictionary, NamedDictionariesInsideLists)
{
    auto d = Dictionary::parse("regions ( slope { material soil; } base { material rock; } );", "t");
    const auto& items = d.entry("regions").values.at(0).items;
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[1].text, "base");
    EXPECT_EQ(items[1].dict->get<std::string>("material"), "rock");
}

TEST(Dictionary, DefaultsApplyOnlyWhenTheKeyIsAbsent)
{
    auto d = Dictionary::parse("m1 3;", "t");
    EXPECT_EQ(d.getOrDefault<double>("m1", 1.0), 3.0);
    EXPECT_EQ(d.getOrDefault<double>("m2", 3.0), 3.0);
    auto bad = Dictionary::parse("m1 three;", "t");
    EXPECT_NE(errorOf([&] { bad.getOrDefault<double>("m1", 1.0); }).find("expected a number"), std::string::npos);
}

TEST(Dictionary, MissingKeyListsTheKeysThatAreThere)
{
    auto d = Dictionary::parse("deltaT 1; endTime 2;", "controlDict");
    std::string msg = errorOf([&] { d.get<double>("deltat"); });
    EXPECT_NE(msg.find("missing keyword 'deltat'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("deltaT endTime"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'deltaT'"), std::string::npos) << msg;
}

TEST(Dictionary, UnknownKeysAreReportedWithTheirLine)
{
    auto d = Dictionary::parse("dx 0.5;\nlatice square;\nsets { base { type box; } }\n", "blockParticlesDict");
    d.get<double>("dx");
    d.markUsed("lattice");
    d.subDict("sets").subDict("base").get<std::string>("type");
    std::string msg = errorOf([&] { d.checkAllKeysUsed("blockParticles"); });
    EXPECT_NE(msg.find("blockParticlesDict:2:1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'latice'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'lattice'"), std::string::npos) << msg;
    // Once every key is read, nothing is reported.
    auto ok = Dictionary::parse("dx 0.5;", "t");
    ok.get<double>("dx");
    EXPECT_NO_THROW(ok.checkAllKeysUsed("blockParticles"));
}

TEST(Dictionary, WordChoicesAreChecked)
{
    auto d = Dictionary::parse("lattice hexagnal;", "t");
    std::string msg = errorOf([&] { d.getWord("lattice", {"square", "hexagonal"}); });
    EXPECT_NE(msg.find("expected one of: square hexagonal"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t:1:1"), std::string::npos) << msg;
}

// ---- malformed input: each names file:line ----------------------------------------------------

TEST(DictionaryErrors, UnclosedBraceNamesWhereItOpened)
{
    std::string msg = errorOf([] { Dictionary::parse("a 1;\nsub\n{\n  b 2;\n", "dict"); });
    EXPECT_NE(msg.find("dict:3:1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unclosed '{'"), std::string::npos) << msg;
}

TEST(DictionaryErrors, MissingSemicolon)
{
    std::string msg = errorOf([] { Dictionary::parse("sub\n{\n  a 1\n}\n", "dict"); });
    EXPECT_NE(msg.find("dict:4:1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected ';' to end the entry 'a' (begun at line 3)"), std::string::npos) << msg;
}

TEST(DictionaryErrors, BadNumberNamesTheValue)
{
    auto d = Dictionary::parse("\n\nE   3.0e7x;\n", "materialProperties");
    std::string msg = errorOf([&] { d.get<double>("E"); });
    EXPECT_NE(msg.find("materialProperties:3:5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("keyword 'E'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected a number, found word '3.0e7x'"), std::string::npos) << msg;
}

TEST(DictionaryErrors, MissingInclude)
{
    test::TemporaryDirectory dir;
    auto f = dir.write("dict", "a 1;\n#include \"nothere\"\n");
    std::string msg = errorOf([&] { Dictionary::readFile(f); });
    EXPECT_NE(msg.find("dict:2:10"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot open the included file"), std::string::npos) << msg;
}

TEST(DictionaryErrors, UnknownVariable)
{
    std::string msg = errorOf([] { Dictionary::parse("H 10;\nL $Hx;\n", "dict"); });
    EXPECT_NE(msg.find("dict:2:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown variable '$Hx'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean '$H'"), std::string::npos) << msg;
}

TEST(DictionaryErrors, SizedListWithTheWrongCount)
{
    std::string msg = errorOf([] { Dictionary::parse("\nx 3(1 2);", "dict"); });
    EXPECT_NE(msg.find("dict:2:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("declares 3 items but holds 2"), std::string::npos) << msg;
}

TEST(DictionaryErrors, UnclosedListAndComment)
{
    EXPECT_NE(errorOf([] { Dictionary::parse("x (1 2\n", "dict"); }).find("dict:1:3"), std::string::npos);
    EXPECT_NE(errorOf([] { Dictionary::parse("x 1; /* never closed", "dict"); }).find("dict:1:6"), std::string::npos);
}

TEST(DictionaryErrors, VectorWithTheWrongNumberOfComponents)
{
    auto d = Dictionary::parse("g (0 -9.81);", "dict");
    std::string msg = errorOf([&] { d.get<Eigen::Vector3d>("g"); });
    EXPECT_NE(msg.find("a list of 3 numbers"), std::string::npos) << msg;
}

TEST(Dictionary, WriteThenReadGivesTheSameValues)
{
    Dictionary d("out");
    d.setValue("deltaT", 1.2e-3);
    d.setValue("steps", 31700);
    d.setValue("name", std::string("two words"));
    d.setValue("g", Eigen::Vector3d(0, -9.81, 0));
    d.setValue("flag", true);
    d.setValue("values", std::vector<double>{0.1, 1.0 / 3.0, 2e-300});
    d.addSubDict("sub").setValue("x", 0.1 + 0.2);

    test::TemporaryDirectory dir;
    writeDictionaryFile(dir.path() / "outDict", d);
    auto back = readDictionaryFile(dir.path() / "outDict", "dictionary");
    EXPECT_EQ(back.get<double>("deltaT"), 1.2e-3);
    EXPECT_EQ(back.get<int>("steps"), 31700);
    EXPECT_EQ(back.get<std::string>("name"), "two words");
    EXPECT_EQ(back.get<Eigen::Vector3d>("g"), Eigen::Vector3d(0, -9.81, 0));
    EXPECT_TRUE(back.get<bool>("flag"));
    // Numbers are written in the shortest form that reads back exactly.
    EXPECT_EQ(back.get<std::vector<double>>("values"), (std::vector<double>{0.1, 1.0 / 3.0, 2e-300}));
    EXPECT_EQ(back.subDict("sub").get<double>("x"), 0.1 + 0.2);
    EXPECT_EQ(back.subDict("FoamFile").get<std::string>("object"), "outDict");
}

TEST(Dictionary, AsWrittenRecordsWhereEachEntryIsWritten)
{
    // The offsets are found in the text with std::string::find, independently of the parser.
    const std::string text = "a 1; // c\ns { t \"x;y\"; l (1\n 2) ; }\n#include \"missing\"\nv $a;\n";
    const Dictionary d = Dictionary::parseAsWritten(text, "t");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "s", "v"})); // the #include is not read
    const Entry& a = d.entry("a");
    EXPECT_EQ(a.extent.key, 0u);
    EXPECT_EQ(a.extent.value, 2u);
    EXPECT_EQ(a.extent.valueEnd, 3u);
    EXPECT_EQ(a.extent.end, 3u);
    const Entry& s = d.entry("s");
    EXPECT_EQ(s.extent.key, text.find("s {"));
    EXPECT_EQ(s.extent.value, text.find('{'));
    EXPECT_EQ(s.extent.end, text.find('}'));
    EXPECT_EQ(s.extent.valueEnd, text.find('}') + 1);
    const Entry& str = s.dict->entry("t");
    EXPECT_EQ(str.extent.value, text.find("\"x;y\""));
    EXPECT_EQ(str.extent.valueEnd, text.find("\"x;y\"") + 5);
    EXPECT_EQ(str.extent.end, text.find("\"x;y\"") + 5);
    const Entry& list = s.dict->entry("l");
    EXPECT_EQ(list.extent.value, text.find("(1"));
    EXPECT_EQ(list.extent.valueEnd, text.find(") ;") + 1);
    EXPECT_EQ(list.extent.end, text.find(") ;") + 2);
    EXPECT_EQ(s.dict->bodyExtent().begin, text.find('{') + 1);
    EXPECT_EQ(s.dict->bodyExtent().end, text.find('}'));
    EXPECT_EQ(s.dict->bodyExtent().lastItemEnd, text.find(") ;") + 3);
    // $a is kept as written.
    ASSERT_EQ(d.entry("v").values.size(), 1u);
    EXPECT_EQ(d.entry("v").values.front().text, "$a");
    EXPECT_EQ(d.bodyExtent().begin, 0u);
    EXPECT_EQ(d.bodyExtent().lastItemEnd, text.size() - 1);
    EXPECT_EQ(d.bodyExtent().end, text.size());
}

TEST(Dictionary, NonFiniteNumbersAreRefusedWhereTheyAreRead)
{
    const Dictionary d = Dictionary::parse("a nan;\nb inf;\nc -inf;\nv (1 nan);\nn 3;\n", "f");
    for (const char* key : {"a", "b", "c"}) {
        const std::string msg = errorOf([&] { d.get<double>(key); });
        EXPECT_NE(msg.find("f:" + std::to_string(key[0] - 'a' + 1) + ":3: keyword '" + key + "' in 'f': expected a finite number"),
                  std::string::npos) << msg;
    }
    EXPECT_NE(errorOf([&] { d.get<Eigen::Vector2d>("v"); }).find("f:4:6:"), std::string::npos);
    EXPECT_EQ(d.get<double>("n"), 3.0);
}

TEST(Dictionary, RangedReadsNameTheKeyTheLineAndTheRange)
{
    const Dictionary d = Dictionary::parse("zero 0;\nneg -2;\nangle 90;\ncount 0;\nlist (1 2 -1);\nok 45;\n", "dict");
    // Each bound checked on both sides of it: the values on the bound, just inside and outside.
    EXPECT_NE(errorOf([&] { d.get<double>("zero", Range::positive()); }).find("dict:1:6: keyword 'zero' in 'dict' must be positive (> 0), not 0"),
              std::string::npos);
    EXPECT_EQ(d.get<double>("zero", Range::nonNegative()), 0.0);
    EXPECT_NE(errorOf([&] { d.get<double>("neg", Range::nonNegative()); }).find("dict:2:5: keyword 'neg' in 'dict' must be >= 0, not -2"),
              std::string::npos);
    EXPECT_EQ(d.get<double>("neg", Range::finite()), -2.0);
    EXPECT_EQ(d.get<double>("angle", Range::inRange(0, 90)), 90.0);
    EXPECT_NE(errorOf([&] { d.get<double>("angle", Range::inRange(0, 90).openAbove().meaning("(degrees)")); })
                  .find("dict:3:7: keyword 'angle' in 'dict' must be in [0, 90) (degrees), not 90"),
              std::string::npos);
    EXPECT_EQ(d.get<double>("ok", Range::inRange(0, 90).openAbove()), 45.0);
    EXPECT_NE(errorOf([&] { d.get<int>("count", Range::atLeast(1)); }).find("dict:4:7: keyword 'count' in 'dict' must be >= 1, not 0"),
              std::string::npos);
    // A list: the item out of range is named, at its own column.
    EXPECT_NE(errorOf([&] { d.get<std::vector<double>>("list", Range::nonNegative()); }).find("dict:5:11: keyword 'list' in 'dict' (item 2) must be >= 0, not -1"),
              std::string::npos);
    // The fallback is not checked (it may mean "not given"); a present value is.
    EXPECT_EQ(d.getOrDefault<double>("absent", -1.0, Range::positive()), -1.0);
    EXPECT_NE(errorOf([&] { d.getOrDefault<double>("zero", 1.0, Range::positive()); }).find("must be positive"), std::string::npos);
    EXPECT_NE(errorOf([&] { d.get<double>("neg", Range::inRange(-1, 1).openBelow()); }).find("must be in (-1, 1]"), std::string::npos);
}

TEST(Dictionary, AMissingSemicolonIsReportedWhereItIsMissing)
{
    // `b`'s ';' forgotten: b runs on over c, and $c three lines later is undefined.
    const std::string msg = errorOf([] { Dictionary::parse("a 1;\nb 2\nc 3;\nd 4;\n\ne $c;\n", "dict"); });
    EXPECT_NE(msg.find("dict:2:3: keyword 'b': a ';' is missing after number 2: the entry runs on over 'c' (line 3), so that $c at line 6 is "
                       "undefined"),
              std::string::npos)
        << msg;
}

// A dictionary substituted into a list after a number, `(3 $sub)`, is the number and the
// dictionary: written as `(3 { ... })` it read back as the uniform list 3{...} (N{value}: the
// dictionary's first word taken as the value, then an error at its second), so that a study's
// entry factor, which writes its levels with writeValue into each member's file, could not.
TEST(Dictionary, NumberBeforeASubstitutedDictionaryReadsBackAsTwoValues)
{
    const Dictionary d = Dictionary::parse("sub { a 1; }\nx (3 $sub);\ny (-2.5 $sub 7);\n");
    for (const char* key : {"x", "y"}) {
        const Value& v = d.entry(key).values.at(0);
        std::ostringstream os;
        writeValue(os, v);
        const Dictionary again = Dictionary::parse(std::string("x ") + os.str() + ";\n", "written");
        const Value& w = again.entry("x").values.at(0);
        ASSERT_EQ(w.items.size(), v.items.size()) << os.str();
        EXPECT_DOUBLE_EQ(ValueConverter<double>::from(w.items[0], "item 0"), ValueConverter<double>::from(v.items[0], "item 0"))
            << os.str();
        ASSERT_EQ(w.items[1].kind, Value::Kind::Dictionary) << os.str();
        EXPECT_EQ(w.items[1].dict->get<int>("a"), 1);
    }
    // The whole dictionary too, twice: the second writing is the first.
    std::ostringstream first, second;
    d.write(first);
    Dictionary::parse(first.str(), "written").write(second);
    EXPECT_EQ(first.str(), second.str());
    // A word before it, `(a $sub)`, is a word and a dictionary (written bare, `a { ... }` named the
    // dictionary a); `x $sub;` is the dictionary x, as in OpenFOAM; among other values it is refused.
    const Dictionary w = Dictionary::parse("sub { a 1; }\nx (on $sub);\ny $sub;\n");
    std::ostringstream ws;
    w.write(ws);
    const Dictionary wAgain = Dictionary::parse(ws.str(), "written");
    ASSERT_EQ(wAgain.entry("x").values.at(0).items.size(), 2u) << ws.str();
    EXPECT_EQ(wAgain.entry("x").values[0].items[0].text, "on");
    EXPECT_EQ(wAgain.entry("x").values[0].items[1].dict->get<int>("a"), 1);
    EXPECT_EQ(w.subDict("y").get<int>("a"), 1);
    EXPECT_EQ(wAgain.subDict("y").get<int>("a"), 1);
    const std::string msg = errorOf([] { Dictionary::parse("sub { a 1; }\nz\n 3 $sub;\n", "dict"); });
    EXPECT_NE(msg.find("dict:3:4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not one of 2 values"), std::string::npos) << msg;
    // A size written as digits alone still makes the uniform and the sized list.
    const Dictionary u = Dictionary::parse("u (2{ { a 1; } });\ns 2(4 5);\n");
    EXPECT_EQ(u.entry("u").values.at(0).items.at(0).items.size(), 2u);
    EXPECT_EQ(u.get<std::vector<int>>("s"), (std::vector<int>{4, 5}));
}

// The values of one entry written together, as a study writes an entry's `value 2 [a b];`: the
// list after the number stays a second value (written apart, `2 (a b)` read back as one sized list).
TEST(Dictionary, ValuesOfAnEntryWrittenTogetherReadBackAsTheSameValues)
{
    const Dictionary d = Dictionary::parse("v 2 [a b];\n");
    std::ostringstream os;
    writeValues(os, d.entry("v").values);
    const Dictionary again = Dictionary::parse("v " + os.str() + ";\n");
    ASSERT_EQ(again.entry("v").values.size(), 2u) << os.str();
    EXPECT_EQ(again.entry("v").values[1].items.size(), 2u) << os.str();
}

// #include of what is not a file: a device would be read without end (/dev/zero filled the
// memory), a FIFO waited for a writer for ever, a directory read as an empty file.
TEST(DictionaryErrors, IncludeOfSomethingOtherThanAFileIsRefusedAtTheInclude)
{
    test::TemporaryDirectory dir;
    std::filesystem::create_directory(dir.path() / "folder");
    std::vector<std::pair<std::string, std::string>> targets{{(dir.path() / "folder").string(), "a directory"}};
    for (const char* device : {"/dev/zero", "/dev/urandom", "/dev/null"})
        if (std::filesystem::exists(device)) targets.push_back({device, "a device"});
    const auto fifo = dir.path() / "fifo";
    if (::mkfifo(fifo.c_str(), 0600) == 0) targets.push_back({fifo.string(), "a FIFO"});
    ASSERT_GE(targets.size(), 2u);
    for (const auto& [target, what] : targets) {
        const auto f = dir.write("dict", "a 1;\n#include \"" + target + "\"\nb 2;\n");
        const std::string msg = errorOf([&] { Dictionary::readFile(f); });
        EXPECT_NE(msg.find("dict:2:"), std::string::npos) << target << ": " << msg;
        EXPECT_NE(msg.find("it is " + what), std::string::npos) << target << ": " << msg;
        EXPECT_NE(msg.find("not a regular file"), std::string::npos) << target << ": " << msg;
    }
    // A link to a file is the file.
    std::filesystem::create_symlink(dir.write("real", "c 3;\n"), dir.path() / "link");
    EXPECT_EQ(Dictionary::readFile(dir.write("dict", "#include \"link\"\n")).get<int>("c"), 3);
}

TEST(DictionaryErrors, IncludeOfAFileLargerThanTheCapIsRefused)
{
    test::TemporaryDirectory dir;
    const auto big = dir.write("big", "");
    std::filesystem::resize_file(big, (std::uintmax_t(64) << 20) + 1); // sparse: no 64 MiB written
    const auto f = dir.write("dict", "\n#include \"big\"\n");
    const std::string msg = errorOf([&] { Dictionary::readFile(f); });
    EXPECT_NE(msg.find("dict:2:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("more than 64 MiB"), std::string::npos) << msg;
    std::filesystem::resize_file(big, std::uintmax_t(64) << 20); // at the cap: read (64 MiB of NUL bytes, which do not parse)
    EXPECT_EQ(errorOf([&] { Dictionary::readFile(f); }).find("more than 64 MiB"), std::string::npos);
}
