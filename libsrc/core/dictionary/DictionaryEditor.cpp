#include "core/dictionary/DictionaryEditor.hpp"

#include <algorithm>
#include <memory>
#include <vector>

#include "core/Error.hpp"
#include "core/dictionary/Tokenizer.hpp"

namespace op {

namespace {

// The layout of the entries of a text, as byte offsets; no expansion happens.
struct TextEntry {
    std::string keyword;
    int line = 0;
    std::size_t begin = 0;       // first byte of the keyword
    std::size_t keywordEnd = 0;  // one past the keyword
    std::size_t valueBegin = 0;  // first byte of the value (or of '{')
    std::size_t semicolon = 0;   // the ';' of a primitive entry
    std::size_t close = 0;       // the '}' of a sub-dictionary
    std::size_t end = 0;         // one past the ';' or '}'
    bool isDict = false;
    std::vector<TextEntry> children;
};

class Scanner {
public:
    Scanner(const std::string& text, const std::string& fileName)
        : t_(tokenize(text, std::make_shared<const std::string>(fileName))) {}

    std::vector<TextEntry> scanAll() {
        std::vector<TextEntry> top;
        scan(top, false, 0);
        return top;
    }

private:
    std::vector<Token> t_;
    std::size_t i_ = 0;

    [[noreturn]] void fail(const Token& at, const std::string& message) const {
        throw InputError(at.pos.where() + ": " + message);
    }
    const Token* peek() const { return i_ < t_.size() ? &t_[i_] : nullptr; }

    // Returns the offset of the closing '}' when inBlock.
    std::size_t scan(std::vector<TextEntry>& out, bool inBlock, int depth) {
        if (depth > 100) fail(t_[i_ ? i_ - 1 : 0], "sub-dictionaries nested too deeply");
        while (const Token* t = peek()) {
            if (t->isPunct(';')) {
                ++i_;
            } else if (t->isPunct('}')) {
                if (!inBlock) fail(*t, "unexpected '}' (no '{' is open here)");
                ++i_;
                return t->offset;
            } else if (t->kind == Token::Kind::directive) {
                ++i_;
                skipDirectiveArgument(*t);
            } else if (t->kind == Token::Kind::variable || t->isWord() || t->isString()) {
                out.push_back(entry());
            } else {
                fail(*t, "expected a keyword, found " + t->describe());
            }
        }
        if (inBlock) fail(t_.back(), "missing '}' at the end of the file");
        return 0;
    }

    void skipDirectiveArgument(const Token& d) {
        const Token* a = peek();
        if (!a) return;
        if (a->isPunct('(') && d.text == "remove") {
            while (peek() && !peek()->isPunct(')')) ++i_;
            if (peek()) ++i_;
        } else if (!a->isPunct(';') && !a->isPunct('}')) {
            ++i_;
        }
    }

    TextEntry entry() {
        const Token& k = t_[i_++];
        TextEntry e;
        e.keyword = k.kind == Token::Kind::variable ? "$" + k.text : k.text;
        e.line = k.pos.line;
        e.begin = k.offset;
        e.keywordEnd = k.endOffset();
        const Token* n = peek();
        if (n && n->isPunct('{')) {
            e.isDict = true;
            e.valueBegin = n->offset;
            ++i_;
            e.close = scan(e.children, true, 1);
            e.end = e.close + 1;
            return e;
        }
        e.valueBegin = n ? n->offset : k.endOffset();
        int depth = 0;
        while (true) {
            const Token* t = peek();
            if (!t) fail(t_.back(), "key '" + e.keyword + "': missing ';' at the end of the value");
            if (depth == 0 && t->isPunct(';')) break;
            if (depth == 0 && t->isPunct('}')) fail(*t, "key '" + e.keyword + "': missing ';' before '}'");
            if (t->isPunct('(') || t->isPunct('[') || t->isPunct('{')) ++depth;
            if (t->isPunct(')') || t->isPunct(']') || t->isPunct('}')) --depth;
            ++i_;
        }
        e.semicolon = peek()->offset;
        e.end = e.semicolon + 1;
        ++i_;
        return e;
    }
};

std::vector<std::string> splitPath(const std::string& keyPath) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : keyPath) {
        if (c == '/') {
            if (!cur.empty()) parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) parts.push_back(cur);
    if (parts.empty()) throw InputError("the key path '" + keyPath + "' names no key");
    return parts;
}

// The last definition of the path (later definitions win).
const TextEntry* find(const std::vector<TextEntry>& entries, const std::vector<std::string>& parts, std::size_t k) {
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
        if (it->keyword != parts[k]) continue;
        if (k + 1 == parts.size()) return &*it;
        if (!it->isDict) continue;
        if (const TextEntry* e = find(it->children, parts, k + 1)) return e;
    }
    return nullptr;
}

