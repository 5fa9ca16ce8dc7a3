#include "core/DictionaryEditor.hpp"

#include "core/AtomicFile.hpp"

#include <sstream>
#include <utility>

namespace periSlide {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t npos = std::string::npos;
const std::string indentStep = "    ";

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string trim(const std::string& s)
{
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string joinPath(const std::vector<std::string>& parts, std::size_t count)
{
    std::string out;
    for (std::size_t i = 0; i < count; ++i) out += (i ? "/" : "") + parts[i];
    return out;
}

std::size_t lineStart(const std::string& t, std::size_t pos)
{
    if (pos == 0) return 0;
    const auto newline = t.rfind('\n', pos - 1);
    return newline == npos ? 0 : newline + 1;
}

/// Whether only blanks stand between the start of the line and `pos`.
bool firstOnLine(const std::string& t, std::size_t pos)
{
    for (std::size_t i = lineStart(t, pos); i < pos; ++i)
        if (!isBlank(t[i])) return false;
    return true;
}

/// The blanks that begin the line of `pos`.
std::string indentationAt(const std::string& t, std::size_t pos)
{
    std::size_t i = lineStart(t, pos), end = i;
    while (end < t.size() && (t[end] == ' ' || t[end] == '\t')) ++end;
    return t.substr(i, end - i);
}

/// Just after the end of the line of `pos` when the rest of that line holds only blanks and
/// comments (the end of the text when it ends on that line), else npos.
std::size_t endOfLineIfOnlyComments(const std::string& t, std::size_t pos)
{
    std::size_t i = pos;
    while (i < t.size()) {
        if (t[i] == '\n') return i + 1;
        if (isBlank(t[i])) {
            ++i;
        } else if (t.compare(i, 2, "//") == 0) {
            const auto newline = t.find('\n', i);
            return newline == npos ? t.size() : newline + 1;
        } else if (t.compare(i, 2, "/*") == 0) {
            const auto close = t.find("*/", i + 2);
            if (close == npos || t.find('\n', i) < close) return npos; // the comment goes on to the next line
            i = close + 2;
        } else {
            return npos;
        }
    }
    return t.size();
}

std::string valueSlice(const std::string& t, const Entry& e) { return t.substr(e.extent.value, e.extent.valueEnd - e.extent.value); }

/// The entry at `parts` in `dict`, or nullptr (also for a path through a non-dictionary).
const Entry* findAtPath(const Dictionary& dict, const std::vector<std::string>& parts, std::size_t count)
{
    const Dictionary* d = &dict;
    const Entry* e = nullptr;
    for (std::size_t i = 0; i < count; ++i) {
        if (i > 0) {
            if (!e->isDictionary()) return nullptr;
            d = e->dict.get();
        }
        e = d->findEntry(parts[i]);
        if (!e) return nullptr;
    }
    return e;
}

[[noreturn]] void throwNotADictionary(const Entry& e, const std::vector<std::string>& parts, std::size_t index)
{
    throw InputError(e.where, "'" + joinPath(parts, index + 1) + "' is a value (`" + e.key + " ...;`), not a sub-dictionary, so it holds no '" +
                                  parts[index + 1] + "' (key path '" + joinPath(parts, parts.size()) + "')");
}

/// Whether `value` is one `{ ... }` block (true) or a value for `key value;` (false); an
/// InputError at `where` when it is neither (a ';' or an unbalanced bracket in it, ...).
bool checkValueText(const std::string& value, const SourceLocation& where, const std::string& keyPath)
{
    if (value.empty()) throw InputError(where, "no value given for '" + keyPath + "' (to take the entry out: remove it)");
    const bool braced = value.front() == '{';
    const std::string probe = "x " + value + (braced ? "" : "\n;"); // a comment at the end of the value ends at the newline
    std::string why;
    try {
        const Dictionary d = Dictionary::parseAsWritten(probe, "<value>");
        const Entry* e = d.entries().size() == 1 ? &d.entries().front() : nullptr; // a key written twice is stored once
        if (!e || e->extent.key != 0 || (braced ? e->extent.valueEnd : e->extent.end + 1) != probe.size() ||
            d.bodyExtent().lastItemEnd != probe.size()) {
            why = "it ends the entry early (a ';' or a '}' in it?)";
        } else if (valueSlice(probe, *e) != value) {
            why = "it does not read back as written (a comment at its end?)";
        } else {
            return braced;
        }
    } catch (const InputError& e) {
        why = e.detail();
    }
    throw InputError(where, "the value '" + value + "' for '" + keyPath + "' is not one value or one { ... } block: " + why);
}

/// Where to cut to remove the entry: its whole line(s) when it is alone on them (with the comment
/// after it), else the entry and the blanks after it (before it, when it ends its line).
std::pair<std::size_t, std::size_t> removalRange(const std::string& t, const Entry& e)
{
    std::size_t from = e.extent.key, to = e.extent.end + 1;
    if (e.isDictionary()) { // a ';' after the '}' belongs to it
        std::size_t k = to;
        while (k < t.size() && isBlank(t[k])) ++k;
        if (k < t.size() && t[k] == ';') to = k + 1;
    }
    if (firstOnLine(t, from)) {
        const std::size_t lineEnd = endOfLineIfOnlyComments(t, to);
        if (lineEnd != npos) return {lineStart(t, from), lineEnd};
    }
    std::size_t after = to;
    while (after < t.size() && isBlank(t[after])) ++after;
    if (after < t.size() && t[after] != '\n') return {from, after};
    while (from > 0 && isBlank(t[from - 1]) && !firstOnLine(t, from - 1)) --from;
    return {from, to};
}

} // namespace

// ================================================================================================
// Key paths and formatting
// ================================================================================================

std::vector<std::string> splitKeyPath(const std::string& keyPath)
{
    std::vector<std::string> parts;
    std::string part;
    for (char c : keyPath + "/") {
        if (c != '/') {
            part += c;
            continue;
        }
        if (part.empty()) throw Error("key path '" + keyPath + "': an empty keyword (write a/b/c, sub-dictionaries separated by '/')");
        parts.push_back(std::move(part));
        part.clear();
    }
    return parts;
}

const Entry& entryAtPath(const Dictionary& dict, const std::string& keyPath)
{
    const auto parts = splitKeyPath(keyPath);
    const Dictionary* d = &dict;
    const Entry* e = nullptr;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i > 0) {
            if (!e->isDictionary()) throwNotADictionary(*e, parts, i - 1);
            d = e->dict.get();
        }
        // Found without a look-up of the key log: the path is the user's (a study's entry, pdDictionary's
        // argument), not a key of an application (tests/dictionaryKeys).
        e = d->findEntry(parts[i]);
        if (!e) e = &d->entry(parts[i]); // throws: the keys there and a "did you mean"
    }
    return *e;
}

