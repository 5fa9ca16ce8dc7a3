// libFuzzer target: the per-particle field reader (core/Field), ascii and binary, which also reads
// the restart arrays (restart/x, bondStress, bondIntact, counters, ...). The input is a whole field
// file; it is read as each of the four field types, and its class and dimensions looked up. Any
// exception other than periSlide::Error, and any sanitizer report, is a finding.

#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "core/Field.hpp"
#include "core/Token.hpp"

using namespace periSlide;

namespace {

template <class T> void tryRead(const std::filesystem::path& path)
{
    try {
        (void)readField<T>(path);
    } catch (const Error&) {
    }
}

// A uniform field `N{value}` is N copies of the value, whatever N: a file of a few bytes can
// rightly ask for gigabytes (the reader refuses only what exceeds the machine's memory), which
// libFuzzer would report as out-of-memory. Such inputs are passed over: the same lexer that the
// reader uses finds a count followed by '{' that is more than 2^22 values.
bool asksForAHugeUniformField(const std::uint8_t* data, std::size_t size)
{
    try {
        Lexer lexer(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
        Token previous;
        for (Token t = lexer.next(); !t.isEnd(); t = lexer.next()) {
            if (t.isPunctuation('{') && previous.kind == Token::Kind::Number) {
                const double n = std::strtod(previous.text.c_str(), nullptr);
                if (!(n <= double(1 << 22))) return true;
            }
            previous = std::move(t);
        }
    } catch (const Error&) {
    }
    return false;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (asksForAHugeUniformField(data, size)) return 0;
    const auto path = fuzz::input().write("field", data, size);
    tryRead<double>(path);
    tryRead<label>(path);
    tryRead<Vector3>(path);
    tryRead<SymmTensor>(path);
    try {
        (void)fieldClass(path);
        (void)fieldDimensions(path);
    } catch (const Error&) {
    }
    return 0;
}