std::string indentOfLine(const std::string& text, std::size_t offset) {
    std::size_t start = text.rfind('\n', offset == 0 ? 0 : offset - 1);
    start = (start == std::string::npos || offset == 0) ? 0 : start + 1;
    std::size_t k = start;
    while (k < offset && (text[k] == ' ' || text[k] == '\t')) ++k;
    return text.substr(start, k - start);
}

bool onlySpaceBefore(const std::string& text, std::size_t offset) {
    for (std::size_t k = offset; k > 0; --k) {
        char c = text[k - 1];
        if (c == '\n') return true;
        if (c != ' ' && c != '\t') return false;
    }
    return true;
}

std::string padded(const std::string& keyword) {
    return keyword + std::string(keyword.size() < 15 ? 16 - keyword.size() : 1, ' ');
}

// Entries for parts[k..], the last holding value, one per line (or on one line when compact).
std::string generate(const std::vector<std::string>& parts, std::size_t k, const std::string& value,
                     const std::string& indent, bool compact) {
    if (k + 1 == parts.size())
        return compact ? parts[k] + " " + value + ";" : indent + padded(parts[k]) + value + ";\n";
    if (compact) return parts[k] + " { " + generate(parts, k + 1, value, indent, true) + " }";
    return indent + parts[k] + "\n" + indent + "{\n" + generate(parts, k + 1, value, indent + "    ", false) + indent +
           "}\n";
}

std::string checkedValue(const std::string& value, const std::string& keyPath, const std::string& where) {
    std::vector<Token> tokens = tokenize(value, std::make_shared<const std::string>("<value of " + keyPath + ">"));
    while (!tokens.empty() && tokens.back().isPunct(';')) tokens.pop_back();
    std::vector<char> open;
    for (const Token& t : tokens) {
        if (t.isPunct('(') || t.isPunct('[') || t.isPunct('{')) open.push_back(t.text[0]);
        if (t.isPunct(')') || t.isPunct(']') || t.isPunct('}')) {
            char want = t.text[0] == ')' ? '(' : t.text[0] == ']' ? '[' : '{';
            if (open.empty() || open.back() != want)
                throw InputError(where + ": key '" + keyPath + "': the new value '" + value +
                                 "' has unbalanced brackets");
            open.pop_back();
        }
        if (t.isPunct(';') && open.empty())
            throw InputError(where + ": key '" + keyPath + "': the new value '" + value + "' must not contain ';'");
    }
    if (!open.empty())
        throw InputError(where + ": key '" + keyPath + "': the new value '" + value + "' has unbalanced brackets");
    if (tokens.empty()) return "";
    return value.substr(tokens.front().offset, tokens.back().endOffset() - tokens.front().offset);
}

}  // namespace

