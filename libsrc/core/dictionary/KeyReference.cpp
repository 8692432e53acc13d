#include "core/dictionary/KeyReference.hpp"

#include "core/dictionary/DictionaryImpl.hpp"

#include <algorithm>
#include <list>
#include <sstream>
#include <stdexcept>

namespace op {

namespace {

struct Registry {
    std::list<KeyReference> references;  // a list: add() hands out references that must stay valid
    std::vector<const KeyReference*> sorted;
};

Registry& registry() {
    static Registry instance;
    return instance;
}

bool required(const KeyDescription& k) {
    return k.fallback.empty() && k.aliasOf.empty() && !k.optional && k.alternativeTo.empty();
}

std::string leaf(const std::string& path) {
    return path.substr(path.rfind('/') + 1);
}

// The fallback text read as a T, by the same parser a case's dictionary goes through.
template <class T>
T parsed(const KeyReference& ref, const KeyDescription& k) {
    const Dictionary d = Dictionary::fromString("value " + k.fallback + ";", "the key reference " + ref.name);
    return d.get<T>("value");
}

std::string comment(const KeyDescription& k) {
    std::string c;
    if (!k.units.empty() && k.units != "-") c += "[" + k.units + "] ";
    if (required(k)) c += "required: ";
    c += k.meaning;
    if (!k.choices.empty()) {
        std::string list;
        for (const std::string& choice : k.choices) list += (list.empty() ? "" : " | ") + choice;
        c += " (" + list + ")";
    }
    if (k.range) c += " (" + k.range->describe() + ")";
    if (k.optional) c += " (optional)";
    if (!k.alternativeTo.empty()) c += " (instead of " + k.alternativeTo + ")";
    if (!k.onlyWith.empty()) {  // space-separated types, or key=value conditions on another sibling
        std::string with = k.onlyWith;
        std::replace(with.begin(), with.end(), '=', ' ');
        c += std::string(" (read with ") + (k.onlyWith.find('=') == std::string::npos ? "type " : "") + with + ")";
    }
    return c;
}

// Does a key read only with `onlyWith` apply where the sibling `type` is shown as `type` and the other siblings at
// their shown values (`valueOf`)? Each word of onlyWith is a type, or a condition key=value on a sibling (a key
// read only when, say, `pretension yes`).
bool applies(const std::string& onlyWith, const std::string& type,
             const std::function<std::string(const std::string&)>& valueOf) {
    if (onlyWith.empty()) return true;
    std::istringstream words(onlyWith);
    for (std::string w; words >> w;) {
        const std::size_t eq = w.find('=');
        if (eq == std::string::npos ? w == type : valueOf(w.substr(0, eq)) == w.substr(eq + 1)) return true;
    }
    return false;
}

// `text` split into lines of at most `width` characters at spaces.
std::vector<std::string> wrapped(const std::string& text, std::size_t width) {
    std::vector<std::string> lines{""};
    std::istringstream words(text);
    for (std::string w; words >> w;) {
        if (!lines.back().empty() && lines.back().size() + 1 + w.size() > width) lines.emplace_back();
        lines.back() += (lines.back().empty() ? "" : " ") + w;
    }
    return lines;
}

std::string padded(const std::string& s, std::size_t width) {
    return s.size() < width ? s + std::string(width - s.size(), ' ') : s + " ";
}

}  // namespace

const KeyReference& KeyReference::add(KeyReference reference) {
    Registry& r = registry();
    for (const KeyReference* other : r.sorted)
        if (other->name == reference.name) throw std::logic_error("key reference '" + reference.name + "' added twice");
    r.references.push_back(std::move(reference));
    r.sorted.push_back(&r.references.back());
    std::sort(r.sorted.begin(), r.sorted.end(), [](auto* a, auto* b) { return a->name < b->name; });
    return r.references.back();
}

const std::vector<const KeyReference*>& KeyReference::all() {
    return registry().sorted;
}

const KeyReference* KeyReference::find(const std::string& name) {
    for (const KeyReference* r : all())
        if (r->name == name) return r;
    return nullptr;
}

const KeyDescription& KeyReference::key(const std::string& key) const {
    for (const KeyDescription& k : keys)
        if (k.name == key) return k;
    throw std::logic_error("key '" + key + "' is read but not described in the key reference " + name);
}

template <class T>
T KeyReference::get(const Dictionary& d, const std::string& key) const {
    return get<T>(d, key, this->key(key).range.value_or(Range{}));  // Range{}: any value
}

template <class T>
T KeyReference::get(const Dictionary& d, const std::string& key, const Range& range) const {
    const KeyDescription& k = this->key(key);
    return required(k) ? d.get<T>(leaf(key), range) : d.getOrDefault<T>(leaf(key), parsed<T>(*this, k), range);
}

template <class T>
T KeyReference::getOr(const Dictionary& d, const std::string& key, const T& fallback, const Range& range) const {
    (void)this->key(key);
    return d.getOrDefault<T>(leaf(key), fallback, range);
}

template <class T>
T KeyReference::require(const Dictionary& d, const std::string& key, const Range& range) const {
    (void)this->key(key);
    return d.get<T>(leaf(key), range);
}

std::string KeyReference::choice(const Dictionary& d, const std::string& key) const {
    const KeyDescription& k = this->key(key);
    return required(k) ? d.getChoice(leaf(key), k.choices) : d.getChoice(leaf(key), k.choices, k.fallback);
}

double KeyReference::getDimensioned(const Dictionary& d, const std::string& key, const DimensionSet& dims) const {
    const KeyDescription& k = this->key(key);
    const double v = required(k) ? d.getDimensioned(leaf(key), dims)
                                 : d.getDimensionedOrDefault(leaf(key), dims, parsed<double>(*this, k));
    if (k.range && !k.range->contains(v))
        d.failAt(leaf(key), "the value " + formatNumber(v) + " is out of range: it must be " + k.range->describe());
    return v;
}

const Dictionary& KeyReference::subDict(const Dictionary& d, const std::string& key) const {
    (void)this->key(key);
    return d.subDict(leaf(key));
}

const Dictionary* KeyReference::subDictPtr(const Dictionary& d, const std::string& key) const {
    (void)this->key(key);
    return d.subDictPtr(leaf(key));
}

void KeyReference::markUsed(const Dictionary& d, const std::string& key) const {
    (void)this->key(key);
    d.markUsed(leaf(key));
}

std::string KeyReference::annotated(bool withOptional) const {
    std::ostringstream os;
    const std::string location = file.substr(0, file.find('/'));
    const std::string object = file.substr(file.rfind('/') + 1);
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "  OceanParticles | particle and vortex methods for offshore structures\n"
          "\\*---------------------------------------------------------------------------*/\n"
          "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n    location    \""
       << location << "\";\n    object      " << object
       << ";\n}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n";
    for (const std::string& line :
         wrapped(summary + ". Every key of " + file +
                     " with its default, generated from the descriptions beside the code that reads them (-doc " +
                     name + "). Copy into a case and delete what you do not change.",
                 115))
        os << "// " << line << "\n";
    os << "\n";
    writeKeys(os, "", "", withOptional);
    os << "\n// ************************************************************************* //\n";
    return os.str();
}

// The `type` the annotated file shows in the dictionary `prefix` ("" where it has none): its default or example, or
// with the optional parts shown, the first other type that some of its keys are read with (onlyWith), so that the
// test reads those keys too.
std::string KeyReference::shownType(const std::string& prefix, bool withOptional) const {
    std::string type;
    for (const KeyDescription& k : keys)
        if (k.name == prefix + "type") type = k.fallback.empty() ? k.example : k.fallback;
    if (type.empty() || !withOptional) return type;
    for (const KeyDescription& k : keys) {
        if (k.onlyWith.empty() || k.name.compare(0, prefix.size(), prefix) != 0 ||
            k.name.find('/', prefix.size()) != std::string::npos)
            continue;
        if (k.onlyWith.find('=') != std::string::npos) continue;  // a condition on another key, not a type
        const std::string first = k.onlyWith.substr(0, k.onlyWith.find(' '));
        if ((" " + k.onlyWith + " ").find(" " + type + " ") == std::string::npos) return first;
    }
    return type;
}

// The keys directly under `prefix` ("" or "kernel/"), sub-dictionaries with their keys inside their braces.
void KeyReference::writeKeys(std::ostream& os, const std::string& prefix, const std::string& indent,
                             bool withOptional) const {
    const std::string type = shownType(prefix, withOptional);
    for (const KeyDescription& k : keys) {
        if (k.name.size() <= prefix.size() || k.name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string name = k.name.substr(prefix.size());
        if (name.find('/') != std::string::npos) continue;
        if (!k.aliasOf.empty()) {
            os << indent << "// " << name << ": " << k.meaning << " (instead of " << k.aliasOf << ")\n";
            continue;
        }
        const bool here = applies(k.onlyWith, type, [&](const std::string& sibling) {
            for (const KeyDescription& s : keys)
                if (s.name == prefix + sibling) return s.fallback.empty() ? s.example : s.fallback;
            return std::string();
        });
        const bool commented = !k.alternativeTo.empty() || (k.optional && !withOptional) || !here;
        const std::string lead = indent + (commented ? "// " : "");
        const bool dictionary = k.type == "dictionary";  // its braces on the lines below, as OpenFOAM writes them
        const std::string value = name == "type" && !type.empty() ? type : k.fallback.empty() ? k.example : k.fallback;
        const std::string shown = name.front() == '<' ? k.example : name;  // a name the user chooses
        const std::string entry = lead + (dictionary ? shown : padded(shown, 16) + value + ";");
        const std::size_t column = std::max<std::size_t>(36, entry.size() + 1);
        const std::vector<std::string> lines = wrapped(comment(k), 118 - column - 3);
        os << padded(entry, column) << "// " << lines[0] << "\n";
        for (std::size_t i = 1; i < lines.size(); ++i) os << std::string(column, ' ') << "//   " << lines[i] << "\n";
        if (!dictionary) continue;
        std::ostringstream inner;
        writeKeys(inner, k.name + "/", "    ", withOptional);
        os << lead << "{\n";
        std::istringstream lines2(inner.str());
        for (std::string line; std::getline(lines2, line);) os << lead << line << "\n";
        os << lead << "}\n";
    }
}

std::string KeyReference::markdown() const {
    std::ostringstream os;
    os << "## " << name << "\n\n`" << file << "`: " << summary
       << ".\n\n| key | type | default | valid | units | meaning |\n| --- | --- | --- | --- | --- | --- |\n";
    for (const KeyDescription& k : keys) {
        std::string valid;
        for (const std::string& choice : k.choices) valid += (valid.empty() ? "" : " \\| ") + choice;
        if (k.range) valid += k.range->describe();
        const std::string fallback = !k.aliasOf.empty() || !k.alternativeTo.empty() ? ""
                                     : k.optional                                   ? "absent"
                                     : required(k)                                  ? "required"
                                                                                    : "`" + k.fallback + "`";
        os << "| `" << k.name << "` | " << k.type << " | " << fallback << " | " << valid << " | " << k.units << " | "
           << (k.aliasOf.empty() ? "" : "alias of `" + k.aliasOf + "`: ")
           << (k.alternativeTo.empty() ? "" : "instead of `" + k.alternativeTo + "`: ") << k.meaning << " |\n";
    }
    return os.str();
}

std::vector<const KeyReference*> keyReferencesOf(const std::string& application) {
    std::vector<const KeyReference*> result;
    for (const KeyReference* r : KeyReference::all())
        if (std::find(r->usedBy.begin(), r->usedBy.end(), application) != r->usedBy.end()) result.push_back(r);
    return result;
}

#define OP_KEY_REFERENCE_INSTANTIATE(T)                                                             \
    template T KeyReference::get<T>(const Dictionary&, const std::string&) const;                   \
    template T KeyReference::get<T>(const Dictionary&, const std::string&, const Range&) const;     \
    template T KeyReference::require<T>(const Dictionary&, const std::string&, const Range&) const; \
    template T KeyReference::getOr<T>(const Dictionary&, const std::string&, const T&, const Range&) const;

OP_KEY_REFERENCE_INSTANTIATE(double)
OP_KEY_REFERENCE_INSTANTIATE(int)
OP_KEY_REFERENCE_INSTANTIATE(long)
OP_KEY_REFERENCE_INSTANTIATE(bool)
OP_KEY_REFERENCE_INSTANTIATE(std::string)
OP_KEY_REFERENCE_INSTANTIATE(Vec2)
OP_KEY_REFERENCE_INSTANTIATE(Vec3)
OP_KEY_REFERENCE_INSTANTIATE(std::vector<double>)
OP_KEY_REFERENCE_INSTANTIATE(std::vector<int>)
OP_KEY_REFERENCE_INSTANTIATE(std::vector<std::string>)
OP_KEY_REFERENCE_INSTANTIATE(std::vector<Vec2>)
OP_KEY_REFERENCE_INSTANTIATE(std::vector<Vec3>)

}  // namespace op
