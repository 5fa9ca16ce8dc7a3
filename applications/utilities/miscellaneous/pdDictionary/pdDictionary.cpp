// pdDictionary: read, set, add or remove one entry of a dictionary file from the command line,
// OpenFOAM's foamDictionary. An edit changes only the text of that entry (core/DictionaryEditor):
// comments and layout stay, and the file is written, atomically, once the entry reads back as set.

#include "core/Application.hpp"
#include "core/ArgumentParser.hpp"
#include "core/DictionaryEditor.hpp"

#include <cstdlib>
#include <iostream>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> actions{"value", "set", "add", "remove", "keywords"};

void printKeywords(const std::vector<std::string>& keys)
{
    for (const auto& k : keys) std::cout << k << "\n";
}

// `key value;` as written, with the key padded as Dictionary::write pads it.
std::string entryAsWritten(const Entry& e, const std::string& value)
{
    if (e.isDictionary()) return e.key + "\n" + value + "\n";
    return e.key + std::string(e.key.size() < 15 ? 16 - e.key.size() : 1, ' ') + value + ";\n";
}

} // namespace

int main(int argc, char** argv)
{
    // The keys pdDictionary looks up are the ones its user asks for, not keys of an application:
    // kept out of the key log of tests/dictionaryKeys (core/Dictionary).
    ::unsetenv("PERISLIDE_DICTIONARY_KEYS");
    return runApplication("pdDictionary", [&] {
        ArgumentParser args("pdDictionary",
                            "Print, set, add or remove an entry of a dictionary file, OpenFOAM's foamDictionary. An edit\n"
                            "changes only the text of the entry's value (comments and layout stay) and is written once\n"
                            "the file reads back with the new value. Without -entry: the file (-keywords: its keywords).");
        args.addArgument("file", "the dictionary file (a relative path from -case, if given)");
        args.addOption("entry", "KEYPATH", "the entry a/b/c (sub-dictionaries separated by '/'); alone: print `c value;`");
        args.addBoolOption("value", "print the value of the entry only");
        args.addOption("set", "VALUE", "set the value of the entry (a sub-dictionary: a { ... } block)");
        args.addOption("add", "VALUE", "set the entry, or add it (and missing sub-dictionaries) at the end of its sub-dictionary");
        args.addBoolOption("remove", "remove the entry (its line, when it is alone on it)");
        args.addBoolOption("keywords", "list the keywords of the file, or of the sub-dictionary -entry");
        args.addBoolOption("expand", "read with #include files and $variables expanded (the whole file, or with -entry)");
        args.addBoolOption("anyDepth", "-entry KEY that is not at the top level: the one entry KEY in any sub-dictionary");
        args.parse(argc, argv);

        int nActions = 0;
        for (const auto& a : actions) nActions += args.found(a);
        if (nActions > 1) throw Error("pdDictionary: give one of -value, -set, -add, -remove, -keywords");
        const bool edit = args.found("set") || args.found("add") || args.found("remove");
        if ((edit || args.found("value")) && !args.found("entry")) throw Error("pdDictionary: -value, -set, -add and -remove need -entry");
        if (edit && args.found("expand")) throw Error("pdDictionary: -expand only reads; an edit is made to the file as written");

        fs::path file = args.arguments().front();
        if (file.is_relative() && args.found("case")) file = args.casePath() / file;
        DictionaryEditor editor(file);
        std::string keyPath = args.optionOrDefault("entry", "");
        if (!keyPath.empty() && args.found("anyDepth")) keyPath = editor.keyPathAnyDepth(keyPath);

        if (edit) {
            if (args.found("set")) editor.set(keyPath, args.option("set"));
            if (args.found("add")) editor.add(keyPath, args.option("add"));
            if (args.found("remove")) editor.remove(keyPath);
            editor.write();
            return 0;
        }
        if (args.found("expand")) {
            const Dictionary dict = Dictionary::readFile(file);
            if (keyPath.empty()) {
                if (args.found("keywords")) printKeywords(dict.keys());
                else dict.write(std::cout);
                return 0;
            }
            const Entry& e = entryAtPath(dict, keyPath);
            if (args.found("keywords")) {
                if (!e.isDictionary()) throw InputError(e.where, "'" + keyPath + "' is a value, not a sub-dictionary: it has no keywords");
                printKeywords(e.dict->keys());
            } else {
                std::cout << (args.found("value") ? formatValue(e) + "\n" : formatEntry(e));
            }
            return 0;
        }
        if (args.found("keywords")) printKeywords(editor.keywords(keyPath));
        else if (keyPath.empty()) std::cout << editor.text();
        else if (args.found("value")) std::cout << editor.valueText(keyPath) << "\n";
        else std::cout << entryAsWritten(editor.entry(keyPath), editor.valueText(keyPath));
        return 0;
    });
}
