#pragma once
// A dictionary file edited in place, OpenFOAM's foamDictionary: an entry is found by its key path
// `a/b/c` (sub-dictionaries separated by '/') through the dictionary parser (so comments, strings
// holding ';', lists over several lines and nested braces are what the parser says they are), and
// an edit changes only the text of that entry's value, or adds or removes the entry: every other
// byte of the file (comments, the comment after the value on its line, layout, indentation) stays.
//
// An edit is checked before it is kept: the new text must parse (with its #include files and
// $variables), the entry must read back as the text set, and it must be the entry that takes effect
// (not overridden further down or by an #include); otherwise the text stays as it was and the edit
// is an InputError naming the file and line.

#include "core/Dictionary.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace periSlide {

/// The keywords of a key path: "a/b/c" -> {a, b, c}; an Error for an empty path or keyword.
std::vector<std::string> splitKeyPath(const std::string& keyPath);

/// The entry at `keyPath` in `dict`. InputErrors (file:line) for a missing keyword (with the keys
/// that are there and a "did you mean") and for a path through an entry that is not a sub-dictionary.
const Entry& entryAtPath(const Dictionary& dict, const std::string& keyPath);

/// Write the values of one entry (`key v1 v2 ...;`), separated by spaces, so that they read back
/// as the same values: a list or `{ ... }` after a number must not read back as the sized list
/// N(...) or the uniform list N{...}, as it would if each were written on its own (writeValue).
/// (Defined with the writer in Dictionary.cpp; declared here, with the other writers of parts of a
/// dictionary, so that core/Dictionary.hpp, which every file includes, stays as it is.)
void writeValues(std::ostream& os, const std::vector<Value>& values, int indentLevel = 0);

/// An entry's value in OpenFOAM syntax as Dictionary::write spells it (a sub-dictionary as `{ ... }`).
std::string formatValue(const Entry& entry);
/// The whole entry, `key value;` or `key { ... }`, as Dictionary::write spells it.
std::string formatEntry(const Entry& entry);

class DictionaryEditor {
public:
    /// Read the file's text (an IOError if it cannot; an InputError if it does not parse).
    explicit DictionaryEditor(std::filesystem::path file);

    const std::filesystem::path& file() const { return file_; }
    /// The text, with the edits made so far.
    const std::string& text() const { return text_; }
    bool changed() const { return text_ != original_; }

    /// Whether `keyPath` names an entry written in this file (the files it #includes not counted).
    bool found(const std::string& keyPath) const;
    /// The entry as written in this file (see entryAtPath for the errors; an entry that only an
    /// #include'd file holds is named with that file's line).
    const Entry& entry(const std::string& keyPath) const;
    /// The value as written: the text between the key and its ';' (for a sub-dictionary its
    /// `{ ... }`), comments inside it included, without the space around it.
    std::string valueText(const std::string& keyPath) const;
    /// The keywords of the sub-dictionary at `keyPath` ("": the file's top level), as written.
    std::vector<std::string> keywords(const std::string& keyPath = "") const;
    /// `key` itself when it holds a '/' or is at the top level, otherwise the key path of the one
    /// entry `key` in any sub-dictionary (the rule of etc/RunFunctions' setEntry); an InputError
    /// when there is none, or several (their paths listed).
    std::string keyPathAnyDepth(const std::string& key) const;

    /// Replace the value of an existing entry by `valueText` (a value for `key value;`; `{ ... }`
    /// for a sub-dictionary, which keeps being one).
    void set(const std::string& keyPath, const std::string& valueText);
    /// set() an existing entry, otherwise append `key valueText;` at the end of its
    /// sub-dictionary, with the indentation of the entries there, creating missing sub-dictionaries.
    void add(const std::string& keyPath, const std::string& valueText);
    /// Remove the entry: its whole line(s) (with the comment after it) when it is alone on them.
    void remove(const std::string& keyPath);

    /// Write the text to the file atomically (core/AtomicFile); nothing when it is unchanged.
    void write();

private:
    /// Keep `newText` if it parses and `keyPath` reads back as `valueText` there and is the entry
    /// that takes effect (no valueText: a removal, the entry is gone); else an InputError at `where`
    /// saying that it cannot do `what`.
    void commit(std::string newText, const std::string& keyPath, const std::optional<std::string>& valueText,
                const SourceLocation& where, const std::string& what);
    /// The text with the entry `parts[first..]` (missing sub-dictionaries first) put into `dict`.
    std::string insertInto(const Dictionary& dict, const std::vector<std::string>& parts, std::size_t first,
                           const std::string& valueText, bool braced) const;

    std::filesystem::path file_;
    std::string original_, text_;
    Dictionary written_; // text_ parsed as written
};

/// Set the value of the existing entry `keyPath` of `file` to `valueText`, the rest of the file
/// byte for byte as it was; written atomically; an InputError (file unchanged) if it cannot.
void setDictionaryEntry(const std::filesystem::path& file, const std::string& keyPath, const std::string& valueText);
/// As setDictionaryEntry, or add the entry (and missing sub-dictionaries) when it is not there.
void addDictionaryEntry(const std::filesystem::path& file, const std::string& keyPath, const std::string& valueText);
/// Remove the entry `keyPath` of `file` (an InputError when it is not there).
void removeDictionaryEntry(const std::filesystem::path& file, const std::string& keyPath);
/// The value of the entry `keyPath` of `file` as written (DictionaryEditor::valueText).
std::string dictionaryEntryText(const std::filesystem::path& file, const std::string& keyPath);

} // namespace periSlide
