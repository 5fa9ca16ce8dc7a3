#include "core/Dictionary.hpp"
#include "core/DictionaryEditor.hpp" // writeValues

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <unistd.h>
#include <utility>

namespace periSlide {

// ================================================================================================
// Parser
// ================================================================================================

/// Recursive-descent parser over the Lexer. Substitutions ($name) are resolved while parsing,
/// against the entries already read in the enclosing dictionaries (innermost first), as OpenFOAM
/// does; so a variable must be defined before it is used. Parsing `asWritten` (to edit the text)
/// leaves out #include and `$name;` and keeps `$name` as a word.
class DictionaryParser {
public:
    DictionaryParser(std::string_view text, std::string fileName, std::vector<Dictionary*> scopes, int includeDepth,
                     bool asWritten = false)
        : lexer_(text, std::move(fileName)), scopes_(std::move(scopes)), includeDepth_(includeDepth), asWritten_(asWritten)
    {
    }

    /// Parse entries into `dict` until '}' (when `braced`) or the end of the input.
    void parseBody(Dictionary& dict, bool braced, const SourceLocation& openedAt)
    {
        if (braced) enterNested(openedAt);
        scopes_.push_back(&dict);
        if (asWritten_) dict.body_.begin = dict.body_.lastItemEnd = lexer_.position();
        while (true) {
            const Token& t = lexer_.peek();
            if (t.isEnd()) {
                if (braced)
                    throw InputError(openedAt, "unclosed '{': the dictionary opened here has no matching '}' "
                                               "before the end of " + lexer_.fileName());
                if (asWritten_) dict.body_.end = t.begin;
                break;
            }
            if (t.isPunctuation('}')) {
                if (!braced) throw InputError(t.where, "unexpected '}' with no matching '{'");
                if (asWritten_) dict.body_.end = t.begin;
                lexer_.next();
                break;
            }
            parseEntry(dict);
            if (asWritten_) dict.body_.lastItemEnd = lexer_.position();
        }
        scopes_.pop_back();
        if (braced) --nesting_;
    }

private:
    void parseEntry(Dictionary& dict)
    {
        Token keyToken = lexer_.next();
        if (keyToken.kind == Token::Kind::Punctuation) {
            if (keyToken.isPunctuation(';')) return; // a stray ';' is harmless, as in OpenFOAM
            throw InputError(keyToken.where, "expected a keyword, found " + keyToken.describe());
        }
        if (keyToken.kind == Token::Kind::Word && keyToken.text == "#include") {
            if (asWritten_) {
                Token fileToken = lexer_.next();
                if (fileToken.kind != Token::Kind::String && fileToken.kind != Token::Kind::Word)
                    throw InputError(fileToken.where, "expected a file name after #include, found " + fileToken.describe());
                return;
            }
            parseInclude(dict, keyToken);
            return;
        }
        if (keyToken.kind == Token::Kind::Word && !keyToken.text.empty() && keyToken.text[0] == '#')
            throw InputError(keyToken.where, "unknown directive '" + keyToken.text + "' (supported: #include)");
        if (keyToken.kind == Token::Kind::Word && keyToken.text.size() > 1 && keyToken.text[0] == '$') {
            // `$sub;` at keyword position merges the entries of that dictionary here.
            if (asWritten_) {
                expect(';', "after '" + keyToken.text + "'");
                return;
            }
            const Entry& source = resolve(keyToken);
            expect(';', "after '" + keyToken.text + "'");
            if (!source.isDictionary())
                throw InputError(keyToken.where, "'" + keyToken.text + "' at keyword position must name a dictionary");
            std::size_t n = 0;
            for (const Entry& e : source.dict->entries()) n += valueCount(e);
            spendExpansion(n, keyToken);
            for (const Entry& e : source.dict->entries()) dict.insert(e.clone());
            return;
        }

        Entry e;
        e.key = keyToken.text;
        e.where = keyToken.where;
        e.extent.key = keyToken.begin;
        e.extent.value = lexer_.peek().begin;
        if (lexer_.peek().isPunctuation('{')) {
            SourceLocation opened = lexer_.next().where;
            auto sub = std::make_shared<Dictionary>(dict.name() + "/" + e.key);
            sub->where_ = keyToken.where;
            parseBody(*sub, true, opened);
            e.extent.valueEnd = lexer_.position(); // just after the '}'
            e.extent.end = e.extent.valueEnd - 1;
            e.dict = std::move(sub);
            dict.insert(std::move(e));
            return;
        }
        // A value stream up to ';'.
        while (true) {
            const Token& t = lexer_.peek();
            if (t.isPunctuation(';')) {
                e.extent.end = t.begin;
                e.extent.valueEnd = lexer_.position() == keyToken.end ? t.begin : lexer_.position();
                lexer_.next();
                break;
            }
            if (t.isEnd() || t.isPunctuation('}') || t.isPunctuation('{')) {
                throw InputError(t.where, "expected ';' to end the entry '" + e.key + "' (begun at line " +
                                              std::to_string(e.where.line) + "), found " + t.describe() +
                                              "; is a ';' missing at the end of that entry?");
            }
            if (t.isPunctuation(')') || t.isPunctuation(']'))
                throw InputError(t.where, "unexpected " + t.describe() + " in the entry '" + e.key + "'");
            appendItem(e.values);
        }
        // A substituted dictionary: `outlet $inlet;` makes outlet a copy of the dictionary inlet,
        // as in OpenFOAM. Among other values (`key a $inlet;`) it would have no spelling that reads
        // back (`key a { ... };` is a ';' missing), so it is refused; in a list it is an item.
        for (std::size_t i = 0; i < e.values.size(); ++i) {
            const Value& v = e.values[i];
            if (v.kind != Value::Kind::Dictionary) continue;
            if (e.values.size() > 1)
                throw InputError(v.where, "keyword '" + e.key + "': a substituted dictionary is the whole value of an entry "
                                          "(`" + e.key + " $name;`) or an item of a list (`" + e.key + " (a $name);`), not one of " +
                                          std::to_string(e.values.size()) + " values");
            e.dict = std::move(e.values.front().dict);
            e.dict->setName(dict.name() + "/" + e.key);
            e.values.clear();
        }
        dict.insert(std::move(e));
    }