std::string formatValue(const Entry& entry)
{
    std::ostringstream os;
    if (entry.isDictionary()) {
        os << "{\n";
        entry.dict->write(os, 1);
        os << "}";
    } else {
        writeValues(os, entry.values);
    }
    return os.str();
}

std::string formatEntry(const Entry& entry)
{
    Dictionary one;
    if (entry.isDictionary()) {
        one.addSubDict(entry.key, entry.dict->clone());
    } else {
        std::vector<Value> values;
        for (const Value& v : entry.values) values.push_back(v.clone());
        one.set(entry.key, std::move(values));
    }
    std::ostringstream os;
    one.write(os);
    return os.str();
}

// ================================================================================================
// DictionaryEditor
// ================================================================================================

DictionaryEditor::DictionaryEditor(fs::path file)
    : file_(std::move(file)), original_(readFileToString(file_)), text_(original_),
      written_(Dictionary::parseAsWritten(text_, file_.string()))
{
}

bool DictionaryEditor::found(const std::string& keyPath) const
{
    const auto parts = splitKeyPath(keyPath);
    return findAtPath(written_, parts, parts.size()) != nullptr;
}

const Entry& DictionaryEditor::entry(const std::string& keyPath) const
{
    try {
        return entryAtPath(written_, keyPath);
    } catch (const InputError&) {
        // An entry that an #include'd file holds: say where, rather than that it is missing.
        std::string elsewhere;
        try {
            const Dictionary resolved = Dictionary::parse(text_, file_.string());
            const auto parts = splitKeyPath(keyPath);
            if (const Entry* e = findAtPath(resolved, parts, parts.size()); e && e->where.file != file_.string())
                elsewhere = e->where.str();
        } catch (const Error&) {
        }
        if (elsewhere.empty()) throw;
        throw InputError(SourceLocation{file_.string()}, "'" + keyPath + "' is not written in this file but in " + elsewhere +
                                                             ", a file it #includes: edit that file, or add the entry here to override it");
    }
}

