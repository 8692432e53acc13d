#include "core/dictionary/DictionaryParser.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/dictionary/Expression.hpp"
#include "core/dictionary/Tokenizer.hpp"

namespace op {

namespace fs = std::filesystem;

namespace {

constexpr int maxIncludeDepth = 32;
constexpr int maxNesting = 100;
constexpr std::size_t maxExpandedTokens = 10'000'000;

const Entry* findExact(const Dictionary& d, const std::string& key) {
    for (const Entry& e : d.entries())
        if (e.keyword() == key) return &e;
    return nullptr;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

std::string stripBraces(const std::string& name) {
    if (name.size() >= 2 && name.front() == '{' && name.back() == '}') return name.substr(1, name.size() - 2);
    return name;
}

// Names visible from a scope, for "did you mean" in unknown-variable errors.
std::vector<std::string> visibleKeys(const Dictionary& scope) {
    std::vector<std::string> keys;
    for (const Dictionary* d = &scope; d; d = d->parent())
        for (const Entry& e : d->entries()) keys.push_back(e.keyword());
    return keys;
}

std::string contextOf(const Dictionary& d, const std::string& lastKey) {
    std::string path = d.keyPath();
    if (!lastKey.empty()) return "key '" + joinKeyPath(path, lastKey) + "' (or just after it): ";
    if (!path.empty()) return "in dictionary '" + path + "': ";
    return "";
}

bool readFile(const fs::path& file, std::string& text) {
    std::error_code ec;
    if (fs::is_directory(file, ec)) return false;
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    std::ostringstream os;
    os << in.rdbuf();
    text = os.str();
    return !in.bad();
}

}  // namespace

std::unique_ptr<Dictionary> DictionaryParser::newChild(Dictionary& parent, const std::string& keyword,
                                                       const SourcePos& pos) {
    auto child = std::make_unique<Dictionary>();
    Dictionary::Impl& c = *child->impl_;
    c.parent = parent.impl_.get();
    c.keyword = keyword;
    c.file = pos.file ? pos.file : parent.impl_->file;
    c.startLine = c.endLine = pos.line;
    return child;
}

Entry DictionaryParser::cloneEntry(const Entry& e) {
    Entry c;
    c.keyword_ = e.keyword_;
    c.pos_ = e.pos_;
    c.lastLine_ = e.lastLine_;
    c.tokens_ = e.tokens_;
    if (e.dict_) c.dict_ = std::make_unique<Dictionary>(*e.dict_);
    c.beginOffset_ = e.beginOffset_;
    c.valueBeginOffset_ = e.valueBeginOffset_;
    c.endOffset_ = e.endOffset_;
    c.pattern_ = e.pattern_;
    return c;
}

Entry DictionaryParser::makePrimitive(const std::string& keyword, const SourcePos& pos, std::vector<Token> tokens) {
    Entry e;
    e.keyword_ = keyword;
    e.pos_ = pos;
    e.lastLine_ = pos.line;
    e.tokens_ = std::move(tokens);
    return e;
}

void DictionaryParser::addEntry(Dictionary& d, Entry&& e) {
    if (e.dict_) {
        e.dict_->impl_->parent = d.impl_.get();
        e.dict_->impl_->keyword = e.keyword_;
    }
    for (Entry& x : d.impl_->entries) {
        if (x.keyword_ != e.keyword_ || x.pattern_ != e.pattern_) continue;
        if (x.dict_ && e.dict_) {
            for (Entry& c : e.dict_->impl_->entries) addEntry(*x.dict_, std::move(c));
            x.lastLine_ = e.lastLine_;
            x.dict_->impl_->endLine = e.dict_->impl_->endLine;
        } else {
            x = std::move(e);
        }
        return;
    }
    d.impl_->entries.push_back(std::move(e));
}

const std::regex* DictionaryParser::pattern(const Dictionary& d, const std::string& keyword) {
    auto& cache = d.impl_->patterns;
    auto it = cache.find(keyword);
    if (it == cache.end()) {
        try {
            it = cache.emplace(keyword, std::regex(keyword, std::regex::ECMAScript)).first;
        } catch (const std::regex_error&) {
            return nullptr;
        }
    }
    return &it->second;
}

DictionaryParser::Resolved DictionaryParser::resolve(const Dictionary& scope, const std::string& rawName) {
    std::string name = stripBraces(rawName);
    const Dictionary* cur = &scope;
    bool upward = true;
    if (!name.empty() && name[0] == '!') {
        while (cur->parent()) cur = cur->parent();
        name = name.substr(1);
        upward = false;
        if (name.empty()) return {nullptr, cur, ""};
    }
    std::vector<std::string> parts = split(name, '/');
    for (std::size_t k = 0; k < parts.size(); ++k) {
        const std::string& part = parts[k];
        if (part == ".") {
            upward = false;
            continue;
        }
        if (part == "..") {
            cur = cur->parent();
            if (!cur) return {nullptr, nullptr, "'..' goes above the top-level dictionary"};
            upward = false;
            continue;
        }
        if (part.empty()) return {nullptr, nullptr, "empty name between '/'"};
        const Entry* e = nullptr;
        const Dictionary* owner = nullptr;
        if (upward) {
            for (const Dictionary* s = cur; s && !e; s = s->parent()) e = findExact(*s, part), owner = s;
        } else {
            e = findExact(*cur, part), owner = cur;
        }
        if (e) owner->impl_->referenced.insert(part);
        upward = false;
        if (!e) return {nullptr, nullptr, "'" + part + "' not found"};
        if (k + 1 == parts.size()) return {e, nullptr, ""};
        if (!e->isDict()) return {nullptr, nullptr, "'" + part + "' is not a sub-dictionary"};
        cur = &e->dict();
    }
    return {nullptr, cur, ""};
}

void DictionaryParser::failHere(const Dictionary& d, const Token& at, const std::string& message) const {
    throw InputError(at.pos.where() + ": " + contextOf(d, lastKey_) + message);
}

void DictionaryParser::failDirective(const Dictionary& d, const Token& directiveTok, const Token& at,
                                     const std::string& message) const {
    throwAt(at.pos, joinKeyPath(d.keyPath(), "#" + directiveTok.text), message);
}

void DictionaryParser::parseText(Dictionary& dict, const std::string& text,
                                 const std::shared_ptr<const std::string>& name, const fs::path& dir,
                                 std::vector<std::string>& includeStack, bool keepHeader) {
    DictionaryParser p(tokenizeKeepingErrors(text, name), dir, includeStack);
    p.parseHeader(dict, keepHeader);
    p.parseEntries(dict, false, 0);
}

void DictionaryParser::parseHeader(Dictionary& d, bool keep) {
    const Token* t = peek();
    if (!t || !t->isWord() || t->text != "FoamFile") return;
    const Token* open = peek(1);
    if (!open || !open->isPunct('{')) {
        lastKey_ = "FoamFile";
        failHere(d, *t, "the FoamFile header must be a sub-dictionary: FoamFile { format ascii; class dictionary; }");
    }
    const Token keyTok = *t;
    i_ += 2;
    std::unique_ptr<Dictionary> header = newChild(d, "FoamFile", open->pos);
    lastKey_.clear();
    parseEntries(*header, true, 1);
    header->impl_->endLine = t_[i_].pos.line;
    ++i_;  // '}'
    for (const char* key : {"format", "class", "object", "version"}) {
        const Entry* e = findExact(*header, key);
        if (e && (e->isDict() || e->tokens().size() != 1))
            throwAt(e->pos(), joinKeyPath("FoamFile", key), "expected a single word or number in the FoamFile header");
    }
    if (const Entry* f = findExact(*header, "format"); f && f->tokens()[0].text != "ascii")
        throwAt(f->pos(), "FoamFile/format", "only 'ascii' files can be read, found " + f->tokens()[0].describe());
    if (keep && !d.impl_->header) d.impl_->header = std::move(header);
    lastKey_ = "FoamFile";
}

void DictionaryParser::parseEntries(Dictionary& d, bool inBlock, int depth) {
    if (depth > maxNesting) failHere(d, t_[i_ ? i_ - 1 : 0], "sub-dictionaries nested too deeply");
    while (true) {
        const Token* t = peek();
        if (!t) {
            if (inBlock) {
                const Token& last = t_.back();
                throw InputError(last.pos.where() + ": " + contextOf(d, lastKey_) + "missing '}' to close '" +
                                 d.keyPath() + "' opened at line " + std::to_string(d.startLine()) +
                                 " (the file ends first)");
            }
            return;
        }
        if (t->kind == Token::Kind::error) failHere(d, *t, t->text);
        if (t->isPunct(';')) {  // stray ';' are harmless
            ++i_;
            continue;
        }
        if (t->isPunct('}')) {
            if (inBlock) return;
            failHere(d, *t, "unexpected '}' (no '{' is open here)");
        }
        if (t->kind == Token::Kind::directive) {
            directive(d);
            continue;
        }
        if (t->kind == Token::Kind::variable) {
            parseVariableKeyword(d, depth);
            continue;
        }
        if (t->isWord() || t->isString()) {
            const Token keyTok = *t;
            ++i_;
            const Token* next = peek();
            if (next && next->isPunct('{'))
                parseDictEntry(d, keyTok, keyTok.text, keyTok.isString(), depth);
            else
                parsePrimitive(d, keyTok, keyTok.text, keyTok.isString());
            continue;
        }
        failHere(d, *t, "expected a keyword, found " + t->describe());
    }
}

void DictionaryParser::parseDictEntry(Dictionary& d, const Token& keyTok, const std::string& keyword, bool pattern,
                                      int depth) {
    const Token open = t_[i_++];
    if (pattern && !DictionaryParser::pattern(d, keyword))
        throwAt(keyTok.pos, joinKeyPath(d.keyPath(), keyword), "invalid regular expression");
    Dictionary* target = nullptr;
    std::unique_ptr<Dictionary> fresh;
    for (Entry& x : d.impl_->entries)
        if (x.keyword_ == keyword && x.pattern_ == pattern && x.dict_) target = x.dict_.get();
    if (!target) {
        fresh = newChild(d, keyword, open.pos);
        target = fresh.get();
    }
    lastKey_.clear();
    parseEntries(*target, true, depth + 1);
    const Token& close = t_[i_++];
    target->impl_->endLine = close.pos.line;
    lastKey_ = keyword;
    if (fresh) {
        Entry e;
        e.keyword_ = keyword;
        e.pattern_ = pattern;
        e.pos_ = keyTok.pos;
        e.lastLine_ = close.pos.line;
        e.dict_ = std::move(fresh);
        e.beginOffset_ = keyTok.offset;
        e.valueBeginOffset_ = open.offset;
        e.endOffset_ = close.endOffset();
        addEntry(d, std::move(e));
    }
}

void DictionaryParser::parsePrimitive(Dictionary& d, const Token& keyTok, const std::string& keyword, bool pattern) {
    const std::string keyPath = joinKeyPath(d.keyPath(), keyword);
    if (pattern && !DictionaryParser::pattern(d, keyword)) throwAt(keyTok.pos, keyPath, "invalid regular expression");
    std::vector<Token> raw;
    std::vector<const Token*> open;
    std::size_t valueBegin = peek() ? peek()->offset : keyTok.endOffset();
    while (true) {
        const Token* t = peek();
        if (!t) {
            if (!open.empty())
                throwAt(open.back()->pos, keyPath,
                        "'" + open.back()->text + "' opened at line " + std::to_string(open.back()->pos.line) +
                            " is never closed");
            throwAt(t_.back().pos, keyPath,
                    "missing ';' at the end of the value (the file ends first; the entry starts at line " +
                        std::to_string(keyTok.pos.line) + ")");
        }
        if (t->kind == Token::Kind::error) throwAt(t->pos, keyPath, t->text);
        if (t->isPunct(';') && open.empty()) break;
        if (t->isPunct('}') && open.empty())
            throwAt(t->pos, keyPath, "missing ';' at the end of the value (found '}' first)");
        if (t->isPunct('(') || t->isPunct('[') || t->isPunct('{')) open.push_back(t);
        if (t->isPunct(')') || t->isPunct(']') || t->isPunct('}')) {
            static const std::string pairs = "()[]{}";
            char want = pairs[pairs.find(t->text[0]) - 1];
            if (open.empty()) throwAt(t->pos, keyPath, "unexpected '" + t->text + "' (nothing is open)");
            if (open.back()->text[0] != want)
                throwAt(t->pos, keyPath,
                        "'" + t->text + "' does not match the '" + open.back()->text + "' opened at line " +
                            std::to_string(open.back()->pos.line));
            open.pop_back();
        }
        raw.push_back(*t);
        ++i_;
    }
    const Token& semi = t_[i_++];
    lastKey_ = keyword;
    Entry e;
    e.keyword_ = keyword;
    e.pattern_ = pattern;
    e.pos_ = keyTok.pos;
    e.lastLine_ = semi.pos.line;
    e.beginOffset_ = keyTok.offset;
    e.valueBeginOffset_ = valueBegin;
    e.endOffset_ = semi.endOffset();
    if (raw.size() == 1 && raw[0].kind == Token::Kind::variable) {
        Resolved r = resolve(d, raw[0].text);
        const Dictionary* src = r.dict ? r.dict : (r.entry && r.entry->isDict() ? &r.entry->dict() : nullptr);
        if (src) {  // key $otherDict;  copies the whole sub-dictionary
            e.dict_ = std::make_unique<Dictionary>(*src);
            e.dict_->impl_->used.clear();
            e.dict_->impl_->requested.clear();
            addEntry(d, std::move(e));
            return;
        }
    }
    e.tokens_ = expand(d, raw, keyPath);
    addEntry(d, std::move(e));
}

void DictionaryParser::parseVariableKeyword(Dictionary& d, int depth) {
    const Token var = t_[i_++];
    const Token* next = peek();
    Resolved r = resolve(d, var.text);
    if (next && next->isPunct(';')) {  // $sub;  copies all entries of sub here
        ++i_;
        const Dictionary* src = r.dict ? r.dict : (r.entry && r.entry->isDict() ? &r.entry->dict() : nullptr);
        if (!src) {
            if (r.entry)
                throwAt(var.pos, joinKeyPath(d.keyPath(), "$" + var.text),
                        "'$" + var.text + ";' copies a sub-dictionary, but '" + var.text + "' is a value");
            throwAt(var.pos, joinKeyPath(d.keyPath(), "$" + var.text),
                    "unknown sub-dictionary '$" + var.text + "' (" + r.why + ")");
        }
        Dictionary copy(*src);
        for (Entry& e : copy.impl_->entries) addEntry(d, std::move(e));
        return;
    }
    if (next && next->isPunct('{')) {  // $name { ... }  takes its keyword from a variable
        if (!r.entry || r.entry->isDict() || r.entry->tokens().size() != 1 ||
            !(r.entry->tokens()[0].isWord() || r.entry->tokens()[0].isString()))
            throwAt(var.pos, joinKeyPath(d.keyPath(), "$" + var.text),
                    "'$" + var.text + "' used as a keyword must name an entry holding one word");
        const Token& word = r.entry->tokens()[0];
        parseDictEntry(d, var, word.text, word.isString(), depth);
        return;
    }
    throwAt(var.pos, joinKeyPath(d.keyPath(), "$" + var.text),
            "a variable used as a keyword must be followed by ';' ($sub; copies sub-dictionary sub) or '{'");
}

void DictionaryParser::directive(Dictionary& d) {
    const Token dirTok = t_[i_];
    const std::string& name = dirTok.text;
    if (name == "include" || name == "includeIfPresent" || name == "includeEtc") return include(d, dirTok);
    if (name == "remove") return removeKeys(d, dirTok);
    if (name == "inputMode") {  // duplicates always merge; the mode word is accepted and ignored
        i_ += 1;
        const Token* mode = peek();
        if (!mode || !mode->isWord())
            failDirective(d, dirTok, dirTok, "#inputMode must be followed by a word such as merge");
        ++i_;
        return;
    }
    if (name == "calc")
        failDirective(d, dirTok, dirTok, "#calc gives a value and must follow a keyword: key #calc \"1 + 2\";");
    std::vector<std::string> known = {"include", "includeIfPresent", "includeEtc", "remove", "inputMode", "calc"};
    std::string near = nearestMatch(name, known);
    failDirective(d, dirTok, dirTok,
                  "unknown directive '#" + name + "'" + (near.empty() ? "" : "; did you mean '#" + near + "'?") +
                      " (supported: " + listForMessage(known, true) + ")");
}

void DictionaryParser::include(Dictionary& d, const Token& dirTok) {
    ++i_;
    const Token* arg = peek();
    if (!arg || !(arg->isString() || arg->isWord()))
        failDirective(d, dirTok, dirTok, "#" + dirTok.text + " must be followed by a file name in quotes");
    const Token argTok = *arg;
    ++i_;
    std::string path = expandString(d, argTok.text, argTok, joinKeyPath(d.keyPath(), "#" + dirTok.text));
    if (path.size() >= 2 && path[0] == '~' && path[1] == '/') {
        const char* home = std::getenv("HOME");
        path = std::string(home ? home : "") + path.substr(1);
    }
    fs::path file(path);
    std::error_code ec;
    if (dirTok.text == "includeEtc") {
        std::string searched;
        fs::path found;
        for (const fs::path& etc : Dictionary::etcDirs()) {
            searched += (searched.empty() ? "" : ", ") + etc.string();
            if (found.empty() && fs::exists(etc / file, ec)) found = etc / file;
        }
        if (found.empty())
            failDirective(d, dirTok, argTok,
                          "#includeEtc \"" + path + "\": not found in the etc folders (" + searched + ")");
        file = found;
    } else if (file.is_relative()) {
        file = dir_ / file;
    }
    if (!fs::exists(file, ec)) {
        if (dirTok.text == "includeIfPresent") return;
        failDirective(d, dirTok, argTok, "cannot find the included file '" + file.string() + "'");
    }
    std::string canonical = fs::weakly_canonical(file, ec).string();
    if (ec) canonical = file.lexically_normal().string();
    for (const std::string& s : includeStack_) {
        if (s == canonical) {
            std::string chain;
            for (const std::string& f : includeStack_) chain += f + " -> ";
            failDirective(d, dirTok, argTok, "include loop: " + chain + canonical);
        }
    }
    if (static_cast<int>(includeStack_.size()) >= maxIncludeDepth)
        failDirective(d, dirTok, argTok, "#include nested more than " + std::to_string(maxIncludeDepth) + " deep");
    std::string text;
    if (!readFile(file, text))
        failDirective(d, dirTok, argTok, "cannot read the included file '" + file.string() + "'");
    includeStack_.push_back(canonical);
    parseText(d, text, std::make_shared<const std::string>(file.string()), file.parent_path(), includeStack_, false);
    includeStack_.pop_back();
}

void DictionaryParser::removeKeys(Dictionary& d, const Token& dirTok) {
    ++i_;
    std::vector<Token> names;
    const Token* t = peek();
    if (t && t->isPunct('(')) {
        ++i_;
        while ((t = peek()) && !t->isPunct(')')) {
            if (!t->isWord() && !t->isString())
                failDirective(d, dirTok, *t, "#remove ( ... ) expects keys, found " + t->describe());
            names.push_back(*t);
            ++i_;
        }
        if (!t) failDirective(d, dirTok, dirTok, "#remove ( ... ) is missing its ')'");
        ++i_;
    } else if (t && (t->isWord() || t->isString())) {
        names.push_back(*t);
        ++i_;
    } else {
        failDirective(d, dirTok, dirTok, "#remove must be followed by a key or a list of keys ( a b \"c.*\" )");
    }
    auto& entries = d.impl_->entries;
    for (const Token& n : names) {
        std::optional<std::regex> re;
        if (n.isString()) {
            try {
                re.emplace(n.text, std::regex::ECMAScript);
            } catch (const std::regex_error&) {
                failDirective(d, dirTok, n, "#remove: invalid regular expression \"" + n.text + "\"");
            }
        }
        std::erase_if(
            entries, [&](const Entry& e) { return e.keyword_ == n.text || (re && std::regex_match(e.keyword_, *re)); });
    }
}

std::string DictionaryParser::expandString(const Dictionary& d, const std::string& s, const Token& at,
                                           const std::string& keyPath) const {
    std::string out;
    for (std::size_t k = 0; k < s.size();) {
        if (s[k] != '$') {
            out += s[k++];
            continue;
        }
        std::string name;
        std::size_t end = k + 1;
        if (end < s.size() && s[end] == '{') {
            std::size_t close = s.find('}', end);
            if (close == std::string::npos) throwAt(at.pos, keyPath, "unterminated '${' in \"" + s + "\"");
            name = s.substr(end + 1, close - end - 1);
            end = close + 1;
        } else {
            while (end < s.size() && (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '_'))
                name += s[end++];
        }
        if (name.empty()) {
            out += s[k++];
            continue;
        }
        Resolved r = resolve(d, name);
        if (r.entry && !r.entry->isDict()) {
            const auto& tk = r.entry->tokens();
            out += (tk.size() == 1 && tk[0].isString()) ? tk[0].text : joinTokens(tk);
        } else if (const char* env = std::getenv(name.c_str())) {
            out += env;
        } else {
            throwAt(at.pos, keyPath,
                    "unknown variable '$" + name + "' in \"" + s + "\": neither an entry nor an environment variable");
        }
        k = end;
    }
    return out;
}

double DictionaryParser::calc(const Dictionary& d, const Token& exprTok, const std::string& keyPath) const {
    const std::string context = messageAt(exprTok.pos, keyPath, "");
    auto variable = [&](const std::string& name) -> double {
        Resolved r = resolve(d, name);
        if (!r.entry) {
            if (const char* env = std::getenv(stripBraces(name).c_str())) {
                Token t;
                t.text = env;
                if (classifyNumber(t)) return t.number;
            }
            throw InputError(context + "#calc \"" + exprTok.text + "\": unknown variable '$" + name + "'" +
                             (r.why.empty() ? "" : " (" + r.why + ")"));
        }
        const auto& tk = r.entry->tokens();
        // A dimensioned value "[0 1 0 0 0 0 0] 2" counts as its number.
        if (!r.entry->isDict() && !tk.empty() && tk.back().isNumber() &&
            (tk.size() == 1 || tk[tk.size() - 2].isPunct(']')))
            return tk.back().number;
        throw InputError(context + "#calc \"" + exprTok.text + "\": '$" + name + "' is not a single number");
    };
    return evaluateExpression(exprTok.text, variable, context);
}

std::vector<Token> DictionaryParser::expand(const Dictionary& d, const std::vector<Token>& raw,
                                            const std::string& keyPath) const {
    std::vector<Token> out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
        const Token& t = raw[k];
        if (t.kind == Token::Kind::variable) {
            Resolved r = resolve(d, t.text);
            if (r.entry && !r.entry->isDict()) {
                for (Token x : r.entry->tokens()) {
                    x.pos = t.pos;
                    x.offset = t.offset;
                    x.length = t.length;
                    out.push_back(std::move(x));
                }
            } else if (r.entry || r.dict) {
                throwAt(t.pos, keyPath,
                        "'$" + t.text + "' is a sub-dictionary; only 'key $" + t.text +
                            ";' on its own can copy a sub-dictionary");
            } else if (const char* env = std::getenv(stripBraces(t.text).c_str())) {
                std::vector<Token> tk = tokenizeKeepingErrors(env, t.pos.file);
                bool bad = tk.empty() || tk.back().kind == Token::Kind::error;
                if (bad) {
                    Token s = t;
                    s.kind = Token::Kind::string;
                    s.text = env;
                    tk = {s};
                }
                for (Token& x : tk) {
                    x.pos = t.pos;
                    x.offset = t.offset;
                    x.length = t.length;
                    out.push_back(std::move(x));
                }
            } else {
                std::string near = nearestMatch(stripBraces(t.text), visibleKeys(d));
                throwAt(t.pos, keyPath,
                        "unknown variable '$" + t.text + "'" + (r.why.empty() ? "" : " (" + r.why + ")") +
                            ": neither an entry here or in an enclosing dictionary, nor an environment variable" +
                            (near.empty() ? "" : "; did you mean '$" + near + "'?"));
            }
        } else if (t.kind == Token::Kind::directive) {
            if (t.text != "calc")
                throwAt(t.pos, keyPath, "'#" + t.text + "' cannot be used inside a value (only #calc can)");
            if (k + 1 >= raw.size() || !raw[k + 1].isString())
                throwAt(t.pos, keyPath, "#calc must be followed by an expression in quotes: #calc \"2 * $a\"");
            Token n = raw[k + 1];
            n.kind = Token::Kind::word;
            n.text = formatNumber(calc(d, raw[k + 1], keyPath));
            n.offset = t.offset;
            n.length = raw[k + 1].endOffset() - t.offset;
            classifyNumber(n);
            out.push_back(std::move(n));
            ++k;
        } else {
            out.push_back(t);
        }
        if (out.size() > maxExpandedTokens) throwAt(t.pos, keyPath, "the value is too large after $ expansion");
    }
    return out;
}

}  // namespace op
