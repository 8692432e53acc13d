// Typed look-ups: the raw tokens of an entry are converted when a type is asked for, so that an
// error names the key, its file and line, what was expected and what was found.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/dictionary/DictionaryParser.hpp"

namespace op {

namespace {

constexpr std::size_t maxListSize = 100'000'000;

template <class T>
struct IsStdVector : std::false_type {};
template <class T>
struct IsStdVector<std::vector<T>> : std::true_type {};

// Walks the tokens of one entry.
class Reader {
public:
    Reader(const Dictionary& dict, const Entry& entry)
        : entry_(entry), keyPath_(joinKeyPath(dict.keyPath(), entry.keyword())), t_(entry.tokens()) {}

    const Token* peek(std::size_t k = 0) const { return i_ + k < t_.size() ? &t_[i_ + k] : nullptr; }
    bool atEnd() const { return i_ >= t_.size(); }

    std::string found() const {
        if (entry_.isDict()) return "a sub-dictionary { ... }";
        if (t_.empty()) return "an empty value";
        if (t_.size() == 1) return t_[0].describe();
        std::string s = joinTokens(t_);
        if (s.size() > 60) s = s.substr(0, 57) + "...";
        return "'" + s + "'";
    }

    [[noreturn]] void fail(const std::string& expected, const Token* bad = nullptr) const {
        std::string msg = "expected " + expected + ", found " + found();
        if (bad && t_.size() > 1)
            msg += " (" + bad->describe() +
                   (bad->pos.line != entry_.pos().line ? " on line " + std::to_string(bad->pos.line) : "") + ")";
        throwAt(entry_.pos(), keyPath_, msg);
    }
    [[noreturn]] void failMessage(const std::string& message) const { throwAt(entry_.pos(), keyPath_, message); }

    void expectEnd(const std::string& expected) const {
        if (entry_.isDict()) fail(expected);
        if (!atEnd()) fail(expected, peek());
    }

    // `[0 1 -1 0 0 0 0]`, optionally preceded by a name as in `nu nu [0 2 -1 0 0 0 0] 1e-6;`.
    std::optional<DimensionSet> dimensions(const std::string& expected) {
        if (entry_.isDict()) fail(expected);
        if (peek() && peek()->isWord() && peek(1) && peek(1)->isPunct('[')) ++i_;
        if (!peek() || !peek()->isPunct('[')) return std::nullopt;
        ++i_;
        std::vector<double> x;
        while (peek() && peek()->isNumber()) x.push_back(t_[i_++].number);
        if (!peek() || !peek()->isPunct(']')) fail(expected + " (dimensions are written [0 1 -1 0 0 0 0])", peek());
        ++i_;
        if (x.size() != 5 && x.size() != 7)
            failMessage("a dimension set needs 5 or 7 exponents [kg m s K mol A cd], found " +
                        std::to_string(x.size()));
        return DimensionSet::fromExponents(x);
    }

    double number(const std::string& expected) {
        const Token* t = peek();
        if (!t || !t->isNumber()) fail(expected, t);
        ++i_;
        return t->number;
    }

    template <class I>
    I integer(const std::string& expected) {
        const Token* t = peek();
        if (!t || !t->isNumber()) fail(expected, t);
        ++i_;
        if (t->isInteger) {
            using Limits = std::numeric_limits<I>;
            bool fits = std::is_signed_v<I> ? (t->integer >= static_cast<std::int64_t>(Limits::min()) &&
                                               t->integer <= static_cast<std::int64_t>(Limits::max()))
                                            : (t->integer >= 0 && static_cast<std::uint64_t>(t->integer) <=
                                                                      static_cast<std::uint64_t>(Limits::max()));
            if (!fits) fail(expected + " that fits in range", t);
            return static_cast<I>(t->integer);
        }
        // 1e3 or 2.0 are integral values too.
        double v = t->number;
        if (std::floor(v) != v || std::abs(v) > 9.0e15) fail(expected + " (a whole number)", t);
        if (!std::is_signed_v<I> && v < 0) fail(expected, t);
        if (v < static_cast<double>(std::numeric_limits<I>::min()) ||
            v > static_cast<double>(std::numeric_limits<I>::max()))
            fail(expected + " that fits in range", t);
        return static_cast<I>(v);
    }

    std::string word(const std::string& expected) {
        const Token* t = peek();
        if (!t || !(t->isWord() || t->isString())) fail(expected, t);
        ++i_;
        return t->text;
    }

    // "List<scalar> 3(1 2 3)" as written in field files.
    void skipListType() {
        if (peek() && peek()->isWord() && peek()->text.rfind("List<", 0) == 0) ++i_;
    }

    void punct(char c, const std::string& expected) {
        if (!peek() || !peek()->isPunct(c)) fail(expected, peek());
        ++i_;
    }

