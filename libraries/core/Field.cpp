#include "core/Field.hpp"

#include "core/AtomicFile.hpp"
#include "core/Token.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <unistd.h>

namespace periSlide {

namespace {

/// The machine's memory in bytes (0 when the system does not say).
std::uint64_t physicalMemoryBytes()
{
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && pageSize > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize) : 0;
}

static_assert(sizeof(double) == 8 && sizeof(label) == 8, "binary fields assume 64-bit scalars and labels");

// Components as doubles or labels, for both formats.
template <class T> constexpr bool isLabel = std::is_same_v<T, label>;

// One number as `os << std::setprecision(precision) << x` writes it (printf's %.*g, which
// std::to_chars with chars_format::general reproduces), without the stream's cost per number
// (glibc's printf formats a double through multiple-precision arithmetic; std::to_chars does
// not), for fields written every write time.
template <class T> void appendNumber(std::string& out, T x, int precision)
{
    char buffer[128];
    std::to_chars_result r{};
    if constexpr (isLabel<T>) r = std::to_chars(buffer, buffer + sizeof buffer, x);
    else r = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, precision);
    if (r.ec == std::errc()) {
        out.append(buffer, r.ptr);
    } else { // a precision beyond what fits (more digits than a double has)
        std::ostringstream os;
        os << std::setprecision(precision) << x;
        out += os.str();
    }
}

template <class T> void appendAsciiItem(std::string& out, const T& v, int precision)
{
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, label>) {
        appendNumber(out, v, precision);
    } else if constexpr (std::is_same_v<T, Vector3>) {
        out += '(';
        for (int i = 0; i < 3; ++i) {
            if (i) out += ' ';
            appendNumber(out, v[i], precision);
        }
        out += ')';
    } else {
        out += '(';
        for (int i = 0; i < 6; ++i) {
            if (i) out += ' ';
            appendNumber(out, v.component[i], precision);
        }
        out += ')';
    }
}

template <class T> const char* rawBytes(const T& v)
{
    if constexpr (std::is_same_v<T, Vector3>) return reinterpret_cast<const char*>(v.data());
    else if constexpr (std::is_same_v<T, SymmTensor>) return reinterpret_cast<const char*>(v.component.data());
    else return reinterpret_cast<const char*>(&v);
}

template <class T> void fromRawBytes(const char* p, T& v)
{
    if constexpr (std::is_same_v<T, Vector3>) std::memcpy(v.data(), p, 3 * sizeof(double));
    else if constexpr (std::is_same_v<T, SymmTensor>) std::memcpy(v.component.data(), p, 6 * sizeof(double));
    else std::memcpy(&v, p, sizeof(T));
}

double readScalarToken(Lexer& lexer)
{
    Token t = lexer.next();
    double x = 0;
    const char* first = t.text.data();
    const char* last = first + t.text.size();
    if (t.kind == Token::Kind::Number) {
        if (first != last && *first == '+') ++first;
        auto [ptr, ec] = std::from_chars(first, last, x);
        if (ec == std::errc() && ptr == last) return x;
    }
    throw InputError(t.where, "expected a number in the field data, found " + t.describe());
}

label readLabelToken(Lexer& lexer)
{
    Token t = lexer.next();
    label n = 0;
    if (t.kind == Token::Kind::Number) {
        auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), n);
        if (ec == std::errc() && ptr == t.text.data() + t.text.size()) return n;
    }
    throw InputError(t.where, "expected an integer label in the field data, found " + t.describe());
}

void expectPunctuation(Lexer& lexer, char c, const char* context)
{
    Token t = lexer.next();
    if (!t.isPunctuation(c)) throw InputError(t.where, std::string("expected '") + c + "' " + context + ", found " + t.describe());
}

template <class T> T readAsciiItem(Lexer& lexer)
{
    if constexpr (std::is_same_v<T, double>) {
        return readScalarToken(lexer);
    } else if constexpr (std::is_same_v<T, label>) {
        return readLabelToken(lexer);
    } else {
        T v;
        expectPunctuation(lexer, '(', "to open a field value");
        constexpr int n = FieldTraits<T>::nComponents;
        double* c;
        if constexpr (std::is_same_v<T, Vector3>) c = v.data();
        else c = v.component.data();
        for (int i = 0; i < n; ++i) c[i] = readScalarToken(lexer);
        expectPunctuation(lexer, ')', "to close a field value");
        return v;
    }
}

