#pragma once
// A parsed dictionary in OpenFOAM syntax (FoamFile header, comments, key value; entries, sub-dictionaries,
// lists, #include, $var expansion, #calc ...). Values are held as raw tokens and typed at look-up, so that
// errors point at the key the user wrote. Every look-up marks its key used; checkUnused() then reports
// misspelled keys with the nearest valid one.
//
// Usage:
//   auto dict = op::Dictionary::fromFile("system/controlDict");
//   double endTime = dict.get<double>("endTime");
//   int n = dict.getOrDefault<int>("purgeWrite", 0, op::atLeast(0));
//   std::string start = dict.getChoice("startFrom", {"firstTime", "startTime", "latestTime"}, "latestTime");
//   const op::Dictionary& probes = dict.subDict("functions").subDict("probes");
//   dict.checkUnused();   // "system/controlDict:12: key 'endTme': unknown key; did you mean 'endTime'?"
//
// Every InputError message starts "file:line: key 'a/b': " (the key path from the top of the file).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/Vector.hpp"
#include "core/dictionary/DimensionSet.hpp"
#include "core/dictionary/Token.hpp"

namespace op {

// Closed or half-open bounds for a numeric look-up; the error message prints them.
struct Range {
    std::optional<double> min, max;
    bool minInclusive = true, maxInclusive = true;
    bool contains(double v) const;
    std::string describe() const;  // e.g. "> 0", "in [0, 1]"
};
Range atLeast(double v);
Range greaterThan(double v);
Range between(double lo, double hi);

class Dictionary;

// One entry: a keyword followed either by a token stream (primitive) or by a sub-dictionary.
class Entry {
public:
    const std::string& keyword() const { return keyword_; }
    bool isPattern() const { return pattern_; }    // a quoted keyword, matched as a regular expression
    const SourcePos& pos() const { return pos_; }  // where the keyword was written
    int lastLine() const { return lastLine_; }     // line of the closing ';' or '}'
    bool isDict() const { return dict_ != nullptr; }
    const std::vector<Token>& tokens() const { return tokens_; }
    // Does a primitive entry start with this word (e.g. "auto" where a number may stand)?
    bool startsWithWord(const std::string& word) const {
        return !isDict() && !tokens_.empty() && tokens_[0].text == word;
    }
    const Dictionary& dict() const { return *dict_; }
    Dictionary& dict() { return *dict_; }
    // Byte offsets in the file that holds the entry (for edits that keep the rest of the file as it was).
    std::size_t beginOffset() const { return beginOffset_; }
    std::size_t valueBeginOffset() const { return valueBeginOffset_; }
    std::size_t endOffset() const { return endOffset_; }  // one past the ';' or '}'

private:
    friend class Dictionary;
    friend class DictionaryParser;
    std::string keyword_;
    SourcePos pos_;
    int lastLine_ = 0;
    std::vector<Token> tokens_;
    std::unique_ptr<Dictionary> dict_;
    std::size_t beginOffset_ = 0, valueBeginOffset_ = 0, endOffset_ = 0;
    bool pattern_ = false;
};

class Dictionary {
public:
    Dictionary();
    ~Dictionary();
    Dictionary(const Dictionary&);
    Dictionary& operator=(const Dictionary&);
    Dictionary(Dictionary&&) noexcept;
    Dictionary& operator=(Dictionary&&) noexcept;

    // Parse a file; #include paths resolve against its folder, #includeEtc against etcDirs().
    static Dictionary fromFile(const std::filesystem::path& file);
    // Parse text; displayName stands for the file in error messages.
    static Dictionary fromString(const std::string& text, const std::string& displayName = "<string>");
    // Folders searched by #includeEtc: $OCEANPARTICLES_DIR/etc, then the etc/ of the source tree.
    static std::vector<std::filesystem::path> etcDirs();

    // Names for messages: the file (as given), and the key path from the top ("functions/probes").
    const std::string& fileName() const;
    std::string keyPath() const;
    int startLine() const;  // line of the opening '{' (1 for a file)
    int endLine() const;    // line of the closing '}' (last line for a file)

    // --- queries -------------------------------------------------------------------------------
    bool found(const std::string& key) const;  // does not mark the key used
    bool isDict(const std::string& key) const;
    const Entry* findEntry(const std::string& key) const;  // exact key, then regex keys (last wins)
    std::vector<std::string> keys() const;                 // in file order
    std::vector<std::string> requestedKeys() const;        // every key a look-up asked for, present or not
    const std::vector<Entry>& entries() const;
    const Dictionary* parent() const;
    const Dictionary* header() const;  // the FoamFile { } block of a file, if it had one

    // --- typed look-ups (mark the key used; errors name file, line, key path, expected and found) ---
    // Supported T: double, float, int, long, std::int64_t, std::size_t, bool (on/off, yes/no, true/false,
    // y/n), std::string (a word or a quoted string), Vec2, Vec3, Eigen::Matrix3d (9 numbers),
    // std::vector<double>, std::vector<int>, std::vector<std::string>, std::vector<Vec2>, std::vector<Vec3>.
    // Numbers may be preceded by a dimension set, which is then checked when `dims` is given.
    template <class T>
    T get(const std::string& key) const;
    template <class T>
    T get(const std::string& key, const Range& range) const;
    template <class T>
    T getOrDefault(const std::string& key, const T& fallback) const;
    template <class T>
    T getOrDefault(const std::string& key, const T& fallback, const Range& range) const;
    // A scalar with its physical dimensions checked: `rho0 [1 -3 0 0 0 0 0] 1000;` or `rho0 1000;`.
    double getDimensioned(const std::string& key, const DimensionSet& dims) const;
    double getDimensionedOrDefault(const std::string& key, const DimensionSet& dims, double fallback) const;
    // A word from a fixed set; the error lists the sorted valid choices and the nearest one.
    std::string getChoice(const std::string& key, const std::vector<std::string>& choices) const;
    std::string getChoice(const std::string& key, const std::vector<std::string>& choices,
                          const std::string& fallback) const;
    const Dictionary& subDict(const std::string& key) const;
    const Dictionary* subDictPtr(const std::string& key) const;  // nullptr if absent; marks used

    // Marks a key used without reading it (e.g. informational keys such as `application`).
    void markUsed(const std::string& key) const;
    // Throws InputError for the first key never looked up, here and in sub-dictionaries that were
    // looked up: "system/controlDict:12: key 'endTme': unknown key; did you mean 'endTime'?"
    // `ignore` lists keys that are allowed to stay unread.
    void checkUnused(const std::vector<std::string>& ignore = {}) const;

    // Errors pointing at this dictionary, or at one of its keys.
    [[noreturn]] void fail(const std::string& message) const;
    [[noreturn]] void failAt(const std::string& key, const std::string& message) const;

    // --- modification (used by tools and by tests) --------------------------------------------
    void set(const std::string& key, const std::string& valueText);  // parsed as a token stream
    Dictionary& addSubDict(const std::string& key);
    bool remove(const std::string& key);

    // Writes the dictionary back in OpenFOAM syntax (expanded form, without comments).
    std::string toString(int indent = 0) const;

private:
    friend class DictionaryParser;
    struct Impl;
    // Find a key for a look-up: records the request and marks the entry used.
    const Entry* lookupIfPresent(const std::string& key) const;
    const Entry& lookup(const std::string& key) const;  // throws, listing the keys present
    void resetEmpty() noexcept;
    std::unique_ptr<Impl> impl_;
};

// Damerau-free Levenshtein distance, and the closest candidate (empty if none is reasonably close).
std::size_t editDistance(const std::string& a, const std::string& b);
std::string nearestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace op
