#pragma once
// One lexical token of a dictionary file, with where it came from, so that every error can name
// the file and line the user wrote.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace op {

// A place in a source file. The file name is shared by all tokens of that file.
struct SourcePos {
    std::shared_ptr<const std::string> file;
    int line = 0;
    const std::string& fileName() const;
    std::string where() const;  // "file:line"
};

struct Token {
    enum class Kind {
        word,         // identifiers, booleans, balanced-parenthesis words such as div(phi,U)
        string,       // "quoted" (text holds the unescaped content) or #{ verbatim #}
        number,       // text keeps the spelling; value in number (and integer if isInteger)
        punctuation,  // one of ; { } ( ) [ ] ,
        variable,     // $name or ${name}; text holds what follows the '$'
        directive,    // #name; text holds the name without '#'
        error         // a lexical error; text holds the message (only from tokenizeKeepingErrors)
    };
    Kind kind = Kind::word;
    std::string text;
    double number = 0.0;
    bool isInteger = false;
    std::int64_t integer = 0;
    SourcePos pos;
    std::size_t offset = 0;  // byte offset of the first character in the source text
    std::size_t length = 0;  // bytes the token spans in the source text

    bool isPunct(char c) const { return kind == Kind::punctuation && text.size() == 1 && text[0] == c; }
    bool isWord() const { return kind == Kind::word; }
    bool isString() const { return kind == Kind::string; }
    bool isNumber() const { return kind == Kind::number; }
    std::size_t endOffset() const { return offset + length; }
    // The token as it would be written in a dictionary (strings quoted and escaped).
    std::string toSource() const;
    // For messages: "the number 3", "the word 'abc'", "'('".
    std::string describe() const;
};

// Tokens written back as dictionary text: single spaces, none inside brackets.
std::string joinTokens(const std::vector<Token>& tokens);
// A keyword as it must be written: quoted when it is a pattern or is not a plain word.
std::string quoteKeyword(const std::string& keyword, bool pattern);

}  // namespace op