    void parseInclude(Dictionary& dict, const Token& directive)
    {
        Token fileToken = lexer_.next();
        if (fileToken.kind != Token::Kind::String && fileToken.kind != Token::Kind::Word)
            throw InputError(fileToken.where, "expected a file name after #include, found " + fileToken.describe());
        if (includeDepth_ > 32) throw InputError(directive.where, "#include nested too deeply (a file includes itself?)");
        namespace fs = std::filesystem;
        fs::path target = fileToken.text;
        if (target.is_relative()) target = fs::path(lexer_.fileName()).parent_path() / target;
        const std::string text = readIncludedFile(target, fileToken);
        // Entries of the included file go straight into this dictionary; its variables resolve
        // against the same enclosing scopes.
        std::vector<Dictionary*> outer(scopes_.begin(), scopes_.end() - 1);
        DictionaryParser included(text, target.string(), outer, includeDepth_ + 1);
        included.nesting_ = nesting_;
        included.expanded_ = expanded_;
        included.parseBody(dict, false, SourceLocation{target.string(), 1, 1});
        expanded_ = included.expanded_;
    }

    /// The text of an #include'd file. Only a regular file (or a link to one) is read: a device
    /// such as /dev/zero or /dev/urandom would be read without end, a FIFO would wait for a writer
    /// and a directory reads as empty text. Its size is capped: a dictionary is a few kB, a
    /// ground-motion table a few MB; anything larger is a mistake that would fill the memory.
    static std::string readIncludedFile(const std::filesystem::path& target, const Token& fileToken)
    {
        namespace fs = std::filesystem;
        const std::string name = "'" + target.string() + "'";
        std::error_code ec;
        const fs::file_status status = fs::status(target, ec);
        if (ec || !fs::exists(status)) throw InputError(fileToken.where, "cannot open the included file " + name + " (does it exist?)");
        if (!fs::is_regular_file(status)) {
            const char* what = fs::is_directory(status)                                        ? "a directory"
                               : fs::is_fifo(status)                                           ? "a FIFO (named pipe)"
                               : fs::is_character_file(status) || fs::is_block_file(status) ? "a device"
                               : fs::is_socket(status)                                         ? "a socket"
                                                                                               : "something other than a file";
            throw InputError(fileToken.where, "#include " + name + ": it is " + what + ", not a regular file; only a file can be included");
        }
        std::ifstream in(target, std::ios::binary);
        if (!in) throw InputError(fileToken.where, "cannot open the included file " + name + " (permissions?)");
        const auto tooLarge = [&] {
            return InputError(fileToken.where, "#include " + name + ": the file holds more than " + std::to_string(maxIncludeBytes >> 20) +
                                                   " MiB, the most an included file may hold (a dictionary is a few kB; is it the file meant?)");
        };
        if (const auto size = fs::file_size(target, ec); !ec && size > maxIncludeBytes) throw tooLarge();
        // Read in pieces, at most one past the cap: the file may grow between the check and the read.
        std::string text;
        char piece[1 << 16];
        while (in.read(piece, sizeof piece) || in.gcount() > 0) {
            text.append(piece, static_cast<std::size_t>(in.gcount()));
            if (text.size() > maxIncludeBytes) throw tooLarge();
        }
        if (in.bad()) throw InputError(fileToken.where, "cannot read the included file " + name);
        return text;
    }

