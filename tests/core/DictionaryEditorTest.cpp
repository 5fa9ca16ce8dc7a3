// DictionaryEditor: an edit changes only the text of one entry; each file is checked byte for byte
// against the text written out here, and read back (as written and with includes and $variables
// resolved); bad edits are InputErrors naming file:line and leave the file as it was.

#include "ErrorOf.hpp"
#include "core/AtomicFile.hpp"
#include "core/DictionaryEditor.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {

// Comments (one holding ';' and braces), a comment after a value, an #include, a string holding
// ';' and braces, a sized list with a comment inside, a list over several lines, nested and
// one-line sub-dictionaries, a $variable from the included file.
const std::string original = R"(FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      testDict;
}
// A comment with a ; and { braces } that are not syntax: title "x";
#include "common"

title       "a; b { c }";   // a string with ';' and braces
deltaT      1.2e-3;         // s, a comment after the value
points      3((0 0) (1 0) /* ; */ (1 1));
table
(
    (0 1)    // first row
    (1 2)
);

solver
{
    type        dynamic;    // the stage
    limits { low 0; high $top; }   // on one line
    nested
    {
        deeper
        {
            value   7;      // seven
        }
    }
}
// ************************************************************************* //
)";

using test::errorOf;

struct Case {
    test::TemporaryDirectory dir;
    fs::path file;
    explicit Case(const std::string& text = original)
    {
        dir.write("common", "top 10;\n");
        file = dir.write("testDict", text);
    }
    std::string text() const { return readFileToString(file); }
    /// The names in the folder (a failed edit leaves no temporary file).
    std::size_t fileCount() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir.path()), {})); }
};

} // namespace

TEST(DictionaryEditor, SetsAddsAndRemovesKeepingEverythingElseByteForByte)
{
    Case c;
    setDictionaryEntry(c.file, "deltaT", "2e-3");
    setDictionaryEntry(c.file, "solver/nested/deeper/value", "8.5");
    setDictionaryEntry(c.file, "title", "\"x; y\"");
    setDictionaryEntry(c.file, "table", "((0 1) (2 3))");
    setDictionaryEntry(c.file, "points", "2((0 0) (2 2))");
    setDictionaryEntry(c.file, "solver/limits/low", " -1 ");
    addDictionaryEntry(c.file, "solver/nested/deeper/extra", "on");  // after the last entry, in its value column
    addDictionaryEntry(c.file, "solver/limits/mid", "5");            // in a dictionary on one line
    addDictionaryEntry(c.file, "output/format/precision", "8");      // two sub-dictionaries created
    removeDictionaryEntry(c.file, "solver/type");                    // the line, with its comment
    removeDictionaryEntry(c.file, "points");
    EXPECT_EQ(c.text(), R"(FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      testDict;
}
// A comment with a ; and { braces } that are not syntax: title "x";
#include "common"

title       "x; y";   // a string with ';' and braces
deltaT      2e-3;         // s, a comment after the value
table
((0 1) (2 3));

solver
{
    limits { low -1; high $top; mid 5; }   // on one line
    nested
    {
        deeper
        {
            value   8.5;      // seven
            extra   on;
        }
    }
}
output
{
    format
    {
        precision 8;
    }
}
// ************************************************************************* //
)");
    EXPECT_EQ(c.fileCount(), 2u);

    // Read back as written ...
    DictionaryEditor editor(c.file);
    EXPECT_EQ(editor.valueText("title"), "\"x; y\"");
    EXPECT_EQ(editor.valueText("solver/limits/high"), "$top");
    EXPECT_EQ(editor.valueText("solver/nested/deeper"), "{\n            value   8.5;      // seven\n            extra   on;\n        }");
    EXPECT_FALSE(editor.found("points"));
    EXPECT_EQ(editor.keywords(), (std::vector<std::string>{"FoamFile", "title", "deltaT", "table", "solver", "output"}));
    EXPECT_EQ(editor.keywords("solver/limits"), (std::vector<std::string>{"low", "high", "mid"}));
    // ... and resolved.
    const Dictionary d = Dictionary::readFile(c.file);
    EXPECT_EQ(d.get<double>("deltaT"), 2e-3);
    EXPECT_EQ(d.get<std::string>("title"), "x; y");
    EXPECT_EQ(d.get<int>("top"), 10);
    const Dictionary& limits = d.subDict("solver").subDict("limits");
    EXPECT_EQ(limits.get<int>("low"), -1);
    EXPECT_EQ(limits.get<int>("high"), 10);
    EXPECT_EQ(limits.get<int>("mid"), 5);
    EXPECT_EQ(d.subDict("solver").subDict("nested").subDict("deeper").get<double>("value"), 8.5);
    EXPECT_TRUE(d.subDict("solver").subDict("nested").subDict("deeper").get<bool>("extra"));
    EXPECT_EQ(d.subDict("output").subDict("format").get<int>("precision"), 8);
    EXPECT_EQ(d.get<std::vector<std::vector<int>>>("table"), (std::vector<std::vector<int>>{{0, 1}, {2, 3}}));
    EXPECT_FALSE(d.subDict("solver").found("type"));
}