std::string setEntryInText(const std::string& text, const std::string& keyPath, const std::string& value,
                           const std::string& fileName) {
    const std::vector<std::string> parts = splitPath(keyPath);
    const std::vector<TextEntry> top = Scanner(text, fileName).scanAll();
    const TextEntry* e = find(top, parts, 0);
    const std::string v = checkedValue(value, keyPath, fileName + ":" + std::to_string(e ? e->line : 1));

    if (e) {
        if (e->isDict)  // a sub-dictionary becomes a plain value
            return text.substr(0, e->keywordEnd) + " " + v + ";" + text.substr(e->end);
        if (e->valueBegin >= e->semicolon)  // "key;" had no value
            return text.substr(0, e->keywordEnd) + (v.empty() ? "" : " " + v) + text.substr(e->semicolon);
        return text.substr(0, e->valueBegin) + v + text.substr(e->semicolon);
    }

    // Walk down the existing sub-dictionaries, then add what is missing at the end of the deepest.
    const std::vector<TextEntry>* level = &top;
    const TextEntry* parent = nullptr;
    std::size_t k = 0;
    for (; k + 1 < parts.size(); ++k) {
        const TextEntry* next = nullptr;
        for (auto it = level->rbegin(); it != level->rend() && !next; ++it)
            if (it->keyword == parts[k] && it->isDict) next = &*it;
        if (!next) break;
        parent = next;
        level = &next->children;
    }
    if (!parent) {
        std::string indent = top.empty() ? "" : indentOfLine(text, top.back().begin);
        std::string add = generate(parts, k, v, indent, false);
        if (top.empty()) return text + (text.empty() || text.back() == '\n' ? "" : "\n") + add;
        // After the line that holds the end of the last entry, so a trailing comment stays with it.
        std::size_t eol = text.find('\n', top.back().end);
        if (eol == std::string::npos) return text + "\n" + add;
        return text.substr(0, eol + 1) + add + text.substr(eol + 1);
    }
    std::size_t close = parent->close;
    if (onlySpaceBefore(text, close)) {
        std::string parentIndent = indentOfLine(text, parent->begin);
        std::string indent =
            parent->children.empty() ? parentIndent + "    " : indentOfLine(text, parent->children.back().begin);
        if (!parent->children.empty() && !onlySpaceBefore(text, parent->children.back().begin))
            indent = parentIndent + "    ";
        std::size_t lineStart = close;
        while (lineStart > 0 && text[lineStart - 1] != '\n') --lineStart;
        return text.substr(0, lineStart) + generate(parts, k, v, indent, false) + text.substr(lineStart);
    }
    std::string add = generate(parts, k, v, "", true);
    bool spaceBefore = close > 0 && (text[close - 1] == ' ' || text[close - 1] == '\t');
    return text.substr(0, close) + (spaceBefore ? "" : " ") + add + " " + text.substr(close);
}

void checkTextSyntax(const std::string& text, const std::string& fileName) {
    Scanner(text, fileName).scanAll();
}

std::string removeEntryFromText(const std::string& text, const std::string& keyPath, const std::string& fileName) {
    const std::vector<std::string> parts = splitPath(keyPath);
    std::string out = text;
    bool removed = false;
    while (true) {
        const std::vector<TextEntry> top = Scanner(out, fileName).scanAll();
        const TextEntry* e = find(top, parts, 0);
        if (!e) break;
        removed = true;
        std::size_t begin = e->begin, end = e->end;
        auto skipBlanks = [&](std::size_t k) {
            while (k < out.size() && (out[k] == ' ' || out[k] == '\t' || out[k] == '\r')) ++k;
            return k;
        };
        std::size_t after = skipBlanks(end);
        // A comment after the entry on its own line goes with it.
        std::size_t eol = std::min(out.find('\n', after), out.size());
        if (out.compare(after, 2, "//") == 0) {
            after = eol;
        } else if (out.compare(after, 2, "/*") == 0) {
            std::size_t close = out.find("*/", after + 2);
            if (close != std::string::npos && close < eol) after = skipBlanks(close + 2);
        }
        if (onlySpaceBefore(out, begin) && (after == out.size() || out[after] == '\n')) {
            while (begin > 0 && out[begin - 1] != '\n') --begin;  // the whole line goes
            end = after < out.size() ? after + 1 : after;
        } else if (begin > 0 && out[begin - 1] == ' ' && end < out.size() && out[end] == ' ') {
            ++end;
        }
        out.erase(begin, end - begin);
    }
    if (!removed) throw InputError(fileName + ":1: key '" + keyPath + "': not found, so there is nothing to remove");
    return out;
}

}  // namespace op