    /// Append one value item (a token, a list, a substitution) to `out`.
    void appendItem(std::vector<Value>& out)
    {
        Token t = lexer_.next();
        switch (t.kind) {
        case Token::Kind::String: {
            Value v = Value::string(t.text);
            v.where = t.where;
            out.push_back(std::move(v));
            return;
        }
        case Token::Kind::Number: {
            // `N( ... )` and `N{ value }` are sized lists, N written as digits alone. A signed or
            // decimal number before a list or `{ ... }` is a value of its own: that is how the
            // writer keeps `(3 $sub)`, sub a dictionary, from reading back as the uniform list 3{...}.
            const Token& after = lexer_.peek();
            if ((after.isPunctuation('(') || after.isPunctuation('{')) && isListSize(t.text)) {
                std::int64_t n = 0;
                auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), n);
                if (ec != std::errc() || ptr != t.text.data() + t.text.size() || n < 0)
                    throw InputError(t.where, "a list size must be a non-negative integer, found " + t.text);
                out.push_back(parseSizedList(t, static_cast<std::size_t>(n)));
                return;
            }
            Value v;
            v.kind = Value::Kind::Number;
            v.text = t.text;
            v.where = t.where;
            out.push_back(std::move(v));
            return;
        }
        case Token::Kind::Word: {
            if (!asWritten_ && t.text.size() > 1 && t.text[0] == '$') {
                const Entry& source = resolve(t);
                spendExpansion(valueCount(source), t);
                if (source.isDictionary()) {
                    Value v;
                    v.kind = Value::Kind::Dictionary;
                    v.dict = std::make_shared<Dictionary>(source.dict->clone());
                    v.where = t.where;
                    out.push_back(std::move(v));
                } else {
                    for (const Value& sv : source.values) out.push_back(sv.clone());
                }
                return;
            }
            // Inside a list a word followed by '{' names a dictionary: `( left { ... } right { ... } )`.
            if (inList_ > 0 && lexer_.peek().isPunctuation('{')) {
                SourceLocation opened = lexer_.next().where;
                Value v;
                v.kind = Value::Kind::Dictionary;
                v.text = t.text;
                v.where = t.where;
                v.dict = std::make_shared<Dictionary>(scopes_.back()->name() + "/" + t.text);
                v.dict->where_ = t.where;
                parseBody(*v.dict, true, opened);
                out.push_back(std::move(v));
                return;
            }
            Value v = Value::word(t.text);
            v.where = t.where;
            out.push_back(std::move(v));
            return;
        }
        case Token::Kind::Punctuation:
            if (t.isPunctuation('(') || t.isPunctuation('[')) {
                out.push_back(parseList(t, t.isPunctuation('(') ? ')' : ']'));
                return;
            }
            if (t.isPunctuation('{') && inList_ > 0) {
                Value v;
                v.kind = Value::Kind::Dictionary;
                v.where = t.where;
                v.dict = std::make_shared<Dictionary>(scopes_.back()->name() + "/{}");
                parseBody(*v.dict, true, t.where);
                out.push_back(std::move(v));
                return;
            }
            throw InputError(t.where, "unexpected " + t.describe());
        case Token::Kind::EndOfInput: throw InputError(t.where, "unexpected end of file");
        }
    }

    Value parseList(const Token& open, char close)
    {
        enterNested(open.where);
        Value list;
        list.kind = Value::Kind::List;
        list.where = open.where;
        ++inList_;
        while (true) {
            const Token& t = lexer_.peek();
            if (t.isEnd())
                throw InputError(open.where, std::string("unclosed '") + open.text + "': no matching '" + close +
                                                 "' before the end of " + lexer_.fileName());
            if (t.isPunctuation(close)) {
                lexer_.next();
                break;
            }
            if (t.isPunctuation(';'))
                throw InputError(t.where, std::string("expected '") + close + "' to close the list opened at line " +
                                              std::to_string(open.where.line) + ", found ';'");
            if (t.isPunctuation(')') || t.isPunctuation(']') || t.isPunctuation('}'))
                throw InputError(t.where, "mismatched " + t.describe() + " in the list opened at line " +
                                              std::to_string(open.where.line));
            appendItem(list.items);
        }
        --inList_;
        --nesting_;
        return list;
    }

    Value parseSizedList(const Token& sizeToken, std::size_t n)
    {
        Token open = lexer_.next();
        if (open.isPunctuation('{')) {
            // N{value}: n copies of one value.
            ++inList_;
            std::vector<Value> one;
            appendItem(one);
            --inList_;
            expect('}', "to close the uniform list " + sizeToken.text + "{...}");
            Value list;
            list.kind = Value::Kind::List;
            list.where = sizeToken.where;
            if (one.size() != 1) throw InputError(sizeToken.where, "a uniform list N{...} holds exactly one value");
            const std::size_t each = valueCount(one.front());
            if (n > maxExpandedValues / each) spendExpansion(maxExpandedValues + 1, sizeToken);
            spendExpansion(n * each, sizeToken);
            list.items.assign(n, one.front());
            return list;
        }
        Value list = parseList(open, ')');
        list.where = sizeToken.where;
        if (list.items.size() != n)
            throw InputError(sizeToken.where, "the list declares " + std::to_string(n) + " items but holds " +
                                                  std::to_string(list.items.size()));
        return list;
    }

    static bool isListSize(const std::string& text)
    {
        return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    }

    void expect(char c, const std::string& context)
    {
        Token t = lexer_.next();
        if (!t.isPunctuation(c)) throw InputError(t.where, std::string("expected '") + c + "' " + context + ", found " + t.describe());
    }

    /// Resolve `$name`, `$a.b` or `${a.b}` against the enclosing scopes (innermost first).
    const Entry& resolve(const Token& t)
    {
        std::string name = t.text.substr(1);
        if (name.size() > 2 && name.front() == '{' && name.back() == '}') name = name.substr(1, name.size() - 2);
        std::vector<std::string> parts;
        {
            std::string part;
            for (char c : name) {
                if (c == '.' || c == '/') {
                    parts.push_back(part);
                    part.clear();
                } else {
                    part += c;
                }
            }
            parts.push_back(part);
        }
        for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
            const Dictionary* d = *it;
            // Prefer the whole name as one key (keys may contain dots), then walk sub-dictionaries.
            // (A variable the case defines for itself: used, but not a key the program reads, so
            // left out of the key log.)
            if (const Entry* whole = d->findEntry(name)) {
                d->used_.insert(name);
                return *whole;
            }
            const Entry* e = nullptr;
            for (std::size_t i = 0; i < parts.size(); ++i) {
                e = d->findEntry(parts[i]);
                if (!e) break;
                d->used_.insert(parts[i]);
                if (i + 1 < parts.size()) {
                    if (!e->isDictionary()) {
                        e = nullptr;
                        break;
                    }
                    d = e->dict.get();
                }
            }
            if (e) return *e;
        }
        // An entry whose ';' is missing runs on over the next: `dx 0.49` then `twoRows 1.0;` makes
        // dx hold (0.49 twoRows 1.0) and twoRows undefined. The missing ';' is the error to name.
        for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it)
            for (const auto& e : (*it)->entries())
                for (std::size_t k = 1; k < e.values.size(); ++k)
                    if (e.values[k].kind == Value::Kind::Word && e.values[k].text == name)
                        throw InputError(e.values[k - 1].where, "keyword '" + e.key + "': a ';' is missing after " + e.values[k - 1].describe() +
                                                                    ": the entry runs on over '" + name + "' (line " +
                                                                    std::to_string(e.values[k].where.line) + "), so that " + t.text +
                                                                    " at line " + std::to_string(t.where.line) + " is undefined");
        std::vector<std::string> known;
        for (const Dictionary* d : scopes_)
            for (const auto& k : d->keys()) known.push_back(k);
        std::string msg = "unknown variable '" + t.text + "': no entry '" + name + "' is defined before this point";
        std::string guess = closestMatch(name, known);
        if (!guess.empty()) msg += "; did you mean '$" + guess + "'?";
        throw InputError(t.where, msg);
    }

    // Limits that keep a malformed or malicious text from exhausting the stack (the parser
    // recurses once per level) or the memory (N{...} and $name copy values: each doubling
    // `b ($a $a);` line doubles the size). Real dictionaries stay far below both.
    static constexpr int maxNesting = 64;
    static constexpr std::size_t maxIncludeBytes = std::size_t(64) << 20;
    static constexpr std::size_t maxExpandedValues = 100'000;

    void enterNested(const SourceLocation& where)
    {
        if (++nesting_ > maxNesting)
            throw InputError(where, "lists and dictionaries nested more than " + std::to_string(maxNesting) + " deep");
    }

    /// Counts the values that a substitution or a uniform list copies against the budget.
    void spendExpansion(std::size_t n, const Token& at)
    {
        expanded_ += std::min(n, maxExpandedValues + 1);
        if (expanded_ > maxExpandedValues)
            throw InputError(at.where, "substitutions and uniform lists N{...} expand to more than " +
                                           std::to_string(maxExpandedValues) + " values (at " + at.describe() + ")");
    }

    static std::size_t valueCount(const Value& v)
    {
        std::size_t n = 1;
        for (const Value& item : v.items) n += valueCount(item);
        if (v.dict)
            for (const Entry& e : v.dict->entries()) n += valueCount(e);
        return n;
    }
    static std::size_t valueCount(const Entry& e)
    {
        std::size_t n = 1;
        for (const Value& v : e.values) n += valueCount(v);
        if (e.dict)
            for (const Entry& sub : e.dict->entries()) n += valueCount(sub);
        return n;
    }

    Lexer lexer_;
    std::vector<Dictionary*> scopes_;
    int includeDepth_ = 0;
    bool asWritten_ = false;
    int inList_ = 0;
    int nesting_ = 0;
    std::size_t expanded_ = 0;
};

