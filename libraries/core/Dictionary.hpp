#pragma once
// OpenFOAM-syntax dictionaries: `key value;` entries, nested sub-dictionaries, lists `( ... )`,
// `N( ... )` and `N{value}`, `[ ... ]`, words, quoted strings, numbers, booleans, comments,
// `#include "file"` (relative to the including file) and `$name` / `$sub.name` substitution.
//
// Typed look-ups (get<T>, getOrDefault<T>) convert values and report errors with file:line:column.
// A dictionary remembers which keys the application asked for, so that after reading it can
// report every key it did not use (checkAllKeysUsed): a typo is never silently ignored.
// Every number read is finite (nan and inf are refused where they are read); get<T>(key, range)
// and getOrDefault<T>(key, fallback, range) also check the value against a Range (positive,
// nonNegative, atLeast, inRange, ...), and the error names file:line, the key and the range.

#include "core/Error.hpp"
#include "core/Token.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace periSlide {

class Dictionary;

/// One item of an entry's value: a word, string or number token, a list of items, or a dictionary.
struct Value {
    enum class Kind { Word, String, Number, List, Dictionary };
    Kind kind = Kind::Word;
    std::string text;                  // word/string/number text; for a named dictionary in a list, its name
    std::vector<Value> items;          // list items
    std::shared_ptr<Dictionary> dict;  // sub-dictionary (in a list, or a substituted dictionary)
    SourceLocation where;

    static Value word(std::string w);
    static Value string(std::string s);
    static Value number(double x);
    static Value integer(std::int64_t n);
    static Value list(std::vector<Value> items);

    bool isList() const { return kind == Kind::List; }
    bool isNumber() const { return kind == Kind::Number; }
    /// A short description for error messages.
    std::string describe() const;
    /// A deep copy (sub-dictionaries copied too).
    Value clone() const;
};

/// Where an entry is written in the text of its file (where.file), in bytes, for editing the file
/// in place (core/DictionaryEditor): the key's first byte; the value's first byte and just after its
/// last ('{' and just after '}' of a sub-dictionary); the ';' that ends the entry (the '}' of a
/// sub-dictionary). An empty value, `key ;`, has value == valueEnd == end. `none` where the entry
/// was not read from a text (set by a program).
struct EntryExtent {
    static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    std::size_t key = none, value = none, valueEnd = none, end = none;
};

/// Where a dictionary's body is written in the text that Dictionary::parseAsWritten read, in
/// bytes: just after its '{' (0 for the file itself), its '}' (the end of the text for the file),
/// and just after its last entry or directive (== begin when there is none).
struct BodyExtent {
    std::size_t begin = 0, end = 0, lastItemEnd = 0;
};

/// The numbers a key may hold: an interval, each end open or closed (or absent). Every number read
/// from a dictionary is finite, so `finite()` is the interval of all numbers.
class Range {
public:
    static Range finite() { return {}; }
    static Range positive() { return Range().above(0); }    // (0, inf)
    static Range nonNegative() { return Range().atLeastBound(0); } // [0, inf)
    static Range atLeast(double lo) { return Range().atLeastBound(lo); } // [lo, inf); for counts atLeast(1)
    static Range inRange(double lo, double hi) { return Range().atLeastBound(lo).atMostBound(hi); } // [lo, hi]
    /// Open ends, e.g. Range::inRange(0, 90).openAbove() for [0, 90).
    Range openBelow() const { Range r = *this; r.lowOpen_ = true; return r; }
    Range openAbove() const { Range r = *this; r.highOpen_ = true; return r; }
    /// Words that follow the range in messages, e.g. "degrees" or "(the lattice spacing, m)".
    Range meaning(std::string m) const { Range r = *this; r.meaning_ = std::move(m); return r; }

    bool contains(double x) const;
    /// As messages write it: "positive (> 0)", ">= 1", "in [0, 90)".
    std::string describe() const;

private:
    Range above(double lo) const { Range r = *this; r.low_ = lo; r.hasLow_ = true; r.lowOpen_ = true; return r; }
    Range atLeastBound(double lo) const { Range r = *this; r.low_ = lo; r.hasLow_ = true; return r; }
    Range atMostBound(double hi) const { Range r = *this; r.high_ = hi; r.hasHigh_ = true; return r; }
    double low_ = 0, high_ = 0;
    bool hasLow_ = false, hasHigh_ = false, lowOpen_ = false, highOpen_ = false;
    std::string meaning_;
};

/// One `key ...;` entry or `key { ... }` sub-dictionary.
struct Entry {
    std::string key;
    SourceLocation where;
    EntryExtent extent;
    std::vector<Value> values;         // the value stream, for `key v1 v2 ...;`
    std::shared_ptr<Dictionary> dict;  // for `key { ... }`
    bool isDictionary() const { return dict != nullptr; }
    Entry clone() const;
};

class Dictionary {
public:
    Dictionary() = default;
    explicit Dictionary(std::string name) : name_(std::move(name)) {}

