#pragma once
// Turns tokens into Dictionary entries, expanding #include, $variables, #calc and #remove while
// parsing (as OpenFOAM does), so that a variable sees the entries written before it.
#include <filesystem>
#include <string>
#include <vector>

#include "core/dictionary/DictionaryImpl.hpp"

namespace op {

class DictionaryParser {
public:
    // Parse the text of `file` (named displayName in messages) into `dict`, merging with what is there.
    // includeStack holds the canonical paths of the files being included, to detect loops.
    static void parseText(Dictionary& dict, const std::string& text, const std::shared_ptr<const std::string>& name,
                          const std::filesystem::path& dir, std::vector<std::string>& includeStack, bool keepHeader);

    // Access for the look-up and editing code (the parser is the one friend of Dictionary and Entry).
    static Dictionary::Impl& impl(Dictionary& d) { return *d.impl_; }
    static const Dictionary::Impl& impl(const Dictionary& d) { return *d.impl_; }
    static std::unique_ptr<Dictionary> newChild(Dictionary& parent, const std::string& keyword, const SourcePos& pos);
    // Adds with OpenFOAM's merge rule: a later primitive replaces, a later sub-dictionary merges.
    static void addEntry(Dictionary& dict, Entry&& entry);
    static Entry cloneEntry(const Entry& entry);
    static Entry makePrimitive(const std::string& keyword, const SourcePos& pos, std::vector<Token> tokens);
    // The compiled regular expression of a pattern keyword (nullptr if it does not compile).
    static const std::regex* pattern(const Dictionary& dict, const std::string& keyword);

    // $name resolution: slash scoping a/b, ../x, ./x, !top/x; the first name is searched upward.
    struct Resolved {
        const Entry* entry = nullptr;      // the entry named
        const Dictionary* dict = nullptr;  // or a dictionary reached with '.', '..' or '!'
        std::string why;                   // reason when neither was found
    };
    static Resolved resolve(const Dictionary& scope, const std::string& name);

private:
    DictionaryParser(std::vector<Token> tokens, std::filesystem::path dir, std::vector<std::string>& includeStack)
        : t_(std::move(tokens)), dir_(std::move(dir)), includeStack_(includeStack) {}

    std::vector<Token> t_;
    std::size_t i_ = 0;
    std::filesystem::path dir_;
    std::vector<std::string>& includeStack_;
    std::string lastKey_;

    const Token* peek(std::size_t k = 0) const { return i_ + k < t_.size() ? &t_[i_ + k] : nullptr; }
    [[noreturn]] void failHere(const Dictionary& d, const Token& at, const std::string& message) const;
    // Errors of a directive name it as the key: "key 'functions/#include': ...".
    [[noreturn]] void failDirective(const Dictionary& d, const Token& directiveTok, const Token& at,
                                    const std::string& message) const;

    void parseHeader(Dictionary& d, bool keep);
    void parseEntries(Dictionary& d, bool inBlock, int depth);
    void parseDictEntry(Dictionary& d, const Token& keyTok, const std::string& keyword, bool pattern, int depth);
    void parsePrimitive(Dictionary& d, const Token& keyTok, const std::string& keyword, bool pattern);
    void parseVariableKeyword(Dictionary& d, int depth);
    void directive(Dictionary& d);
    void include(Dictionary& d, const Token& directiveTok);
    void removeKeys(Dictionary& d, const Token& directiveTok);
    std::vector<Token> expand(const Dictionary& d, const std::vector<Token>& raw, const std::string& keyPath) const;
    double calc(const Dictionary& d, const Token& exprTok, const std::string& keyPath) const;
    std::string expandString(const Dictionary& d, const std::string& s, const Token& at,
                             const std::string& keyPath) const;
};

}  // namespace op
