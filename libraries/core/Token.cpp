#include "core/Token.hpp"

#include <charconv>
#include <cstring>

namespace periSlide {

namespace {
bool isPunctuationChar(char c) { return std::strchr("{}()[];", c) != nullptr && c != '\0'; }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
} // namespace

std::string Token::describe() const
{
    switch (kind) {
    case Kind::Word: return "word '" + text + "'";
    case Kind::String: return "string \"" + text + "\"";
    case Kind::Number: return "number " + text;
    case Kind::Punctuation: return "'" + text + "'";
    case Kind::EndOfInput: return "end of file";
    }
    return text;
}

bool isNumber(std::string_view text)
{
    if (text.empty()) return false;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (*first == '+') ++first; // from_chars does not take a leading '+'
    if (first == last) return false;
    double value = 0;
    auto [ptr, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && ptr == last;
}

Lexer::Lexer(std::string_view text, std::string fileName) : text_(text), file_(std::move(fileName)) {}

char Lexer::get()
{
    char c = text_[pos_++];
    if (c == '\n') {
        ++line_;
        column_ = 1;
    } else {
        ++column_;
    }
    return c;
}

void Lexer::skipSpaceAndComments()
{
    while (pos_ < text_.size()) {
        char c = text_[pos_];
        if (isSpace(c)) {
            get();
        } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
            while (pos_ < text_.size() && text_[pos_] != '\n') get();
        } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
            SourceLocation start = here();
            get();
            get();
            bool closed = false;
            while (pos_ < text_.size()) {
                if (text_[pos_] == '*' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
                    get();
                    get();
                    closed = true;
                    break;
                }
                get();
            }
            if (!closed) throw InputError(start, "unclosed comment '/*' (no matching '*/' before the end of the file)");
        } else {
            return;
        }
    }
}

Token Lexer::lex()
{
    skipSpaceAndComments();
    Token t = lexToken();
    t.end = pos_;
    return t;
}

Token Lexer::lexToken()
{
    Token t;
    t.where = here();
    t.begin = pos_;
    if (pos_ >= text_.size()) {
        t.kind = Token::Kind::EndOfInput;
        return t;
    }
    char c = text_[pos_];
    if (isPunctuationChar(c)) {
        get();
        t.kind = Token::Kind::Punctuation;
        t.text = std::string(1, c);
        return t;
    }
    if (c == '"') {
        get();
        t.kind = Token::Kind::String;
        while (true) {
            if (pos_ >= text_.size()) throw InputError(t.where, "unterminated string (no closing '\"')");
            char d = get();
            if (d == '"') break;
            if (d == '\\' && pos_ < text_.size()) {
                char e = get();
                if (e == 'n') t.text += '\n';
                else if (e == 't') t.text += '\t';
                else t.text += e;
                continue;
            }
            t.text += d;
        }
        return t;
    }
    std::size_t start = pos_;
    if (c == '$' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '{') {
        // ${scope.name}: the braces belong to the variable, not to a dictionary.
        while (pos_ < text_.size() && text_[pos_] != '}') get();
        if (pos_ >= text_.size()) throw InputError(t.where, "unclosed '${' in a variable name");
        get();
        t.kind = Token::Kind::Word;
        t.text = std::string(text_.substr(start, pos_ - start));
        return t;
    }
    while (pos_ < text_.size()) {
        char d = text_[pos_];
        if (isSpace(d) || isPunctuationChar(d) || d == '"') break;
        if (d == '/' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == '/' || text_[pos_ + 1] == '*')) break;
        get();
    }
    t.text = std::string(text_.substr(start, pos_ - start));
    t.kind = isNumber(t.text) ? Token::Kind::Number : Token::Kind::Word;
    return t;
}

Token Lexer::next()
{
    if (hasPeek_) {
        hasPeek_ = false;
        return std::move(peeked_);
    }
    return lex();
}

const Token& Lexer::peek()
{
    if (!hasPeek_) {
        posBeforePeek_ = pos_;
        lineBeforePeek_ = line_;
        columnBeforePeek_ = column_;
        peeked_ = lex();
        hasPeek_ = true;
    }
    return peeked_;
}

std::size_t Lexer::position() const { return hasPeek_ ? posBeforePeek_ : pos_; }

void Lexer::seek(std::size_t offset)
{
    if (hasPeek_) {
        pos_ = posBeforePeek_;
        line_ = lineBeforePeek_;
        column_ = columnBeforePeek_;
        hasPeek_ = false;
    }
    // Count lines over the skipped bytes so that later messages stay right.
    while (pos_ < offset && pos_ < text_.size()) get();
    pos_ = offset;
}

} // namespace periSlide