    /// Parse a file (with its #include files). Errors name file:line:column.
    static Dictionary readFile(const std::filesystem::path& file);
    /// Parse text; `fileName` is used in messages and to resolve #include.
    static Dictionary parse(std::string_view text, const std::string& fileName = "<string>");
    /// Parse text as it is written, to edit it: the entries of this text only, #include and
    /// `$name;` directives passed over, `$name` in a value kept as the word it is; every
    /// dictionary records its BodyExtent (core/DictionaryEditor).
    static Dictionary parseAsWritten(std::string_view text, const std::string& fileName);

    /// The dictionary's name for messages: the file, then the path of sub-dictionaries.
    const std::string& name() const { return name_; }
    void setName(std::string name) { name_ = std::move(name); }
    const SourceLocation& where() const { return where_; }
    /// Where the body is written (set by parseAsWritten only).
    const BodyExtent& bodyExtent() const { return body_; }

    // ---- look-up ---------------------------------------------------------------------------
    bool found(const std::string& key) const;
    bool isDictionary(const std::string& key) const;
    /// The entry; a missing key is an InputError that lists the keys that are there.
    const Entry& entry(const std::string& key) const;
    const Entry* findEntry(const std::string& key) const;
    /// Where the value of `key` is written (for messages about the value rather than the key).
    SourceLocation valueLocation(const std::string& key) const;
    const Dictionary& subDict(const std::string& key) const;
    Dictionary& subDict(const std::string& key);
    /// Keys in the order they were written.
    std::vector<std::string> keys() const;
    /// Keys whose entries are sub-dictionaries, in order.
    std::vector<std::string> subDictKeys() const;
    const std::vector<Entry>& entries() const { return entries_; }

    /// The single value of `key`, converted to T (see ValueConverter for the types).
    template <class T> T get(const std::string& key) const;
    /// As get<T>, or `fallback` when the key is absent (a present but malformed value is an error).
    template <class T> T getOrDefault(const std::string& key, const T& fallback) const;
    /// As get<T> and getOrDefault<T>, every number of the value (each item of a list or vector)
    /// also in `range`; the fallback is not checked (it may mean "not given", e.g. -1).
    template <class T> T get(const std::string& key, const Range& range) const;
    template <class T> T getOrDefault(const std::string& key, const T& fallback, const Range& range) const;
    /// A word that must be one of `allowed`; the error lists them.
    std::string getWord(const std::string& key, const std::vector<std::string>& allowed) const;
    std::string getWordOrDefault(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& allowed) const;

    // ---- unknown-key reporting -------------------------------------------------------------
    /// Mark a key as understood without reading it (e.g. keys another application owns).
    void markUsed(const std::string& key) const;
    /// Mark every key here and in every sub-dictionary (e.g. a section another mode reads).
    void markAllUsed() const;
    /// Every key that no look-up asked for, here and (recursively) in used sub-dictionaries.
    std::vector<const Entry*> unusedEntries() const;
    /// Throws an InputError naming each unused key (with a "did you mean" suggestion).
    void checkAllKeysUsed(const std::string& owner) const;

    // ---- building and writing --------------------------------------------------------------
    void set(const std::string& key, std::vector<Value> values);
    void set(const std::string& key, Value value);
    template <class T> void setValue(const std::string& key, const T& value);
    Dictionary& addSubDict(const std::string& key, Dictionary dict = Dictionary());
    bool remove(const std::string& key);

    /// Write in OpenFOAM syntax (entries only; the FoamFile header is written like any entry).
    void write(std::ostream& os, int indentLevel = 0) const;
    Dictionary clone() const;

private:
    friend class DictionaryParser;
    Entry& insert(Entry e); // replaces an existing key (OpenFOAM's default merge mode)

    std::string name_;
    SourceLocation where_;
    BodyExtent body_;
    std::vector<Entry> entries_;
    mutable std::set<std::string> used_;
};

/// Write one value in OpenFOAM syntax.
void writeValue(std::ostream& os, const Value& v, int indentLevel = 0);
/// The shortest text that reads back to exactly the same double.
std::string formatNumber(double x);
/// Levenshtein distance, for "did you mean" suggestions.
std::size_t editDistance(const std::string& a, const std::string& b);
/// The closest candidate to `word` if it is close enough to be a likely typo, else "".
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// ---- conversions -------------------------------------------------------------------------------

/// ValueConverter<T>::from(value, context) converts one value; context names the key for messages.
template <class T, class Enable = void> struct ValueConverter;

template <> struct ValueConverter<double> {
    static double from(const Value& v, const std::string& context);
    static Value to(double x) { return Value::number(x); }
};
template <class T>
struct ValueConverter<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>> {
    static T from(const Value& v, const std::string& context);
    static Value to(T x) { return Value::integer(static_cast<std::int64_t>(x)); }
};
template <> struct ValueConverter<bool> {
    static bool from(const Value& v, const std::string& context);
    static Value to(bool b) { return Value::word(b ? "true" : "false"); }
};
template <> struct ValueConverter<std::string> {
    static std::string from(const Value& v, const std::string& context);
    static Value to(const std::string& s);
};
template <class T> struct ValueConverter<std::vector<T>> {
    static std::vector<T> from(const Value& v, const std::string& context);
    static Value to(const std::vector<T>& xs);
};
/// Eigen fixed-size vectors and matrices: a flat list of numbers in row-major order (OpenFOAM
/// writes tensors as (xx xy xz yx ...)). A 2-vector also accepts 3 numbers whose last is 0, so
/// that 2D cases can write vectors the OpenFOAM way, e.g. g (0 -9.81 0).
template <class Scalar, int R, int C, int O, int MR, int MC>
struct ValueConverter<Eigen::Matrix<Scalar, R, C, O, MR, MC>, std::enable_if_t<(R > 0 && C > 0)>> {
    using M = Eigen::Matrix<Scalar, R, C, O, MR, MC>;
    static M from(const Value& v, const std::string& context);
    static Value to(const M& m);
};

