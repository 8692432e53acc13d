#pragma once
// Private state of a Dictionary, shared by the parser and the look-up code (not installed API).
#include <map>
#include <regex>
#include <set>

#include "core/dictionary/Dictionary.hpp"

namespace op {

struct Dictionary::Impl {
    Dictionary* self = nullptr;  // the Dictionary that owns this Impl (kept current on move)
    Impl* parent = nullptr;      // Impl of the enclosing dictionary; stable because Impls live on the heap
    std::string keyword;         // key of this dictionary in its parent
    std::string detachedPath;    // key path of a copy taken out of its parent, for messages
    std::shared_ptr<const std::string> file = std::make_shared<const std::string>("<dictionary>");
    int startLine = 1, endLine = 1;
    std::vector<Entry> entries;
    std::unique_ptr<Dictionary> header;
    mutable std::set<std::string> used;       // keywords of entries that were looked up
    mutable std::set<std::string> requested;  // every key asked for, present or not (for suggestions)
    // Keywords of entries that a $variable or #calc referred to: they are the user's named values (`a 1;` then
    // `max ($a 2);`), so checkUnused does not report them even if the application never reads them itself.
    mutable std::set<std::string> referenced;
    mutable std::map<std::string, std::regex> patterns;
};

// "file:line: key 'a/b': message" (the key part is left out when keyPath is empty).
std::string messageAt(const SourcePos& pos, const std::string& keyPath, const std::string& message);
[[noreturn]] void throwAt(const SourcePos& pos, const std::string& keyPath, const std::string& message);
std::string joinKeyPath(const std::string& prefix, const std::string& key);
// "(a b c)" for messages, sorted if asked, with at most `limit` items.
std::string listForMessage(std::vector<std::string> items, bool sorted, std::size_t limit = 40);
// Shortest text that reads back as the same double.
std::string formatNumber(double v);

}  // namespace op