std::string DictionaryEditor::valueText(const std::string& keyPath) const { return valueSlice(text_, entry(keyPath)); }

std::vector<std::string> DictionaryEditor::keywords(const std::string& keyPath) const
{
    if (keyPath.empty()) return written_.keys();
    const Entry& e = entry(keyPath);
    if (!e.isDictionary()) throw InputError(e.where, "'" + keyPath + "' is a value, not a sub-dictionary: it has no keywords");
    return e.dict->keys();
}

std::string DictionaryEditor::keyPathAnyDepth(const std::string& key) const
{
    if (key.find('/') != npos || written_.findEntry(key)) return key;
    std::vector<std::pair<std::string, const Entry*>> matches;
    std::vector<std::string> allKeys;
    auto search = [&](auto&& self, const Dictionary& d, const std::string& prefix) -> void {
        for (const Entry& e : d.entries()) {
            allKeys.push_back(e.key);
            if (e.key == key) matches.push_back({prefix + e.key, &e});
            if (e.isDictionary()) self(self, *e.dict, prefix + e.key + "/");
        }
    };
    search(search, written_, "");
    if (matches.size() == 1) return matches.front().first;
    if (matches.empty()) {
        std::string msg = "no entry '" + key + "' at the top level or in any sub-dictionary";
        const std::string guess = closestMatch(key, allKeys);
        if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
        throw InputError(written_.where(), msg);
    }
    std::string msg = "'" + key + "' is in " + std::to_string(matches.size()) + " sub-dictionaries; give its key path, one of:";
    for (const auto& [path, e] : matches) msg += " " + path + " (line " + std::to_string(e->where.line) + ")";
    throw InputError(matches.front().second->where, msg);
}

void DictionaryEditor::set(const std::string& keyPath, const std::string& valueText)
{
    const std::string value = trim(valueText);
    const Entry& e = entry(keyPath);
    const SourceLocation where = e.where;
    const bool braced = checkValueText(value, where, keyPath);
    if (braced != e.isDictionary()) {
        throw InputError(where, e.isDictionary()
                                    ? "'" + keyPath + "' is a sub-dictionary: its value is a { ... } block (or set its entries, " +
                                          keyPath + "/KEY)"
                                    : "'" + keyPath + "' is a value (`" + e.key + " ...;`): a { ... } block cannot replace it "
                                      "(remove the entry, then add it)");
    }
    std::string t = text_;
    std::string replacement = value;
    if (e.extent.value == e.extent.valueEnd && e.extent.value > 0 && !isBlank(t[e.extent.value - 1]) && t[e.extent.value - 1] != '\n')
        replacement = " " + replacement; // `key;`
    t.replace(e.extent.value, e.extent.valueEnd - e.extent.value, replacement);
    commit(std::move(t), keyPath, value, where, "set '" + keyPath + "' to '" + value + "'");
}