    template <int N>
    Eigen::Matrix<double, N, 1> vector(const std::string& expected) {
        punct('(', expected);
        Eigen::Matrix<double, N, 1> v;
        for (int k = 0; k < N; ++k) v[k] = number(expected);
        punct(')', expected);
        return v;
    }

    // ( a b c ), N ( a b c ), N { a }, ()
    template <class T, class ReadOne>
    std::vector<T> list(const std::string& expected, ReadOne readOne) {
        std::vector<T> out;
        const Token* t = peek();
        std::optional<std::int64_t> size;
        if (t && t->isNumber() && t->isInteger && peek(1) && (peek(1)->isPunct('(') || peek(1)->isPunct('{'))) {
            if (t->integer < 0) fail(expected + " (a list size cannot be negative)", t);
            if (static_cast<std::uint64_t>(t->integer) > maxListSize) failMessage("the list size is too large");
            size = t->integer;
            ++i_;
            if (peek()->isPunct('{')) {
                ++i_;
                T one = readOne();
                punct('}', expected);
                out.assign(static_cast<std::size_t>(*size), one);
                return out;
            }
        }
        punct('(', expected);
        while (peek() && !peek()->isPunct(')')) out.push_back(readOne());
        punct(')', expected);
        if (size && static_cast<std::size_t>(*size) != out.size())
            failMessage("the list declares " + std::to_string(*size) + " items but holds " +
                        std::to_string(out.size()));
        return out;
    }

private:
    const Entry& entry_;
    std::string keyPath_;
    const std::vector<Token>& t_;
    std::size_t i_ = 0;
};

template <class T>
T convert(Reader& r) {
    if constexpr (std::is_same_v<T, bool>) {
        const std::string expected = "a switch (on/off, yes/no, true/false or y/n)";
        const Token* t = r.peek();
        std::string w = r.word(expected);
        r.expectEnd(expected);
        if (w == "on" || w == "yes" || w == "true" || w == "y") return true;
        if (w == "off" || w == "no" || w == "false" || w == "n") return false;
        r.fail(expected, t);
    } else if constexpr (std::is_integral_v<T>) {
        const std::string expected = std::is_signed_v<T> ? "an integer" : "a non-negative integer";
        r.dimensions(expected);
        T v = r.integer<T>(expected);
        r.expectEnd(expected);
        return v;
    } else if constexpr (std::is_floating_point_v<T>) {
        r.dimensions("a number");
        double v = r.number("a number");
        r.expectEnd("a number");
        return static_cast<T>(v);
    } else if constexpr (std::is_same_v<T, std::string>) {
        const std::string expected = "a word or a quoted string";
        std::string w = r.word(expected);
        r.expectEnd(expected);
        return w;
    } else if constexpr (std::is_same_v<T, Vec2> || std::is_same_v<T, Vec3>) {
        const std::string expected = T::RowsAtCompileTime == 2 ? "a vector (x y)" : "a vector (x y z)";
        r.dimensions(expected);
        T v = r.vector<T::RowsAtCompileTime>(expected);
        r.expectEnd(expected);
        return v;
    } else if constexpr (std::is_same_v<T, Eigen::Matrix3d>) {
        const std::string expected = "a tensor of 9 numbers (xx xy xz yx yy yz zx zy zz)";
        r.dimensions(expected);
        Eigen::Matrix<double, 9, 1> v = r.vector<9>(expected);
        r.expectEnd(expected);
        Eigen::Matrix3d m;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m(i, j) = v[3 * i + j];
        return m;
    } else if constexpr (IsStdVector<T>::value) {
        using V = typename T::value_type;
        r.skipListType();
        std::string expected;
        T out;
        if constexpr (std::is_same_v<V, double>) {
            expected = "a list of numbers";
            out = r.list<V>(expected, [&] { return r.number(expected); });
        } else if constexpr (std::is_same_v<V, int>) {
            expected = "a list of integers";
            out = r.list<V>(expected, [&] { return r.integer<int>(expected); });
        } else if constexpr (std::is_same_v<V, std::string>) {
            expected = "a list of words";
            out = r.list<V>(expected, [&] { return r.word(expected); });
        } else {
            expected = V::RowsAtCompileTime == 2 ? "a list of vectors (x y)" : "a list of vectors (x y z)";
            out = r.list<V>(expected, [&] { return r.vector<V::RowsAtCompileTime>(expected); });
        }
        r.expectEnd(expected);
        return out;
    }
}

template <class T>
void checkRange(const T& v, const Range& range, Reader& r) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
        if (!range.contains(static_cast<double>(v)))
            r.failMessage("the value " + formatNumber(static_cast<double>(v)) + " is out of range: it must be " +
                          range.describe());
    } else if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<int>>) {
        for (auto x : v)
            if (!range.contains(static_cast<double>(x)))
                r.failMessage("the item " + formatNumber(static_cast<double>(x)) +
                              " is out of range: every item must be " + range.describe());
    } else {
        (void)v, (void)range, (void)r;
    }
}

}  // namespace

