#include "core/dictionary/Tokenizer.hpp"

#include <charconv>
#include <cfloat>
#include <cmath>
#include <cstdlib>

#include "core/Error.hpp"

namespace op {

namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
bool isAlpha(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool isPunctuation(char c) {
    return c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']' || c == ',';
}

class Lexer {
public:
    Lexer(const std::string& text, const std::shared_ptr<const std::string>& file) : s_(text), file_(file) {}

    std::vector<Token> run() {
        while (true) {
            if (!skipSpaceAndComments()) break;
            if (i_ >= s_.size()) break;
            if (!next()) break;
        }
        return std::move(tokens_);
    }

private:
    const std::string& s_;
    std::shared_ptr<const std::string> file_;
    std::size_t i_ = 0;
    int line_ = 1;
    std::vector<Token> tokens_;

    char at(std::size_t k) const { return k < s_.size() ? s_[k] : '\0'; }
    bool commentStart(std::size_t k) const { return at(k) == '/' && (at(k + 1) == '/' || at(k + 1) == '*'); }

    Token make(Token::Kind kind, std::size_t begin, int line) const {
        Token t;
        t.kind = kind;
        t.pos = SourcePos{file_, line};
        t.offset = begin;
        t.length = i_ - begin;
        return t;
    }

    bool error(const std::string& message, int line) {
        Token t;
        t.kind = Token::Kind::error;
        t.text = message;
        t.pos = SourcePos{file_, line};
        t.offset = i_;
        tokens_.push_back(std::move(t));
        return false;
    }

    bool skipSpaceAndComments() {
        while (i_ < s_.size()) {
            char c = s_[i_];
            if (isSpace(c)) {
                if (c == '\n') ++line_;
                ++i_;
            } else if (c == '/' && at(i_ + 1) == '/') {
                while (i_ < s_.size() && s_[i_] != '\n') ++i_;
            } else if (c == '/' && at(i_ + 1) == '*') {
                int startLine = line_;
                std::size_t end = s_.find("*/", i_ + 2);
                if (end == std::string::npos) {
                    i_ = s_.size();
                    return error("unterminated comment '/*' (opened at line " + std::to_string(startLine) + ")",
                                 startLine);
                }
                for (std::size_t k = i_; k < end; ++k)
                    if (s_[k] == '\n') ++line_;
                i_ = end + 2;
            } else {
                break;
            }
        }
        return true;
    }

    bool next() {
        std::size_t begin = i_;
        int line = line_;
        char c = s_[i_];
        if (isPunctuation(c)) {
            ++i_;
            Token t = make(Token::Kind::punctuation, begin, line);
            t.text = std::string(1, c);
            tokens_.push_back(std::move(t));
            return true;
        }
        if (c == '"') return readString(begin, line);
        if (c == '$') return readVariable(begin, line);
        if (c == '#') return readDirective(begin, line);
        if (c == '\'') return error("unexpected character ''' (use \"double quotes\" for strings)", line);
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            return error("unexpected control character (code " +
                             std::to_string(static_cast<int>(static_cast<unsigned char>(c))) + ")",
                         line);
        return readWord(begin, line);
    }

    bool readString(std::size_t begin, int line) {
        std::string value;
        ++i_;
        while (true) {
            if (i_ >= s_.size())
                return error("unterminated string (opened at line " + std::to_string(line) + ")", line);
            char c = s_[i_];
            if (c == '"') break;
            if (c == '\\' && i_ + 1 < s_.size()) {
                char n = s_[i_ + 1];
                if (n == '"' || n == '\\') {
                    value += n;
                    i_ += 2;
                    continue;
                }
                if (n == '\n') {  // line continuation
                    ++line_;
                    i_ += 2;
                    continue;
                }
            }
            if (c == '\n') ++line_;
            value += c;
            ++i_;
        }
        ++i_;
        Token t = make(Token::Kind::string, begin, line);
        t.text = std::move(value);
        tokens_.push_back(std::move(t));
        return true;
    }

    bool readVariable(std::size_t begin, int line) {
        ++i_;
        std::string name;
        if (at(i_) == '{') {
            int depth = 0;
            std::size_t k = i_;
            for (; k < s_.size(); ++k) {
                if (s_[k] == '{')
                    ++depth;
                else if (s_[k] == '}' && --depth == 0)
                    break;
                else if (s_[k] == '\n')
                    return error("unterminated variable '${' (missing '}')", line);
            }
            if (k >= s_.size()) return error("unterminated variable '${' (missing '}')", line);
            name = s_.substr(i_, k + 1 - i_);
            i_ = k + 1;
            if (name.size() <= 2) return error("empty variable name '${}'", line);
        } else {
            while (i_ < s_.size()) {
                char c = s_[i_];
                if (isSpace(c) || isPunctuation(c) || c == '"' || c == '\'' || c == '$' || c == '#' ||
                    commentStart(i_) || static_cast<unsigned char>(c) < 0x20)
                    break;
                name += c;
                ++i_;
            }
            if (name.empty()) return error("'$' must be followed by a variable name", line);
        }
        Token t = make(Token::Kind::variable, begin, line);
        t.text = std::move(name);
        tokens_.push_back(std::move(t));
        return true;
    }

    bool readDirective(std::size_t begin, int line) {
        ++i_;
        if (at(i_) == '{') {  // #{ verbatim text #}
            std::size_t end = s_.find("#}", i_ + 1);
            if (end == std::string::npos) return error("unterminated verbatim block '#{' (missing '#}')", line);
            Token t;
            t.kind = Token::Kind::string;
            t.text = s_.substr(i_ + 1, end - i_ - 1);
            for (char c : t.text)
                if (c == '\n') ++line_;
            i_ = end + 2;
            t.pos = SourcePos{file_, line};
            t.offset = begin;
            t.length = i_ - begin;
            tokens_.push_back(std::move(t));
            return true;
        }
        std::string name;
        while (i_ < s_.size() && (isAlpha(s_[i_]) || isDigit(s_[i_]) || s_[i_] == '_')) name += s_[i_++];
        if (name.empty()) return error("'#' must be followed by a directive name such as #include", line);
        Token t = make(Token::Kind::directive, begin, line);
        t.text = std::move(name);
        tokens_.push_back(std::move(t));
        return true;
    }

    bool readWord(std::size_t begin, int line) {
        int depth = 0;
        while (i_ < s_.size()) {
            char c = s_[i_];
            if (isSpace(c) || c == '"' || c == '\'' || c == ';' || c == '{' || c == '}' || c == '[' || c == ']' ||
                commentStart(i_) || static_cast<unsigned char>(c) < 0x20)
                break;
            if (c == '(') {
                // "3(1 2 3)" is a size followed by a list, as in OpenFOAM's sized lists.
                Token probe;
                probe.text = s_.substr(begin, i_ - begin);
                if (depth == 0 && classifyNumber(probe)) break;
                ++depth;
            }
            if (c == ')') {
                if (depth == 0) break;
                --depth;
            }
            ++i_;
        }
        Token t = make(Token::Kind::word, begin, line);
        t.text = s_.substr(begin, i_ - begin);
        if (depth > 0) return error("unbalanced '(' in the word '" + t.text + "'", line);
        if (!classifyNumber(t) && t.kind == Token::Kind::error) return error(t.text, line);
        tokens_.push_back(std::move(t));
        return true;
    }
};

}  // namespace

bool classifyNumber(Token& t) {
    const std::string& s = t.text;
    std::size_t k = 0, n = s.size();
    if (k < n && (s[k] == '+' || s[k] == '-')) ++k;
    std::size_t digits = 0;
    bool integral = true;
    while (k < n && isDigit(s[k])) ++k, ++digits;
    if (k < n && s[k] == '.') {
        integral = false;
        ++k;
        while (k < n && isDigit(s[k])) ++k, ++digits;
    }
    if (digits == 0) return false;
    if (k < n && (s[k] == 'e' || s[k] == 'E')) {
        integral = false;
        ++k;
        if (k < n && (s[k] == '+' || s[k] == '-')) ++k;
        std::size_t expDigits = 0;
        while (k < n && isDigit(s[k])) ++k, ++expDigits;
        if (expDigits == 0) return false;
    }
    if (k != n) return false;
    const char* first = s.data() + (s[0] == '+' ? 1 : 0);
    double v = 0;
    auto [p, ec] = std::from_chars(first, s.data() + n, v);
    if (ec == std::errc::result_out_of_range)
        v = std::strtod(std::string(first, s.data() + n).c_str(), nullptr);
    else if (ec != std::errc() || p != s.data() + n)
        return false;
    // Underflow: 1e-400 would read as 0 (and switch off whatever it scales); a denormal has lost its digits.
    if (std::isfinite(v) && (ec == std::errc::result_out_of_range || (v != 0 && std::fabs(v) < DBL_MIN))) {
        t.kind = Token::Kind::error;
        t.text = "the number " + s + " is smaller than a double holds (2.2e-308); write 0 if you mean zero";
        return false;
    }
    if (!std::isfinite(v)) {
        t.kind = Token::Kind::error;
        t.text = "the number " + s + " is out of range";
        return false;
    }
    t.kind = Token::Kind::number;
    t.number = v;
    t.isInteger = false;
    if (integral) {
        std::int64_t iv = 0;
        auto [q, ec2] = std::from_chars(first, s.data() + n, iv);
        if (ec2 == std::errc() && q == s.data() + n) {
            t.isInteger = true;
            t.integer = iv;
        }
    }
    return true;
}

std::vector<Token> tokenizeKeepingErrors(const std::string& text, const std::shared_ptr<const std::string>& file) {
    return Lexer(text, file).run();
}

std::vector<Token> tokenize(const std::string& text, const std::shared_ptr<const std::string>& file) {
    std::vector<Token> tokens = tokenizeKeepingErrors(text, file);
    if (!tokens.empty() && tokens.back().kind == Token::Kind::error)
        throw InputError(tokens.back().pos.where() + ": " + tokens.back().text);
    return tokens;
}

}  // namespace op