Dictionary Dictionary::parse(std::string_view text, const std::string& fileName)
{
    Dictionary d(fileName);
    d.where_ = {fileName, 1, 1};
    DictionaryParser parser(text, fileName, {}, 0);
    parser.parseBody(d, false, d.where_);
    d.markUsed("FoamFile");
    return d;
}

Dictionary Dictionary::parseAsWritten(std::string_view text, const std::string& fileName)
{
    Dictionary d(fileName);
    d.where_ = {fileName, 1, 1};
    DictionaryParser parser(text, fileName, {}, 0, true);
    parser.parseBody(d, false, d.where_);
    d.markUsed("FoamFile");
    return d;
}

Dictionary Dictionary::readFile(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) throw IOError(file.string(), "cannot open the dictionary file (does it exist?)");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parse(buffer.str(), file.string());
}

// ================================================================================================
// Values and entries
// ================================================================================================

Value Value::word(std::string w)
{
    Value v;
    v.kind = Kind::Word;
    v.text = std::move(w);
    return v;
}
Value Value::string(std::string s)
{
    Value v;
    v.kind = Kind::String;
    v.text = std::move(s);
    return v;
}
Value Value::number(double x)
{
    Value v;
    v.kind = Kind::Number;
    v.text = formatNumber(x);
    return v;
}
Value Value::integer(std::int64_t n)
{
    Value v;
    v.kind = Kind::Number;
    v.text = std::to_string(n);
    return v;
}
Value Value::list(std::vector<Value> items)
{
    Value v;
    v.kind = Kind::List;
    v.items = std::move(items);
    return v;
}

