#pragma once
// The lexical layer of the OpenFOAM dictionary syntax: words, quoted strings, numbers and the
// punctuation { } ( ) [ ] ; with // and /* */ comments. Every token keeps its file:line:column.

#include "core/Error.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace periSlide {

struct Token {
    enum class Kind { Word, String, Number, Punctuation, EndOfInput };
    Kind kind = Kind::EndOfInput;
    std::string text;       // the word, the unquoted string, the number as written, or the mark
    SourceLocation where;
    // Byte offsets in the text: the token's first byte and just after its last (the closing '"'
    // of a string), so that a file can be edited in place (core/DictionaryEditor).
    std::size_t begin = 0, end = 0;

    bool isPunctuation(char c) const { return kind == Kind::Punctuation && text.size() == 1 && text[0] == c; }
    bool isEnd() const { return kind == Kind::EndOfInput; }
    /// What the token is, for error messages: "word 'abc'", "';'", "end of file".
    std::string describe() const;
};

/// Splits text into tokens. Keeps its byte position so that binary field data can be read
/// straight after a "N(" token.
class Lexer {
public:
    Lexer(std::string_view text, std::string fileName);

    /// The next token (consumes it).
    Token next();
    /// The next token, without consuming it.
    const Token& peek();

    /// Byte offset just after the last consumed token (no look-ahead pending).
    std::size_t position() const;
    /// Move to a byte offset (after reading raw binary data); drops any look-ahead.
    void seek(std::size_t offset);

    const std::string& fileName() const { return file_; }
    SourceLocation here() const { return {file_, line_, column_}; }

private:
    void skipSpaceAndComments();
    Token lex();
    Token lexToken(); // lex() after the space and comments
    char get();

    std::string_view text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
    bool hasPeek_ = false;
    Token peeked_;
    std::size_t posBeforePeek_ = 0;
    int lineBeforePeek_ = 1, columnBeforePeek_ = 1;
};

/// True if the text is a complete number (integer or floating point).
bool isNumber(std::string_view text);

} // namespace periSlide