void DictionaryEditor::add(const std::string& keyPath, const std::string& valueText)
{
    const auto parts = splitKeyPath(keyPath);
    const Dictionary* d = &written_;
    std::size_t first = 0; // the first keyword of the path that is not written in the file
    for (; first + 1 < parts.size(); ++first) {
        const Entry* e = d->findEntry(parts[first]);
        if (!e) break;
        if (!e->isDictionary()) throwNotADictionary(*e, parts, first);
        d = e->dict.get();
    }
    if (first + 1 == parts.size() && d->findEntry(parts.back())) {
        set(keyPath, valueText);
        return;
    }
    const std::string value = trim(valueText);
    const SourceLocation where = d->where();
    const bool braced = checkValueText(value, where, keyPath);
    if (first + 1 < parts.size()) {
        // A sub-dictionary that an #include'd file holds would be replaced as a whole by the one written here.
        std::optional<SourceLocation> elsewhere;
        try {
            const Dictionary resolved = Dictionary::parse(text_, file_.string());
            if (const Entry* e = findAtPath(resolved, parts, first + 1)) elsewhere = e->where;
        } catch (const Error&) {
            // a file that does not read: commit() reports it
        }
        if (elsewhere)
            throw InputError(*elsewhere, "cannot add '" + keyPath + "': '" + joinPath(parts, first + 1) + "' comes from here, a file that " +
                                             file_.string() + " #includes; a sub-dictionary written there would replace "
                                             "this one as a whole: add the entry in this file");
    }
    commit(insertInto(*d, parts, first, value, braced), keyPath, value, where, "add '" + keyPath + "'");
}

std::string DictionaryEditor::insertInto(const Dictionary& dict, const std::vector<std::string>& parts, std::size_t first,
                                         const std::string& value, bool braced) const
{
    const std::string& t = text_;
    const BodyExtent& body = dict.bodyExtent();
    const Entry* last = nullptr; // the entry written last (a key written twice is stored once)
    for (const Entry& e : dict.entries())
        if (!last || e.extent.key > last->extent.key) last = &e;

    // Where: on a line of its own after the last item of the dictionary (after the comment on
    // that item's line), or inside the line when the dictionary is written on one line.
    std::size_t at = 0;
    bool ownLines = true;
    std::string indent, before;
    if (body.lastItemEnd > body.begin) {
        const std::size_t lineEnd = endOfLineIfOnlyComments(t, body.lastItemEnd);
        if (lineEnd != npos) {
            at = lineEnd;
            if (at == t.size() && !t.empty() && t.back() != '\n') before = "\n";
            indent = indentationAt(t, last && firstOnLine(t, last->extent.key) ? last->extent.key : body.lastItemEnd - 1);
        } else {
            at = body.lastItemEnd;
            ownLines = false;
        }
    } else if (&dict == &written_) {
        at = t.size();
        if (!t.empty() && t.back() != '\n') before = "\n";
    } else if (firstOnLine(t, body.end)) {
        at = lineStart(t, body.end);
        indent = indentationAt(t, body.end) + indentStep;
    } else {
        at = body.end;
        ownLines = false;
    }

    // The value in the column of the value of the last entry when that is on its key's line.
    std::size_t valueColumn = 0;
    if (ownLines && last && !last->isDictionary() && firstOnLine(t, last->extent.key) &&
        t.find('\n', last->extent.key) >= last->extent.value)
        valueColumn = last->extent.value - last->extent.key;
    auto entryText = [&](const std::string& key) {
        if (braced) return key + " " + value;
        return key + std::string(key.size() < valueColumn ? valueColumn - key.size() : 1, ' ') + value + ";";
    };

    std::string block;
    if (ownLines) {
        std::string in = indent;
        for (std::size_t j = first; j + 1 < parts.size(); ++j) {
            block += in + parts[j] + "\n" + in + "{\n";
            in += indentStep;
        }
        block += in + entryText(parts.back()) + "\n";
        for (std::size_t j = first; j + 1 < parts.size(); ++j) {
            in.resize(in.size() - indentStep.size());
            block += in + "}\n";
        }
    } else {
        valueColumn = 0;
        for (std::size_t j = first; j + 1 < parts.size(); ++j) block += parts[j] + " { ";
        block += entryText(parts.back());
        for (std::size_t j = first; j + 1 < parts.size(); ++j) block += " }";
        if (at > 0 && !isBlank(t[at - 1])) block = " " + block;
        if (at < t.size() && !isBlank(t[at])) block += " ";
    }
    return t.substr(0, at) + before + block + t.substr(at);
}