std::string Value::describe() const
{
    switch (kind) {
    case Kind::Word: return "word '" + text + "'";
    case Kind::String: return "string \"" + text + "\"";
    case Kind::Number: return "number " + text;
    case Kind::List: return "a list of " + std::to_string(items.size()) + " items";
    case Kind::Dictionary: return "a dictionary";
    }
    return text;
}

Value Value::clone() const
{
    Value v = *this;
    for (auto& item : v.items) item = item.clone();
    if (dict) v.dict = std::make_shared<Dictionary>(dict->clone());
    return v;
}

Entry Entry::clone() const
{
    Entry e;
    e.key = key;
    e.where = where;
    e.extent = extent;
    for (const auto& v : values) e.values.push_back(v.clone());
    if (dict) e.dict = std::make_shared<Dictionary>(dict->clone());
    return e;
}

// ================================================================================================
// Dictionary
// ================================================================================================

Dictionary Dictionary::clone() const
{
    Dictionary d(name_);
    d.where_ = where_;
    d.body_ = body_;
    for (const auto& e : entries_) d.entries_.push_back(e.clone());
    return d;
}

Entry& Dictionary::insert(Entry e)
{
    for (auto& existing : entries_) {
        if (existing.key == e.key) {
            existing = std::move(e);
            return existing;
        }
    }
    entries_.push_back(std::move(e));
    return entries_.back();
}

const Entry* Dictionary::findEntry(const std::string& key) const
{
    for (const auto& e : entries_)
        if (e.key == key) return &e;
    return nullptr;
}

SourceLocation Dictionary::valueLocation(const std::string& key) const
{
    const Entry& e = entry(key);
    return e.values.empty() ? e.where : e.values.front().where;
}

bool Dictionary::found(const std::string& key) const
{
    markUsed(key);
    return findEntry(key) != nullptr;
}

bool Dictionary::isDictionary(const std::string& key) const
{
    const Entry* e = findEntry(key);
    return e && e->isDictionary();
}

const Entry& Dictionary::entry(const std::string& key) const
{
    markUsed(key);
    if (const Entry* e = findEntry(key)) return *e;
    std::string msg = "missing keyword '" + key + "' in dictionary '" + name_ + "'";
    auto present = keys();
    present.erase(std::remove(present.begin(), present.end(), "FoamFile"), present.end());
    if (present.empty()) {
        msg += " (the dictionary is empty)";
    } else {
        msg += "; the keys there are:";
        for (const auto& k : present) msg += " " + k;
        std::string guess = closestMatch(key, present);
        if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
    }
    throw InputError(where_.file.empty() ? SourceLocation{name_} : where_, msg);
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = entry(key);
    if (!e.isDictionary())
        throw InputError(e.where, "keyword '" + key + "' in '" + name_ + "' must be a sub-dictionary { ... }");
    return *e.dict;
}

Dictionary& Dictionary::subDict(const std::string& key)
{
    return const_cast<Dictionary&>(static_cast<const Dictionary&>(*this).subDict(key));
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.key);
    return out;
}

std::vector<std::string> Dictionary::subDictKeys() const
{
    std::vector<std::string> out;
    for (const auto& e : entries_)
        if (e.isDictionary()) out.push_back(e.key);
    return out;
}