TEST(DictionaryEditor, ValueAsWrittenAndEntryByAnyDepth)
{
    Case c;
    DictionaryEditor editor(c.file);
    EXPECT_EQ(editor.valueText("title"), "\"a; b { c }\"");
    EXPECT_EQ(editor.valueText("points"), "3((0 0) (1 0) /* ; */ (1 1))");
    EXPECT_EQ(editor.valueText("table"), "(\n    (0 1)    // first row\n    (1 2)\n)");
    EXPECT_EQ(editor.valueText("solver/limits"), "{ low 0; high $top; }");
    EXPECT_EQ(editor.entry("solver/nested/deeper/value").where.line, 28);
    EXPECT_EQ(editor.keyPathAnyDepth("value"), "solver/nested/deeper/value");
    EXPECT_EQ(editor.keyPathAnyDepth("deltaT"), "deltaT");
    EXPECT_EQ(editor.keyPathAnyDepth("solver/type"), "solver/type");
    // Not changed by reading.
    EXPECT_FALSE(editor.changed());
    EXPECT_EQ(c.text(), original);
}

TEST(DictionaryEditor, AddsWithTheLayoutOfTheDictionary)
{
    {
        Case c("a   1;   // one\nbb  2;\n");
        addDictionaryEntry(c.file, "ccc", "3");
        addDictionaryEntry(c.file, "longkey", "4");
        EXPECT_EQ(c.text(), "a   1;   // one\nbb  2;\nccc 3;\nlongkey 4;\n");
    }
    {
        // Empty sub-dictionaries, over lines and on one line; a file without a last newline.
        Case c("a\n{\n}\nb {}\nc\t{ x 1; }");
        addDictionaryEntry(c.file, "a/x", "1");
        addDictionaryEntry(c.file, "b/y", "(1 2)");
        addDictionaryEntry(c.file, "d", "4");
        EXPECT_EQ(c.text(), "a\n{\n    x 1;\n}\nb { y (1 2); }\nc\t{ x 1; }\nd 4;\n");
    }
    {
        // An existing entry is set; a sub-dictionary takes a { ... } block.
        Case c("s\n{\n    k   1;\n}\n");
        addDictionaryEntry(c.file, "s/k", "2");
        addDictionaryEntry(c.file, "t", "{ u 3; }");
        EXPECT_EQ(c.text(), "s\n{\n    k   2;\n}\nt { u 3; }\n");
        setDictionaryEntry(c.file, "s", "{ k 5; }");
        EXPECT_EQ(c.text(), "s\n{ k 5; }\nt { u 3; }\n");
        EXPECT_EQ(Dictionary::readFile(c.file).subDict("s").get<int>("k"), 5);
    }
    {
        // An entry without a value.
        Case c("a;\nb ;\n");
        setDictionaryEntry(c.file, "a", "1");
        setDictionaryEntry(c.file, "b", "2");
        EXPECT_EQ(c.text(), "a 1;\nb 2;\n");
    }
}

TEST(DictionaryEditor, RemovesLinesOrThePartOfALine)
{
    {
        Case c("a 1; b 2;\nc 3;\n");
        removeDictionaryEntry(c.file, "b");
        EXPECT_EQ(c.text(), "a 1;\nc 3;\n");
        removeDictionaryEntry(c.file, "a");
        EXPECT_EQ(c.text(), "c 3;\n");
    }
    {
        Case c("x 0;\ns\n{\n    k 1; // one\n    m\n    (\n        1\n    );\n};\nt { u 3; v 4; }\nend 1;");
        removeDictionaryEntry(c.file, "s/m");   // a list over lines
        EXPECT_EQ(c.text(), "x 0;\ns\n{\n    k 1; // one\n};\nt { u 3; v 4; }\nend 1;");
        removeDictionaryEntry(c.file, "t/u");
        EXPECT_EQ(c.text(), "x 0;\ns\n{\n    k 1; // one\n};\nt { v 4; }\nend 1;");
        removeDictionaryEntry(c.file, "s");     // with its ';' after the '}'
        removeDictionaryEntry(c.file, "end");   // the last line, without a newline
        EXPECT_EQ(c.text(), "x 0;\nt { v 4; }\n");
    }
    {
        // A key written twice: the later one takes effect, so both go.
        Case c("d 1;\ne 2;\nd 3;\n");
        removeDictionaryEntry(c.file, "d");
        EXPECT_EQ(c.text(), "e 2;\n");
    }
}