/// Reads the FoamFile header; leaves the lexer after its closing brace.
Dictionary readHeader(const std::string& text, Lexer& lexer, const std::string& file)
{
    Token first = lexer.next();
    if (first.kind != Token::Kind::Word || first.text != "FoamFile")
        throw InputError(first.where, "a field file must start with a FoamFile header, found " + first.describe());
    Token open = lexer.next();
    if (!open.isPunctuation('{')) throw InputError(open.where, "expected '{' after FoamFile");
    const std::size_t begin = lexer.position();
    int depth = 1;
    while (depth > 0) {
        Token t = lexer.next();
        if (t.isEnd()) throw InputError(open.where, "unclosed FoamFile header");
        if (t.isPunctuation('{')) ++depth;
        if (t.isPunctuation('}')) --depth;
    }
    const std::size_t end = lexer.position() - 1; // the closing '}'
    // Pad with the lines before the header so that messages about it give the right line.
    std::string body(static_cast<std::size_t>(open.where.line - 1), '\n');
    body += text.substr(begin, end - begin);
    Dictionary header = Dictionary::parse(body, file);
    return header;
}

/// The header's dimensions, if it has them (a bracketed list of 7 integers, or OpenFOAM's 5).
std::optional<Dimensions> headerDimensions(const Dictionary& header, const std::string& file)
{
    const Entry* e = header.findEntry("dimensions");
    if (!e) return std::nullopt;
    std::string text = "[";
    if (e->values.size() == 1 && e->values[0].isList())
        for (const auto& v : e->values[0].items) text += (v.isNumber() ? v.text : std::string("?")) + " ";
    auto d = Dimensions::parse(text + "]");
    if (!d)
        throw InputError(e->where, "dimensions must be [kg m s K mol A cd], 7 integers as [0 1 -1 0 0 0 0], in " + file);
    return d;
}

template <class T> bool finiteItem(const T& v)
{
    if constexpr (std::is_same_v<T, double>) return std::isfinite(v);
    else if constexpr (std::is_same_v<T, label>) return true;
    else if constexpr (std::is_same_v<T, Vector3>) return v.allFinite();
    else return std::all_of(v.component.begin(), v.component.end(), [](double x) { return std::isfinite(x); });
}

/// A nan or inf in a field read from a file is refused where it is read: a NaN position would
/// lose the particle's bonds and a NaN cohesion its strength, silently, and both would be copied on.
template <class T> void requireFiniteItem(const T& v, std::size_t i, std::size_t n, const SourceLocation& where)
{
    if (finiteItem(v)) return;
    std::string text;
    appendAsciiItem(text, v, 6);
    throw InputError(where, "entry " + std::to_string(i) + " (counting from 0) of the " + std::to_string(n) + " values is " + text +
                                ": every value of a field must be a finite number");
}

} // namespace

template <class T>
void writeField(const std::filesystem::path& path, const std::vector<T>& values, const FieldWriteOptions& options)
{
    FoamFileHeader header;
    header.className = FieldTraits<T>::className;
    header.object = path.filename().string();
    header.location = options.location;
    header.format = options.format;
    if constexpr (!isLabel<T>) {
        const auto quantity = options.quantity ? options.quantity : fieldQuantity(header.object);
        if (quantity) {
            header.dimensions = quantity->dimensions.toString();
            header.unit = quantity->unit;
        }
    }
    writeFileAtomically(path, [&](std::ostream& os) {
        writeFoamFileHeader(os, header);
        os << values.size() << "\n(";
        if (options.format == WriteFormat::binary) {
            constexpr std::size_t itemBytes = FieldTraits<T>::nComponents * 8;
            // The items' components back to back: one write for the whole field, not one per item.
            if constexpr (sizeof(T) == itemBytes) {
                if (!values.empty()) os.write(rawBytes(values.front()), static_cast<std::streamsize>(values.size() * itemBytes));
            } else {
                for (const auto& v : values) os.write(rawBytes(v), itemBytes);
            }
            os << ")\n";
        } else {
            os << "\n";
            std::string text;
            for (const auto& v : values) {
                appendAsciiItem(text, v, options.precision);
                text += '\n';
                if (text.size() >= (std::size_t{1} << 16)) {
                    os << text;
                    text.clear();
                }
            }
            os << text << ")\n";
        }
        os << "\n// ************************************************************************* //\n";
    });
}