// ---- template implementations ------------------------------------------------------------------

namespace detail {
[[noreturn]] void throwConversion(const Value& v, const std::string& context, const std::string& expected);
std::int64_t toInteger(const Value& v, const std::string& context);
const std::vector<Value>& listItems(const Value& v, const std::string& context);
std::string keyContext(const Dictionary& d, const std::string& key);
const Value& singleValue(const Dictionary& d, const Entry& e);
/// Every number in v (recursively through lists) in `range`, else an InputError at that number.
void checkRange(const Value& v, const Range& range, const std::string& context);
} // namespace detail

template <class T>
struct IntegralRange {
    static bool contains(std::int64_t n)
    {
        if constexpr (std::is_unsigned_v<T>) return n >= 0 && static_cast<std::uint64_t>(n) <= std::numeric_limits<T>::max();
        else return n >= std::numeric_limits<T>::min() && n <= std::numeric_limits<T>::max();
    }
};

template <class T>
T ValueConverter<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>>::from(const Value& v,
                                                                                                 const std::string& context)
{
    std::int64_t n = detail::toInteger(v, context);
    if (!IntegralRange<T>::contains(n))
        detail::throwConversion(v, context, std::is_unsigned_v<T> ? "a non-negative integer" : "an integer in range");
    return static_cast<T>(n);
}

template <class T> std::vector<T> ValueConverter<std::vector<T>>::from(const Value& v, const std::string& context)
{
    const auto& items = detail::listItems(v, context);
    std::vector<T> out;
    out.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i)
        out.push_back(ValueConverter<T>::from(items[i], context + " (item " + std::to_string(i) + ")"));
    return out;
}

template <class T> Value ValueConverter<std::vector<T>>::to(const std::vector<T>& xs)
{
    std::vector<Value> items;
    items.reserve(xs.size());
    for (const auto& x : xs) items.push_back(ValueConverter<T>::to(x));
    return Value::list(std::move(items));
}

template <class Scalar, int R, int C, int O, int MR, int MC>
auto ValueConverter<Eigen::Matrix<Scalar, R, C, O, MR, MC>, std::enable_if_t<(R > 0 && C > 0)>>::from(
    const Value& v, const std::string& context) -> M
{
    const auto& items = detail::listItems(v, context);
    constexpr int n = R * C;
    const bool planarVector = (n == 2 && items.size() == 3);
    if (static_cast<int>(items.size()) != n && !planarVector)
        detail::throwConversion(v, context, "a list of " + std::to_string(n) + " numbers");
    M m;
    for (int i = 0; i < n; ++i) m(i / C, i % C) = static_cast<Scalar>(ValueConverter<double>::from(items[i], context));
    if (planarVector && ValueConverter<double>::from(items[2], context) != 0.0)
        detail::throwConversion(v, context, "a 2D vector (x y), or (x y 0)");
    return m;
}

template <class Scalar, int R, int C, int O, int MR, int MC>
Value ValueConverter<Eigen::Matrix<Scalar, R, C, O, MR, MC>, std::enable_if_t<(R > 0 && C > 0)>>::to(const M& m)
{
    std::vector<Value> items;
    for (int i = 0; i < R; ++i)
        for (int j = 0; j < C; ++j) items.push_back(Value::number(static_cast<double>(m(i, j))));
    return Value::list(std::move(items));
}

template <class T> T Dictionary::get(const std::string& key) const
{
    const Entry& e = entry(key);
    return ValueConverter<T>::from(detail::singleValue(*this, e), detail::keyContext(*this, key));
}

template <class T> T Dictionary::getOrDefault(const std::string& key, const T& fallback) const
{
    markUsed(key);
    if (!findEntry(key)) return fallback;
    return get<T>(key);
}

template <class T> T Dictionary::get(const std::string& key, const Range& range) const
{
    const Entry& e = entry(key);
    const Value& v = detail::singleValue(*this, e);
    const std::string context = detail::keyContext(*this, key);
    T x = ValueConverter<T>::from(v, context);
    detail::checkRange(v, range, context);
    return x;
}

template <class T> T Dictionary::getOrDefault(const std::string& key, const T& fallback, const Range& range) const
{
    markUsed(key);
    if (!findEntry(key)) return fallback;
    return get<T>(key, range);
}

template <class T> void Dictionary::setValue(const std::string& key, const T& value)
{
    set(key, ValueConverter<T>::to(value));
}

} // namespace periSlide
