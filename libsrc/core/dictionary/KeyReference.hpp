#pragma once
// The key reference: a dictionary's keys described once, beside the code that reads them, and read through that
// description, so that the default, the range and the choices `<application> -doc` prints are the ones the code
// applies. From the same descriptions come the annotated dictionaries in etc/caseDicts/annotated/ and the pages in
// docs/ (bin/opKeyReference; a test fails when the committed ones differ from what the code describes).
//
//   // in the .cpp that reads system/controlDict
//   const op::KeyReference& controlDictKeys = op::KeyReference::add({
//       .name = "controlDict", .file = "system/controlDict", .summary = "time, output and function objects",
//       .keys = {{.name = "endTime", .type = "scalar", .example = "1", .units = "s", .meaning = "the run stops here"},
//                {.name = "maxCo", .type = "scalar", .fallback = "1", .range = op::greaterThan(0), ...}},
//       .reader = [](const op::Dictionary& d) { op::TimeControls::read(d); }});
//   double maxCo = controlDictKeys.get<double>(dict, "maxCo");   // 1 when absent; > 0 checked
//
// A unit test reads each reference's annotated dictionary with the reference's reader: the reader must accept
// every key described (none is described that nothing reads) and ask for no key that is not described.
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/dictionary/Dictionary.hpp"

namespace op {

// A key, or a sub-dictionary's key by its path ("kernel/hdx"); a sub-dictionary is itself described, type dictionary.
// A path segment in angle brackets stands for a name the user chooses ("damping/<zone>/start"; the example names one).
struct KeyDescription {
    std::string name{};
    std::string type{};                  // scalar, integer, switch, word, vector, list, dictionary ...
    std::string fallback{};              // the default as a dictionary value; empty: the key is required
    std::string example{};               // a value for the annotated dictionary where the key is required
    std::vector<std::string> choices{};  // the valid words of a `word` key
    std::optional<Range> range{};        // the valid values of a number
    std::string units{};                 // SI units, "-" for a pure number, empty where none apply
    std::string meaning{};
    std::string aliasOf{};  // a second name accepted for the key `aliasOf` (not in the annotated file)
    bool optional = false;  // absent by default (shown commented out in the annotated file): a sub-dictionary, or a
                            // key whose default is computed from other settings
    std::string alternativeTo{};  // given instead of that key, never with it (shown commented out)
    std::string onlyWith{};       // read only when the sibling `type` is one of these (space-separated; shown
                                  // commented out otherwise)
};

class KeyReference {
public:
    std::string name{};                 // what -doc NAME prints: "controlDict"
    std::string file{};                 // where the dictionary lives in a case: "system/controlDict"
    std::string summary{};              // one line
    std::vector<std::string> usedBy{};  // the applications that read it
    std::vector<KeyDescription> keys{};
    std::function<void(const Dictionary&)> reader{};  // reads a dictionary as the application does (for the test)

    // Registers a reference (at static initialisation, in the file that reads the dictionary).
    static const KeyReference& add(KeyReference reference);
    static const std::vector<const KeyReference*>& all();  // sorted by name
    static const KeyReference* find(const std::string& name);

    const KeyDescription& key(const std::string& path) const;  // a programming error when not described

    // Typed look-ups by the description: the default when absent, its range checked. `d` holds the key; `path`
    // names it from the top of the file ("kernel/hdx" in d = the kernel sub-dictionary).
    template <class T>
    T get(const Dictionary& d, const std::string& key) const;
    // The same, with a narrower range than the description's (the meaning says when it applies).
    template <class T>
    T get(const Dictionary& d, const std::string& key, const Range& range) const;
    // With a default computed from other settings (the description's meaning states it; its fallback is empty and
    // the key optional).
    template <class T>
    T getOr(const Dictionary& d, const std::string& key, const T& fallback, const Range& range) const;
    // Required here even though the description gives a default for other settings (the meaning says when).
    template <class T>
    T require(const Dictionary& d, const std::string& key, const Range& range) const;
    std::string choice(const Dictionary& d, const std::string& key) const;  // one of the described choices
    template <class E>
    E choiceIndex(const Dictionary& d, const std::string& key) const {  // an enum in the order of the choices
        const KeyDescription& k = this->key(key);
        const std::string v = choice(d, key);
        for (std::size_t i = 0; i < k.choices.size(); ++i)
            if (k.choices[i] == v) return static_cast<E>(i);
        return static_cast<E>(0);
    }
    double getDimensioned(const Dictionary& d, const std::string& key, const DimensionSet& dims) const;
    const Dictionary& subDict(const Dictionary& d, const std::string& key) const;
    const Dictionary* subDictPtr(const Dictionary& d, const std::string& key) const;  // nullptr when absent
    void markUsed(const Dictionary& d, const std::string& key) const;  // an informational or sub-dictionary key

    // The annotated dictionary (OpenFOAM syntax, a comment per key; `withOptional`: the optional sub-dictionaries
    // written out, not commented, for the test) and a Markdown table of the keys.
    std::string annotated(bool withOptional = false) const;
    std::string markdown() const;

private:
    std::string shownType(const std::string& prefix, bool withOptional) const;
    void writeKeys(std::ostream& os, const std::string& prefix, const std::string& indent, bool withOptional) const;
};

// The references an application reads, for -doc.
std::vector<const KeyReference*> keyReferencesOf(const std::string& application);

}  // namespace op