template <class T> std::vector<T> readField(const std::filesystem::path& path)
{
    const std::string file = path.string();
    const std::string text = readFileToString(path);
    Lexer lexer(text, file);
    Dictionary header = readHeader(text, lexer, file);
    const std::string cls = header.getOrDefault<std::string>("class", "");
    if (cls != FieldTraits<T>::className)
        throw InputError({file, 1, 1}, "the field is of class '" + cls + "', expected '" + FieldTraits<T>::className + "'");
    WriteFormat format = parseWriteFormat(header.getOrDefault<std::string>("format", "ascii"), {file, 1, 1});
    headerDimensions(header, file); // a malformed one is an error here too

    Token sizeToken = lexer.next();
    label n = -1;
    if (sizeToken.kind == Token::Kind::Number) {
        auto [ptr, ec] = std::from_chars(sizeToken.text.data(), sizeToken.text.data() + sizeToken.text.size(), n);
        if (ec != std::errc() || ptr != sizeToken.text.data() + sizeToken.text.size()) n = -1;
    }
    if (n < 0) throw InputError(sizeToken.where, "expected the number of values, found " + sizeToken.describe());

    const Token& open = lexer.peek();
    if (open.isPunctuation('{')) {
        // N{value}: a uniform field. Any N can be meant, but not more than the machine can hold.
        const std::uint64_t memory = physicalMemoryBytes();
        if (memory > 0 && static_cast<std::uint64_t>(n) > memory / sizeof(T))
            throw InputError(sizeToken.where, "the uniform field declares " + std::to_string(n) + " values, " +
                                                  std::to_string(sizeof(T)) + " bytes each: more than the " +
                                                  std::to_string(memory) + " bytes of this machine's memory");
        lexer.next();
        const SourceLocation at = lexer.peek().where;
        T v = readAsciiItem<T>(lexer);
        requireFiniteItem(v, 0, static_cast<std::size_t>(n), at);
        expectPunctuation(lexer, '}', "to close the uniform field N{...}");
        return std::vector<T>(static_cast<std::size_t>(n), v);
    }
    SourceLocation openedAt = open.where;
    expectPunctuation(lexer, '(', "to open the field data");
    const std::size_t begin = lexer.position();
    const std::size_t rest = text.size() - std::min(text.size(), begin);
    if (format == WriteFormat::binary) {
        // N items and the ')' must lie in the rest of the text (compared by division: N times the
        // item's bytes can overflow).
        constexpr std::size_t itemBytes = FieldTraits<T>::nComponents * 8;
        if (rest == 0 || static_cast<std::uint64_t>(n) > (rest - 1) / itemBytes ||
            text[begin + static_cast<std::size_t>(n) * itemBytes] != ')')
            throw InputError(openedAt, "binary field data is shorter than the " + std::to_string(n) +
                                           " values the header declares, or not followed by ')'");
        const std::size_t bytes = static_cast<std::size_t>(n) * itemBytes;
        std::vector<T> values(static_cast<std::size_t>(n));
        for (std::size_t i = 0; i < values.size(); ++i) {
            fromRawBytes(text.data() + begin + i * itemBytes, values[i]);
            requireFiniteItem(values[i], i, values.size(), {file, 0, 0});
        }
        lexer.seek(begin + bytes + 1);
        return values;
    }
    // In ascii each value takes a digit and a separator per component at least: a count beyond
    // what the rest of the file can hold is refused before anything is allocated for it.
    if (static_cast<std::uint64_t>(n) > rest / (2 * FieldTraits<T>::nComponents))
        throw InputError(sizeToken.where, "the field declares " + std::to_string(n) + " values, but the " + std::to_string(rest) +
                                              " bytes after its '(' cannot hold them (truncated file?)");
    std::vector<T> values(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (lexer.peek().isPunctuation(')'))
            throw InputError(lexer.peek().where, "the field holds " + std::to_string(i) + " values, but declares " +
                                                     std::to_string(n));
        const int line = lexer.peek().where.line, column = lexer.peek().where.column;
        values[i] = readAsciiItem<T>(lexer);
        if (!finiteItem(values[i])) requireFiniteItem(values[i], i, values.size(), {file, line, column});
    }
    Token close = lexer.next();
    if (!close.isPunctuation(')'))
        throw InputError(close.where, "the field holds more than the " + std::to_string(n) + " values it declares (found " +
                                          close.describe() + " where ')' was expected)");
    return values;
}

std::string fieldClass(const std::filesystem::path& path)
{
    const std::string text = readFileToString(path);
    Lexer lexer(text, path.string());
    Dictionary header = readHeader(text, lexer, path.string());
    return header.getOrDefault<std::string>("class", "");
}

std::optional<Dimensions> fieldDimensions(const std::filesystem::path& path)
{
    const std::string text = readFileToString(path);
    Lexer lexer(text, path.string());
    return headerDimensions(readHeader(text, lexer, path.string()), path.string());
}

template void writeField<double>(const std::filesystem::path&, const std::vector<double>&, const FieldWriteOptions&);
template void writeField<label>(const std::filesystem::path&, const std::vector<label>&, const FieldWriteOptions&);
template void writeField<Vector3>(const std::filesystem::path&, const std::vector<Vector3>&, const FieldWriteOptions&);
template void writeField<SymmTensor>(const std::filesystem::path&, const std::vector<SymmTensor>&, const FieldWriteOptions&);
template std::vector<double> readField<double>(const std::filesystem::path&);
template std::vector<label> readField<label>(const std::filesystem::path&);
template std::vector<Vector3> readField<Vector3>(const std::filesystem::path&);
template std::vector<SymmTensor> readField<SymmTensor>(const std::filesystem::path&);

} // namespace periSlide