TEST(DictionaryEditor, ErrorsNameFileAndLineAndLeaveTheFile)
{
    Case c;
    const std::string file = c.file.string();
    // A missing keyword: the keys there (line 20: the sub-dictionary) and a suggestion.
    std::string msg = errorOf([&] { setDictionaryEntry(c.file, "solver/typo", "1"); });
    EXPECT_NE(msg.find(file + ":20:1: "), std::string::npos) << msg;
    EXPECT_NE(msg.find("the keys there are: type limits nested"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'type'?"), std::string::npos) << msg;
    // A path through a value (line 12).
    msg = errorOf([&] { addDictionaryEntry(c.file, "deltaT/x", "1"); });
    EXPECT_NE(msg.find(file + ":12:1: 'deltaT' is a value"), std::string::npos) << msg;
    // A value holding ';' would end the entry early.
    msg = errorOf([&] { setDictionaryEntry(c.file, "deltaT", "1; other 2"); });
    EXPECT_NE(msg.find(file + ":12:1: the value '1; other 2'"), std::string::npos) << msg;
    // A value with a comment at its end would comment out the ';'.
    msg = errorOf([&] { setDictionaryEntry(c.file, "deltaT", "1 // s"); });
    EXPECT_NE(msg.find("a comment at its end"), std::string::npos) << msg;
    // A sub-dictionary takes a block, a value does not.
    msg = errorOf([&] { setDictionaryEntry(c.file, "solver/nested", "1"); });
    EXPECT_NE(msg.find(file + ":24:5: 'solver/nested' is a sub-dictionary"), std::string::npos) << msg;
    msg = errorOf([&] { setDictionaryEntry(c.file, "deltaT", "{ a 1; }"); });
    EXPECT_NE(msg.find(file + ":12:1: 'deltaT' is a value"), std::string::npos) << msg;
    // An edit after which the file does not read (with its variables resolved).
    msg = errorOf([&] { setDictionaryEntry(c.file, "deltaT", "$undefined"); });
    EXPECT_NE(msg.find(file + ":12:1: cannot set 'deltaT' to '$undefined'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown variable '$undefined'"), std::string::npos) << msg;
    // An entry that only the #include'd file holds.
    msg = errorOf([&] { setDictionaryEntry(c.file, "top", "11"); });
    EXPECT_NE(msg.find((c.dir.path() / "common").string() + ":1:1"), std::string::npos) << msg;
    // Remove what is not there.
    msg = errorOf([&] { removeDictionaryEntry(c.file, "solver/nested/deeper/valeu"); });
    EXPECT_NE(msg.find(file + ":26:9: missing keyword 'valeu'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'value'?"), std::string::npos) << msg;
    // A key path with an empty keyword.
    msg = errorOf([&] { setDictionaryEntry(c.file, "solver//type", "1"); });
    EXPECT_NE(msg.find("(Error, not InputError) key path 'solver//type': an empty keyword"), std::string::npos) << msg;

    EXPECT_EQ(c.text(), original);
    EXPECT_EQ(c.fileCount(), 2u);
}

TEST(DictionaryEditor, AnyDepthNeedsOneEntryOfThatName)
{
    Case c("a { deltaT 1; }\nb { deltaT 2; other 3; }\n");
    DictionaryEditor editor(c.file);
    EXPECT_EQ(editor.keyPathAnyDepth("other"), "b/other");
    std::string msg = errorOf([&] { (void)editor.keyPathAnyDepth("deltaT"); });
    EXPECT_NE(msg.find(c.file.string() + ":1:5: 'deltaT' is in 2 sub-dictionaries"), std::string::npos) << msg;
    EXPECT_NE(msg.find("a/deltaT (line 1) b/deltaT (line 2)"), std::string::npos) << msg;
    msg = errorOf([&] { (void)editor.keyPathAnyDepth("othre"); });
    EXPECT_NE(msg.find(c.file.string() + ":1:1: no entry 'othre'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'other'?"), std::string::npos) << msg;
}

TEST(DictionaryEditor, AddDoesNotReplaceASubDictionaryOfAnIncludedFile)
{
    test::TemporaryDirectory dir;
    dir.write("defaults", "solver\n{\n    type dynamic;\n}\n");
    const auto file = dir.write("dict", "#include \"defaults\"\nx 1;\n");
    const std::string msg = errorOf([&] { addDictionaryEntry(file, "solver/damping", "0.1"); });
    EXPECT_NE(msg.find((dir.path() / "defaults").string() + ":1:1: cannot add 'solver/damping'"), std::string::npos) << msg;
    // A top-level entry of the included file is overridden by one added after the #include.
    addDictionaryEntry(file, "solver", "{ type static; }");
    EXPECT_EQ(readFileToString(file), "#include \"defaults\"\nx 1;\nsolver { type static; }\n");
    EXPECT_EQ(Dictionary::readFile(file).subDict("solver").get<std::string>("type"), "static");
}
