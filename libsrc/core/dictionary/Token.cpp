#include "core/dictionary/Token.hpp"

namespace op {

namespace {
const std::string unknownFile = "<unknown>";

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + '"';
}
}  // namespace

const std::string& SourcePos::fileName() const {
    return file ? *file : unknownFile;
}

std::string SourcePos::where() const {
    return fileName() + ":" + std::to_string(line);
}

std::string Token::toSource() const {
    switch (kind) {
        case Kind::string:
            return quoted(text);
        case Kind::variable:
            return "$" + text;
        case Kind::directive:
            return "#" + text;
        default:
            return text;
    }
}

std::string Token::describe() const {
    switch (kind) {
        case Kind::word:
            return "the word '" + text + "'";
        case Kind::string:
            return "the string " + quoted(text);
        case Kind::number:
            return "the number " + text;
        case Kind::punctuation:
            return "'" + text + "'";
        case Kind::variable:
            return "the variable '$" + text + "'";
        case Kind::directive:
            return "the directive '#" + text + "'";
        case Kind::error:
            return text;
    }
    return text;
}

std::string joinTokens(const std::vector<Token>& tokens) {
    std::string out;
    bool noSpace = true;
    for (const Token& t : tokens) {
        bool closing = t.isPunct(')') || t.isPunct(']') || t.isPunct(';') || t.isPunct(',');
        if (!noSpace && !closing) out += ' ';
        out += t.toSource();
        noSpace = t.isPunct('(') || t.isPunct('[');
    }
    return out;
}

std::string quoteKeyword(const std::string& keyword, bool pattern) {
    bool plain = !keyword.empty();
    for (char c : keyword) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '"' || c == ';' || c == '{' || c == '}' || c == '[' ||
            c == ']' || c == '$' || c == '\'')
            plain = false;
    }
    return (pattern || !plain) ? quoted(keyword) : keyword;
}

}  // namespace op