std::string Dictionary::getWord(const std::string& key, const std::vector<std::string>& allowed) const
{
    std::string w = get<std::string>(key);
    if (std::find(allowed.begin(), allowed.end(), w) == allowed.end()) {
        std::string msg = "keyword '" + key + "' in '" + name_ + "' is '" + w + "'; expected one of:";
        for (const auto& a : allowed) msg += " " + a;
        std::string guess = closestMatch(w, allowed);
        if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
        throw InputError(entry(key).where, msg);
    }
    return w;
}

std::string Dictionary::getWordOrDefault(const std::string& key, const std::string& fallback,
                                         const std::vector<std::string>& allowed) const
{
    markUsed(key);
    if (!findEntry(key)) return fallback;
    return getWord(key, allowed);
}

namespace {
/// With PERISLIDE_DICTIONARY_KEYS=<folder> in the environment, every key that a program looks up
/// (present or not) is written once to <folder>/keys.<pid>, as "<dictionary name>\t<key>": the
/// keys the code reads, which tests/dictionaryKeys compares with the documented ones.
class KeyLog {
public:
    static KeyLog& instance()
    {
        static KeyLog log;
        return log;
    }
    bool enabled() const { return out_.is_open(); }
    void note(const std::string& dictionary, const std::string& key)
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (seen_.emplace(dictionary, key).second) out_ << dictionary << '\t' << key << '\n' << std::flush;
    }

private:
    KeyLog()
    {
        if (const char* folder = std::getenv("PERISLIDE_DICTIONARY_KEYS"); folder && *folder)
            out_.open(std::filesystem::path(folder) / ("keys." + std::to_string(::getpid())), std::ios::app);
    }
    std::mutex mutex_;
    std::ofstream out_;
    std::set<std::pair<std::string, std::string>> seen_;
};
} // namespace

void Dictionary::markUsed(const std::string& key) const
{
    used_.insert(key);
    if (KeyLog& log = KeyLog::instance(); log.enabled() && key != "FoamFile") log.note(name_, key);
}

void Dictionary::markAllUsed() const
{
    // Not look-ups: left out of the key log.
    for (const auto& e : entries_) {
        used_.insert(e.key);
        if (e.isDictionary()) e.dict->markAllUsed();
    }
}

std::vector<const Entry*> Dictionary::unusedEntries() const
{
    std::vector<const Entry*> out;
    for (const auto& e : entries_) {
        if (e.key == "FoamFile") continue; // the header belongs to the file format, not the application
        if (!used_.count(e.key)) {
            out.push_back(&e);
        } else if (e.isDictionary()) {
            auto inner = e.dict->unusedEntries();
            out.insert(out.end(), inner.begin(), inner.end());
        }
        // Dictionaries inside lists (e.g. named regions) are checked by whoever reads them.
    }
    return out;
}

void Dictionary::checkAllKeysUsed(const std::string& owner) const
{
    auto unused = unusedEntries();
    if (unused.empty()) return;
    std::string msg = owner + " does not know ";
    msg += unused.size() == 1 ? "this keyword" : std::to_string(unused.size()) + " keywords";
    msg += " (a typo, or a setting that does not apply here):";
    for (const Entry* e : unused) {
        msg += "\n    " + e->where.str() + ": '" + e->key + "'";
        // Suggest the closest key this dictionary does use.
        std::vector<std::string> usedHere;
        const Dictionary* holder = this;
        std::function<const Dictionary*(const Dictionary&)> findHolder = [&](const Dictionary& d) -> const Dictionary* {
            for (const auto& x : d.entries_) {
                if (&x == e) return &d;
                if (x.isDictionary())
                    if (auto h = findHolder(*x.dict)) return h;
            }
            return nullptr;
        };
        if (auto h = findHolder(*this)) holder = h;
        for (const auto& k : holder->used_) usedHere.push_back(k);
        std::string guess = closestMatch(e->key, usedHere);
        if (!guess.empty()) msg += " (did you mean '" + guess + "'?)";
    }
    throw InputError(unused.front()->where, msg);
}

void Dictionary::set(const std::string& key, std::vector<Value> values)
{
    Entry e;
    e.key = key;
    e.where = {name_, 0, 0};
    e.values = std::move(values);
    insert(std::move(e));
}

void Dictionary::set(const std::string& key, Value value)
{
    std::vector<Value> vs;
    vs.push_back(std::move(value));
    set(key, std::move(vs));
}

Dictionary& Dictionary::addSubDict(const std::string& key, Dictionary dict)
{
    Entry e;
    e.key = key;
    dict.setName(name_ + "/" + key);
    e.dict = std::make_shared<Dictionary>(std::move(dict));
    return *insert(std::move(e)).dict;
}

bool Dictionary::remove(const std::string& key)
{
    auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
    if (it == entries_.end()) return false;
    entries_.erase(it);
    return true;
}

