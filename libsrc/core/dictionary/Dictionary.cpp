#include "core/dictionary/Dictionary.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/dictionary/DictionaryParser.hpp"
#include "core/dictionary/Tokenizer.hpp"

namespace op {

namespace fs = std::filesystem;
using P = DictionaryParser;

// --- message helpers -----------------------------------------------------------------------------

std::string messageAt(const SourcePos& pos, const std::string& keyPath, const std::string& message) {
    return pos.where() + ": " + (keyPath.empty() ? "" : "key '" + keyPath + "': ") + message;
}

void throwAt(const SourcePos& pos, const std::string& keyPath, const std::string& message) {
    throw InputError(messageAt(pos, keyPath, message));
}

std::string joinKeyPath(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "/" + key;
}

std::string listForMessage(std::vector<std::string> items, bool sorted, std::size_t limit) {
    if (sorted) std::sort(items.begin(), items.end());
    std::string s = "(";
    for (std::size_t k = 0; k < items.size() && k < limit; ++k) s += (k ? " " : "") + items[k];
    if (items.size() > limit) s += " ... " + std::to_string(items.size() - limit) + " more";
    return s + ")";
}

std::string formatNumber(double v) {
    char buf[64];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc() ? std::string(buf, p) : std::to_string(v);
}

// --- Range ----------------------------------------------------------------------------------------

bool Range::contains(double v) const {
    if (min && (minInclusive ? v < *min : v <= *min)) return false;
    if (max && (maxInclusive ? v > *max : v >= *max)) return false;
    return true;
}

std::string Range::describe() const {
    if (min && max)
        return std::string("in ") + (minInclusive ? "[" : "(") + formatNumber(*min) + ", " + formatNumber(*max) +
               (maxInclusive ? "]" : ")");
    if (min) return (minInclusive ? ">= " : "> ") + formatNumber(*min);
    if (max) return (maxInclusive ? "<= " : "< ") + formatNumber(*max);
    return "any value";
}

Range atLeast(double v) {
    return Range{v, std::nullopt, true, true};
}
Range greaterThan(double v) {
    return Range{v, std::nullopt, false, true};
}
Range between(double lo, double hi) {
    return Range{lo, hi, true, true};
}

// --- construction ---------------------------------------------------------------------------------

Dictionary::Dictionary() : impl_(std::make_unique<Impl>()) {
    impl_->self = this;
}
Dictionary::~Dictionary() = default;

Dictionary::Dictionary(const Dictionary& o) : impl_(std::make_unique<Impl>()) {
    *this = o;
}

Dictionary& Dictionary::operator=(const Dictionary& o) {
    if (this == &o) return *this;
    auto fresh = std::make_unique<Impl>();
    fresh->self = this;
    // A copy stands alone but keeps its key path for messages; assigning into a sub-dictionary
    // keeps that sub-dictionary's place in its parent.
    Impl* place = impl_ ? impl_->parent : nullptr;
    fresh->parent = place;
    fresh->keyword = place ? impl_->keyword : o.impl_->keyword;
    fresh->detachedPath = o.keyPath();
    fresh->file = o.impl_->file;
    fresh->startLine = o.impl_->startLine;
    fresh->endLine = o.impl_->endLine;
    fresh->used = o.impl_->used;
    fresh->requested = o.impl_->requested;
    fresh->referenced = o.impl_->referenced;
    fresh->patterns = o.impl_->patterns;
    if (o.impl_->header) fresh->header = std::make_unique<Dictionary>(*o.impl_->header);
    // Build the copy completely before dropping the old state: `o` may live inside it.
    for (const Entry& e : o.impl_->entries) fresh->entries.push_back(P::cloneEntry(e));
    for (Entry& e : fresh->entries)
        if (e.isDict()) P::impl(e.dict()).parent = fresh.get();
    if (fresh->header) P::impl(*fresh->header).parent = fresh.get();
    impl_ = std::move(fresh);
    return *this;
}

// A moved dictionary stands alone (keeping its key path for messages), unless it is assigned into a
// sub-dictionary, which keeps its place; the source may even live inside the target.
Dictionary::Dictionary(Dictionary&& o) noexcept {
    if (!o.impl_) return;
    std::string path = o.keyPath();
    impl_ = std::move(o.impl_);
    impl_->self = this;
    if (impl_->parent) impl_->detachedPath = std::move(path);
    impl_->parent = nullptr;
    o.resetEmpty();
}

Dictionary& Dictionary::operator=(Dictionary&& o) noexcept {
    if (this == &o || !o.impl_) return *this;
    Impl* place = impl_ ? impl_->parent : nullptr;
    std::string keyword = place ? impl_->keyword : o.impl_->keyword;
    std::string path = o.keyPath();
    std::unique_ptr<Impl> incoming = std::move(o.impl_);
    incoming->self = this;
    incoming->parent = place;
    incoming->keyword = std::move(keyword);
    if (!place) incoming->detachedPath = std::move(path);
    o.resetEmpty();
    impl_ = std::move(incoming);
    return *this;
}

// A moved-from dictionary is empty but usable (the allocation is tiny; failing it terminates).
void Dictionary::resetEmpty() noexcept {
    impl_ = std::make_unique<Impl>();
    impl_->self = this;
}

Dictionary Dictionary::fromFile(const fs::path& file) {
    std::error_code ec;
    std::ifstream in(file, std::ios::binary);
    if (!in || fs::is_directory(file, ec)) throw InputError(file.string() + ": cannot open the dictionary file");
    std::ostringstream os;
    os << in.rdbuf();
    const std::string text = os.str();
    Dictionary d;
    d.impl_->file = std::make_shared<const std::string>(file.string());
    std::vector<std::string> stack{fs::weakly_canonical(file, ec).string()};
    P::parseText(d, text, d.impl_->file, file.parent_path(), stack, true);
    d.impl_->endLine = std::max(1, static_cast<int>(std::count(text.begin(), text.end(), '\n')));
    return d;
}

Dictionary Dictionary::fromString(const std::string& text, const std::string& displayName) {
    Dictionary d;
    d.impl_->file = std::make_shared<const std::string>(displayName);
    std::vector<std::string> stack;
    P::parseText(d, text, d.impl_->file, fs::path(), stack, true);
    d.impl_->endLine = std::max(1, static_cast<int>(std::count(text.begin(), text.end(), '\n')));
    return d;
}

std::vector<fs::path> Dictionary::etcDirs() {
    std::vector<fs::path> dirs;
    if (const char* root = std::getenv("OCEANPARTICLES_DIR"); root && *root) dirs.push_back(fs::path(root) / "etc");
#ifdef OP_SOURCE_ETC_DIR
    // The source tree this library was built from (set by CMake for this file only).
    const fs::path tree(OP_SOURCE_ETC_DIR);
    if (std::find(dirs.begin(), dirs.end(), tree) == dirs.end()) dirs.push_back(tree);
#endif
    return dirs;
}

// --- names ----------------------------------------------------------------------------------------

const std::string& Dictionary::fileName() const {
    return *impl_->file;
}

std::string Dictionary::keyPath() const {
    if (!impl_->parent) return impl_->detachedPath;
    return joinKeyPath(impl_->parent->self->keyPath(), impl_->keyword);
}

int Dictionary::startLine() const {
    return impl_->startLine;
}
int Dictionary::endLine() const {
    return impl_->endLine;
}

// --- queries --------------------------------------------------------------------------------------

const Entry* Dictionary::findEntry(const std::string& key) const {
    for (const Entry& e : impl_->entries)
        if (e.keyword() == key) return &e;
    for (auto it = impl_->entries.rbegin(); it != impl_->entries.rend(); ++it) {
        if (!it->isPattern()) continue;
        const std::regex* re = P::pattern(*this, it->keyword());
        if (re && std::regex_match(key, *re)) return &*it;
    }
    return nullptr;
}

bool Dictionary::found(const std::string& key) const {
    return findEntry(key) != nullptr;
}

bool Dictionary::isDict(const std::string& key) const {
    const Entry* e = findEntry(key);
    return e && e->isDict();
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> k;
    for (const Entry& e : impl_->entries) k.push_back(e.keyword());
    return k;
}

const std::vector<Entry>& Dictionary::entries() const {
    return impl_->entries;
}
const Dictionary* Dictionary::parent() const {
    return impl_->parent ? impl_->parent->self : nullptr;
}
const Dictionary* Dictionary::header() const {
    return impl_->header.get();
}

std::vector<std::string> Dictionary::requestedKeys() const {
    return {impl_->requested.begin(), impl_->requested.end()};
}

const Entry* Dictionary::lookupIfPresent(const std::string& key) const {
    impl_->requested.insert(key);
    const Entry* e = findEntry(key);
    if (e) impl_->used.insert(e->keyword());
    return e;
}

const Entry& Dictionary::lookup(const std::string& key) const {
    if (const Entry* e = lookupIfPresent(key)) return *e;
    std::vector<std::string> present = keys();
    std::string near = nearestMatch(key, present);
    std::string where = keyPath().empty() ? "the file"
                                          : "dictionary '" + keyPath() + "' (lines " + std::to_string(startLine()) +
                                                "-" + std::to_string(endLine()) + ")";
    throwAt(SourcePos{impl_->file, startLine()}, joinKeyPath(keyPath(), key),
            "missing from " + where + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                (present.empty() ? "; the dictionary is empty" : "; keys present: " + listForMessage(present, false)));
}

void Dictionary::markUsed(const std::string& key) const {
    (void)lookupIfPresent(key);
}

void Dictionary::checkUnused(const std::vector<std::string>& ignore) const {
    for (const Entry& e : impl_->entries) {
        if (std::find(ignore.begin(), ignore.end(), e.keyword()) != ignore.end()) continue;
        if (impl_->referenced.count(e.keyword()) && !impl_->used.count(e.keyword())) continue;
        if (!impl_->used.count(e.keyword())) {
            std::vector<std::string> candidates;
            for (const std::string& r : impl_->requested)
                if (r != e.keyword()) candidates.push_back(r);
            std::string near = nearestMatch(e.keyword(), candidates);
            std::string msg = "unknown key";
            if (!near.empty())
                msg += "; did you mean '" + near + "'?";
            else if (!candidates.empty())
                msg += "; the keys read here are " + listForMessage(candidates, true);
            else
                msg += " (nothing is read from this dictionary)";
            throwAt(e.pos(), joinKeyPath(keyPath(), e.keyword()), msg);
        }
        if (e.isDict()) e.dict().checkUnused();
    }
}

void Dictionary::fail(const std::string& message) const {
    SourcePos pos{impl_->file, startLine()};
    if (keyPath().empty()) throw InputError(pos.where() + ": " + message);
    throw InputError(pos.where() + ": in dictionary '" + keyPath() + "': " + message);
}

void Dictionary::failAt(const std::string& key, const std::string& message) const {
    const Entry* e = findEntry(key);
    throwAt(e ? e->pos() : SourcePos{impl_->file, startLine()}, joinKeyPath(keyPath(), key), message);
}

// --- modification ---------------------------------------------------------------------------------

void Dictionary::set(const std::string& key, const std::string& valueText) {
    std::vector<Token> tokens = tokenize(valueText, std::make_shared<const std::string>("<value of " + key + ">"));
    while (!tokens.empty() && tokens.back().isPunct(';')) tokens.pop_back();
    int depth = 0;
    for (const Token& t : tokens) {
        if (t.isPunct('(') || t.isPunct('[') || t.isPunct('{')) ++depth;
        if (t.isPunct(')') || t.isPunct(']') || t.isPunct('}')) --depth;
        if (depth < 0 || (depth == 0 && t.isPunct(';')))
            throw InputError("invalid value for key '" + joinKeyPath(keyPath(), key) + "': '" + valueText + "'");
    }
    if (depth != 0)
        throw InputError("invalid value for key '" + joinKeyPath(keyPath(), key) + "': unbalanced brackets in '" +
                         valueText + "'");
    P::addEntry(*this, P::makePrimitive(key, SourcePos{impl_->file, endLine()}, std::move(tokens)));
}

Dictionary& Dictionary::addSubDict(const std::string& key) {
    for (Entry& e : impl_->entries)
        if (e.keyword() == key && e.isDict()) return e.dict();
    Entry e = P::makePrimitive(key, SourcePos{impl_->file, endLine()}, {});
    e.dict_ = P::newChild(*this, key, e.pos());
    Dictionary* child = e.dict_.get();
    P::addEntry(*this, std::move(e));
    return *child;
}

bool Dictionary::remove(const std::string& key) {
    return std::erase_if(impl_->entries, [&](const Entry& e) { return e.keyword() == key; }) > 0;
}

// --- writing --------------------------------------------------------------------------------------

std::string Dictionary::toString(int indent) const {
    const std::string pad(static_cast<std::size_t>(std::max(0, indent)), ' ');
    std::string out;
    if (impl_->header && !impl_->parent)
        out += pad + "FoamFile\n" + pad + "{\n" + impl_->header->toString(indent + 4) + pad + "}\n\n";
    for (const Entry& e : impl_->entries) {
        std::string kw = quoteKeyword(e.keyword(), e.isPattern());
        if (e.isDict()) {
            out += pad + kw + "\n" + pad + "{\n" + e.dict().toString(indent + 4) + pad + "}\n";
        } else {
            out += pad + kw;
            if (!e.tokens().empty())
                out += std::string(kw.size() < 15 ? 16 - kw.size() : 1, ' ') + joinTokens(e.tokens());
            out += ";\n";
        }
    }
    return out;
}

}  // namespace op