template <class T>
T Dictionary::get(const std::string& key) const {
    Reader r(*this, lookup(key));
    return convert<T>(r);
}

template <class T>
T Dictionary::get(const std::string& key, const Range& range) const {
    Reader r(*this, lookup(key));
    T v = convert<T>(r);
    checkRange(v, range, r);
    return v;
}

template <class T>
T Dictionary::getOrDefault(const std::string& key, const T& fallback) const {
    const Entry* e = lookupIfPresent(key);
    if (!e) return fallback;
    Reader r(*this, *e);
    return convert<T>(r);
}

template <class T>
T Dictionary::getOrDefault(const std::string& key, const T& fallback, const Range& range) const {
    const Entry* e = lookupIfPresent(key);
    if (!e) return fallback;
    Reader r(*this, *e);
    T v = convert<T>(r);
    checkRange(v, range, r);
    return v;
}

double Dictionary::getDimensioned(const std::string& key, const DimensionSet& dims) const {
    const Entry& e = lookup(key);
    Reader r(*this, e);
    const std::string expected = "a number with dimensions " + dims.toString() + " (" + dims.units() + ")";
    std::optional<DimensionSet> given = r.dimensions(expected);
    double v = r.number(expected);
    r.expectEnd(expected);
    if (given && *given != dims)
        r.failMessage("the dimensions " + given->toString() + " (" + given->units() + ") do not match the expected " +
                      dims.toString() + " (" + dims.units() + ")");
    return v;
}

double Dictionary::getDimensionedOrDefault(const std::string& key, const DimensionSet& dims, double fallback) const {
    if (!findEntry(key)) {
        impl_->requested.insert(key);
        return fallback;
    }
    return getDimensioned(key, dims);
}

std::string Dictionary::getChoice(const std::string& key, const std::vector<std::string>& choices) const {
    const Entry& e = lookup(key);
    Reader r(*this, e);
    std::string w = convert<std::string>(r);
    if (std::find(choices.begin(), choices.end(), w) != choices.end()) return w;
    std::string near = nearestMatch(w, choices);
    r.failMessage("'" + w + "' is not a valid choice; valid choices are " + listForMessage(choices, true) +
                  (near.empty() ? "" : "; did you mean '" + near + "'?"));
}

std::string Dictionary::getChoice(const std::string& key, const std::vector<std::string>& choices,
                                  const std::string& fallback) const {
    if (!findEntry(key)) {
        impl_->requested.insert(key);
        return fallback;
    }
    return getChoice(key, choices);
}

const Dictionary& Dictionary::subDict(const std::string& key) const {
    const Entry& e = lookup(key);
    if (!e.isDict()) Reader(*this, e).fail("a sub-dictionary { ... }");
    return e.dict();
}

const Dictionary* Dictionary::subDictPtr(const std::string& key) const {
    const Entry* e = lookupIfPresent(key);
    if (!e) return nullptr;
    if (!e->isDict()) Reader(*this, *e).fail("a sub-dictionary { ... }");
    return &e->dict();
}

#define OP_DICTIONARY_INSTANTIATE(T)                                            \
    template T Dictionary::get<T>(const std::string&) const;                    \
    template T Dictionary::get<T>(const std::string&, const Range&) const;      \
    template T Dictionary::getOrDefault<T>(const std::string&, const T&) const; \
    template T Dictionary::getOrDefault<T>(const std::string&, const T&, const Range&) const;

OP_DICTIONARY_INSTANTIATE(double)
OP_DICTIONARY_INSTANTIATE(float)
OP_DICTIONARY_INSTANTIATE(int)
OP_DICTIONARY_INSTANTIATE(long)
OP_DICTIONARY_INSTANTIATE(long long)
OP_DICTIONARY_INSTANTIATE(unsigned long)
OP_DICTIONARY_INSTANTIATE(unsigned long long)
OP_DICTIONARY_INSTANTIATE(bool)
OP_DICTIONARY_INSTANTIATE(std::string)
OP_DICTIONARY_INSTANTIATE(Vec2)
OP_DICTIONARY_INSTANTIATE(Vec3)
OP_DICTIONARY_INSTANTIATE(Eigen::Matrix3d)
OP_DICTIONARY_INSTANTIATE(std::vector<double>)
OP_DICTIONARY_INSTANTIATE(std::vector<int>)
OP_DICTIONARY_INSTANTIATE(std::vector<std::string>)
OP_DICTIONARY_INSTANTIATE(std::vector<Vec2>)
OP_DICTIONARY_INSTANTIATE(std::vector<Vec3>)
#undef OP_DICTIONARY_INSTANTIATE

}  // namespace op