namespace {
void indent(std::ostream& os, int level)
{
    for (int i = 0; i < level; ++i) os << "    ";
}
bool needsQuotes(const std::string& w)
{
    if (w.empty()) return true;
    // A comment mark would read back as a comment, a leading # or $ as a directive or substitution.
    if (w.find("//") != std::string::npos || w.find("/*") != std::string::npos || w[0] == '#' || w[0] == '$') return true;
    for (char c : w)
        if (std::isspace(static_cast<unsigned char>(c)) || c == '"' || c == ';' || c == '{' || c == '}' || c == '(' ||
            c == ')' || c == '[' || c == ']')
            return true;
    return false;
}
} // namespace

namespace {
void writeValueAfter(std::ostream& os, const Value& v, int level, const Value* previous, const Value* next);

/// Between quotes, with '"' and '\\' escaped so that it reads back as the same text.
void writeQuoted(std::ostream& os, const std::string& text)
{
    os << '"';
    for (char c : text) {
        if (c == '"' || c == '\\') os << '\\';
        os << c;
    }
    os << '"';
}
}

void writeValue(std::ostream& os, const Value& v, int level) { writeValueAfter(os, v, level, nullptr, nullptr); }

void writeValues(std::ostream& os, const std::vector<Value>& values, int level)
{
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) os << ' ';
        writeValueAfter(os, values[i], level, i ? &values[i - 1] : nullptr, i + 1 < values.size() ? &values[i + 1] : nullptr);
    }
}

namespace {
/// A key as it reads back: quoted (a string key) where a bare word would not.
void writeKey(std::ostream& os, const std::string& key) { writeValue(os, needsQuotes(key) ? Value::string(key) : Value::word(key)); }
} // namespace

namespace {
/// Writes v; `previous` and `next` are the values written just before and after it in the same
/// stream or list. A list after a number is written in brackets: `3 (a b)` would read back as the
/// sized list 3(...). A number before `{ ... }` is written with its sign, `+3`: `3 { ... }` would
/// read back as the uniform list 3{...} (the parser takes a size written as digits alone).
void writeValueAfter(std::ostream& os, const Value& v, int level, const Value* previous, const Value* next)
{
    const bool afterNumber = previous && previous->kind == Value::Kind::Number;
    const char open = afterNumber ? '[' : '(', close = afterNumber ? ']' : ')';
    switch (v.kind) {
    case Value::Kind::Word:
        // Before `{ ... }` in a list a bare word would name the dictionary: `(a { ... })` reads
        // back as the one dictionary a; quoted, it stays a word and a dictionary.
        if (needsQuotes(v.text) || (next && next->kind == Value::Kind::Dictionary && next->text.empty())) writeQuoted(os, v.text);
        else os << v.text;
        break;
    case Value::Kind::String: writeQuoted(os, v.text); break;
    case Value::Kind::Number:
        if (next && next->kind == Value::Kind::Dictionary && next->text.empty() && !v.text.empty() &&
            std::isdigit(static_cast<unsigned char>(v.text.front())))
            os << '+';
        os << v.text;
        break;
    case Value::Kind::List: {
        bool nested = std::any_of(v.items.begin(), v.items.end(), [](const Value& x) {
            return x.kind == Value::Kind::List || x.kind == Value::Kind::Dictionary;
        });
        if (!nested || v.items.size() <= 1) {
            os << open;
            writeValues(os, v.items, level);
            os << close;
        } else {
            os << "\n";
            indent(os, level);
            os << open << "\n";
            for (std::size_t i = 0; i < v.items.size(); ++i) {
                indent(os, level + 1);
                writeValueAfter(os, v.items[i], level + 1, i ? &v.items[i - 1] : nullptr,
                                i + 1 < v.items.size() ? &v.items[i + 1] : nullptr);
                os << "\n";
            }
            indent(os, level);
            os << close;
        }
        break;
    }
    case Value::Kind::Dictionary:
        if (!v.text.empty()) os << v.text << "\n";
        else os << "\n";
        indent(os, level);
        os << "{\n";
        v.dict->write(os, level + 1);
        indent(os, level);
        os << "}";
        break;
    }
}
} // namespace

void Dictionary::write(std::ostream& os, int level) const
{
    for (const auto& e : entries_) {
        indent(os, level);
        if (e.isDictionary()) {
            writeKey(os, e.key);
            os << "\n";
            indent(os, level);
            os << "{\n";
            e.dict->write(os, level + 1);
            indent(os, level);
            os << "}\n";
            continue;
        }
        writeKey(os, e.key);
        std::size_t pad = e.key.size() < 15 ? 16 - e.key.size() : 1;
        os << std::string(pad, ' ');
        writeValues(os, e.values, level);
        os << ";\n";
    }
}

std::string formatNumber(double x)
{
    char buffer[64];
    auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), x);
    (void)ec;
    return std::string(buffer, ptr);
}