void DictionaryEditor::remove(const std::string& keyPath)
{
    const SourceLocation where = entry(keyPath).where;
    const auto parts = splitKeyPath(keyPath);
    // A key written twice in one dictionary: the later one takes effect; remove them all.
    std::string t = text_;
    Dictionary w = written_;
    for (const Entry* e; (e = findAtPath(w, parts, parts.size()));) {
        const auto [from, to] = removalRange(t, *e);
        t.erase(from, to - from);
        try {
            w = Dictionary::parseAsWritten(t, file_.string());
        } catch (const InputError&) {
            break; // commit() reports it
        }
    }
    commit(std::move(t), keyPath, std::nullopt, where, "remove '" + keyPath + "'");
}

void DictionaryEditor::commit(std::string newText, const std::string& keyPath, const std::optional<std::string>& valueText,
                              const SourceLocation& where, const std::string& what)
{
    const std::string file = file_.string();
    auto fail = [&](const std::string& why) {
        throw InputError(where, "cannot " + what + ": " + why + " (" + file + " is left as it was)");
    };
    const auto parts = splitKeyPath(keyPath);
    Dictionary written;
    try {
        written = Dictionary::parseAsWritten(newText, file);
    } catch (const InputError& e) {
        fail("the file would not read then: " + std::string(e.what()));
    }
    const Entry* e = findAtPath(written, parts, parts.size());
    if (!valueText) {
        if (e) fail("it is still there at " + e->where.str());
    } else {
        if (!e) fail("the entry is not found in the edited text");
        if (valueSlice(newText, *e) != *valueText) fail("it would read back as '" + valueSlice(newText, *e) + "'");
    }
    Dictionary resolved;
    try {
        resolved = Dictionary::parse(newText, file);
    } catch (const InputError& err) {
        fail("the file would not read then, with its #include files and $variables: " + std::string(err.what()));
    }
    if (valueText) {
        const Entry* r = findAtPath(resolved, parts, parts.size());
        if (!r || r->where.file != e->where.file || r->where.line != e->where.line || r->where.column != e->where.column)
            fail("the entry written at " + e->where.str() + " would not take effect: " +
                 (r ? "the one at " + r->where.str() + " overrides it" : std::string("it is not there once the #include files are read")));
    }
    text_ = std::move(newText);
    written_ = std::move(written);
}

void DictionaryEditor::write()
{
    if (!changed()) return;
    // Through a symbolic link the file it names is edited; the link stays.
    std::error_code ec;
    const fs::path target = fs::is_symlink(file_, ec) ? fs::canonical(file_) : file_;
    writeFileAtomically(target, [&](std::ostream& os) { os << text_; });
    original_ = text_;
}

// ================================================================================================
// One edit of a file
// ================================================================================================

void setDictionaryEntry(const fs::path& file, const std::string& keyPath, const std::string& valueText)
{
    DictionaryEditor editor(file);
    editor.set(keyPath, valueText);
    editor.write();
}

void addDictionaryEntry(const fs::path& file, const std::string& keyPath, const std::string& valueText)
{
    DictionaryEditor editor(file);
    editor.add(keyPath, valueText);
    editor.write();
}

void removeDictionaryEntry(const fs::path& file, const std::string& keyPath)
{
    DictionaryEditor editor(file);
    editor.remove(keyPath);
    editor.write();
}

std::string dictionaryEntryText(const fs::path& file, const std::string& keyPath) { return DictionaryEditor(file).valueText(keyPath); }

} // namespace periSlide