std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates)
{
    std::string best;
    std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& c : candidates) {
        if (c == word) continue;
        std::size_t d = editDistance(word, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

// ================================================================================================
// Conversions
// ================================================================================================

namespace detail {

void throwConversion(const Value& v, const std::string& context, const std::string& expected)
{
    throw InputError(v.where, context + ": expected " + expected + ", found " + v.describe());
}

std::int64_t toInteger(const Value& v, const std::string& context)
{
    if (v.kind != Value::Kind::Number) throwConversion(v, context, "an integer");
    std::int64_t n = 0;
    const char* first = v.text.data();
    const char* last = first + v.text.size();
    if (first != last && *first == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, last, n);
    if (ec == std::errc() && ptr == last) return n;
    // Accept integral floating-point spellings such as 1e3.
    double x = ValueConverter<double>::from(v, context);
    if (std::isfinite(x) && std::floor(x) == x && std::abs(x) < 9.0e15) return static_cast<std::int64_t>(x);
    throwConversion(v, context, "an integer");
}

const std::vector<Value>& listItems(const Value& v, const std::string& context)
{
    if (v.kind != Value::Kind::List) throwConversion(v, context, "a list ( ... )");
    return v.items;
}

std::string keyContext(const Dictionary& d, const std::string& key) { return "keyword '" + key + "' in '" + d.name() + "'"; }

const Value& singleValue(const Dictionary& d, const Entry& e)
{
    if (e.isDictionary())
        throw InputError(e.where, "keyword '" + e.key + "' in '" + d.name() + "' is a dictionary; expected a value");
    if (e.values.size() != 1) {
        throw InputError(e.where, "keyword '" + e.key + "' in '" + d.name() + "' should hold one value, but holds " +
                                      std::to_string(e.values.size()) +
                                      (e.values.empty() ? "" : " (is a ';' missing before the next keyword?)"));
    }
    return e.values.front();
}

void checkRange(const Value& v, const Range& range, const std::string& context)
{
    if (v.kind == Value::Kind::List) {
        for (std::size_t i = 0; i < v.items.size(); ++i) checkRange(v.items[i], range, context + " (item " + std::to_string(i) + ")");
        return;
    }
    if (v.kind != Value::Kind::Number) return; // the conversion has reported it
    const double x = ValueConverter<double>::from(v, context);
    if (!range.contains(x)) throw InputError(v.where, context + " must be " + range.describe() + ", not " + v.text);
}

} // namespace detail

bool Range::contains(double x) const
{
    if (!std::isfinite(x)) return false;
    if (hasLow_ && (lowOpen_ ? !(x > low_) : !(x >= low_))) return false;
    if (hasHigh_ && (highOpen_ ? !(x < high_) : !(x <= high_))) return false;
    return true;
}

std::string Range::describe() const
{
    std::string s;
    if (hasLow_ && hasHigh_)
        s = std::string("in ") + (lowOpen_ ? "(" : "[") + formatNumber(low_) + ", " + formatNumber(high_) + (highOpen_ ? ")" : "]");
    else if (hasLow_ && low_ == 0 && lowOpen_) s = "positive (> 0)";
    else if (hasLow_) s = (lowOpen_ ? "> " : ">= ") + formatNumber(low_);
    else if (hasHigh_) s = (highOpen_ ? "< " : "<= ") + formatNumber(high_);
    else s = "a finite number";
    return meaning_.empty() ? s : s + " " + meaning_;
}

double ValueConverter<double>::from(const Value& v, const std::string& context)
{
    if (v.kind != Value::Kind::Number) detail::throwConversion(v, context, "a number");
    double x = 0;
    const char* first = v.text.data();
    const char* last = first + v.text.size();
    if (first != last && *first == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, last, x);
    if (ec != std::errc() || ptr != last) detail::throwConversion(v, context, "a number");
    // nan and inf read as numbers, but no input of PeriSlide means them (a deltaT nan would
    // silently become the stable step, an endTime inf a run of no step).
    if (!std::isfinite(x)) detail::throwConversion(v, context, "a finite number");
    return x;
}

bool ValueConverter<bool>::from(const Value& v, const std::string& context)
{
    if (v.kind == Value::Kind::Word) {
        static const std::vector<std::string> yes{"on", "yes", "true", "y", "t"};
        static const std::vector<std::string> no{"off", "no", "false", "n", "f", "none"};
        if (std::find(yes.begin(), yes.end(), v.text) != yes.end()) return true;
        if (std::find(no.begin(), no.end(), v.text) != no.end()) return false;
    }
    if (v.kind == Value::Kind::Number && (v.text == "0" || v.text == "1")) return v.text == "1";
    detail::throwConversion(v, context, "a switch (on/off, yes/no, true/false)");
}

std::string ValueConverter<std::string>::from(const Value& v, const std::string& context)
{
    if (v.kind != Value::Kind::Word && v.kind != Value::Kind::String) detail::throwConversion(v, context, "a word or a string");
    return v.text;
}

Value ValueConverter<std::string>::to(const std::string& s)
{
    return needsQuotes(s) ? Value::string(s) : Value::word(s);
}

} // namespace periSlide
