// Random and mutated dictionaries: parsing, look-ups, writing and editing may fail only with
// op::InputError, never with another exception or a crash (run it under the sanitizer build too).
#include <catch2/catch.hpp>
#include <functional>
#include <random>

#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/DictionaryEditor.hpp"

using op::Dictionary;

namespace {

const std::string sample = R"D(/*--------------------------------*- C++ -*----------------------------------*\
\*---------------------------------------------------------------------------*/
FoamFile { version 2.0; format ascii; class dictionary; object sample; }
// comment
application deltaSphFluid;
endTime     2.5;  n 3; flag on;
dims        [0 1 -1 0 0 0 0] 1.5;
v           (1 2 3);
t           (1 0 0 0 1 0 0 0 1);
l           4{0.5};
ls          3(1 2 3);
words       (p U "rho.fluid");
vl          ((0 0 0) (1 1 1));
".*Wall"    { type wall; }
div(phi,U)  Gauss linear;
sub
{
    a       $endTime;
    b       $../v;
    c       #calc "$n * 2 + sqrt(4) - $!endTime / 2";
    inner   { x $../a; "y|z" 1; }
}
copy { $sub; a 4; }
other $sub;
#remove (flag "nothing.*")
#inputMode merge
name x; $name { k 1; }
str "a \"quoted\" string";
verb #calc #{ 1 + 2 #};
;;
// ************************************************************************* //
)D";

// Look-ups on every key, recursively: all kinds, or (with rng) three kinds picked at random to keep
// the test fast. Returns how many succeeded.
int exercise(const Dictionary& d, std::mt19937* rng = nullptr, int depth = 0) {
    int ok = 0;
    auto attempt = [&](auto&& f) {
        try {
            f();
            ++ok;
        } catch (const op::InputError&) {
        }
    };
    const std::vector<std::function<void(const std::string&)>> lookups = {
        [&](const std::string& k) { d.get<double>(k); },
        [&](const std::string& k) { d.get<int>(k); },
        [&](const std::string& k) { d.get<std::size_t>(k, op::atLeast(1)); },
        [&](const std::string& k) { d.get<bool>(k); },
        [&](const std::string& k) { d.get<std::string>(k); },
        [&](const std::string& k) { d.get<op::Vec3>(k); },
        [&](const std::string& k) { d.get<op::Vec2>(k); },
        [&](const std::string& k) { d.get<Eigen::Matrix3d>(k); },
        [&](const std::string& k) { d.get<std::vector<double>>(k); },
        [&](const std::string& k) { d.get<std::vector<int>>(k); },
        [&](const std::string& k) { d.get<std::vector<std::string>>(k); },
        [&](const std::string& k) { d.get<std::vector<op::Vec3>>(k); },
        [&](const std::string& k) { d.getDimensioned(k, op::dimVelocity); },
        [&](const std::string& k) {
            d.getChoice(k, {"deltaSphFluid", "x"});
        },
    };
    for (const std::string& k : d.keys()) {
        if (rng) {
            for (int n = 0; n < 3; ++n)
                attempt([&] { lookups[std::uniform_int_distribution<std::size_t>(0, lookups.size() - 1)(*rng)](k); });
        } else {
            for (const auto& f : lookups) attempt([&] { f(k); });
        }
        if (depth < 8 && d.isDict(k)) attempt([&] { ok += exercise(d.subDict(k), rng, depth + 1); });
    }
    attempt([&] { d.checkUnused(); });
    return ok;
}

std::string mutate(const std::string& base, std::mt19937& rng) {
    static const std::string alphabet = "{}();[]\"$#/*\\\n \t0123456789.-eE+abcxyz!|";
    std::string s = base;
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n ? n - 1 : 0)(rng); };
    int edits = 1 + static_cast<int>(pick(4));
    for (int e = 0; e < edits && !s.empty(); ++e) {
        std::size_t at = pick(s.size());
        std::size_t len = 1 + pick(std::min<std::size_t>(40, s.size() - at));
        switch (pick(5)) {
            case 0:
                s[at] = alphabet[pick(alphabet.size())];
                break;
            case 1:
                s[at] = static_cast<char>(pick(256));
                break;
            case 2:
                s.erase(at, len);
                break;
            case 3:
                s.insert(at, s.substr(at, len));
                break;
            default:
                s.insert(at, 1, alphabet[pick(alphabet.size())]);
                break;
        }
    }
    return s;
}

std::string randomText(std::mt19937& rng) {
    static const std::vector<std::string> pieces = {
        "a",   "b",     "sub",        "{",         "}",        "(",     ")",      "[",  "]",
        ";",   " ",     "\n",         "1",         "-2.5",     "\"s\"", "\".*\"", "$a", "$../b",
        "$!a", "#calc", "\"$a * 2\"", "#remove",   "#include", "//c\n", "/*c*/",  "3{", "0 1 -1 0 0 0 0",
        "on",  "$sub;", "FoamFile",   "#inputMode"};
    std::string s;
    int n = std::uniform_int_distribution<int>(1, 60)(rng);
    for (int k = 0; k < n; ++k) s += pieces[std::uniform_int_distribution<std::size_t>(0, pieces.size() - 1)(rng)];
    return s;
}

}  // namespace

TEST_CASE("the fuzz sample itself is valid", "[dictionary]") {
    Dictionary d = Dictionary::fromString(sample, "fuzz");
    CHECK(d.subDict("sub").get<double>("c") == Approx(3 * 2 + 2 - 2.5 / 2));
    CHECK(d.subDict("copy").get<int>("a") == 4);
    CHECK(d.subDict("other").subDict("inner").get<double>("x") == 2.5);
    CHECK(d.subDict("x").get<int>("k") == 1);
    CHECK_FALSE(d.found("flag"));
    CHECK(d.get<int>("verb") == 3);
    CHECK(exercise(d) > 20);
}

TEST_CASE("random and mutated dictionaries only ever raise InputError", "[dictionary]") {
    std::mt19937 rng(20261213);
    int parsed = 0, rejected = 0;
    for (int iter = 0; iter < 3000; ++iter) {
        const std::string text = (iter % 4 == 3) ? randomText(rng) : mutate(sample, rng);
        INFO("iteration " << iter << ", text:\n" << text);
        try {
            Dictionary d = Dictionary::fromString(text, "fuzz");
            ++parsed;
            exercise(d, &rng);
            Dictionary again = Dictionary::fromString(d.toString(), "fuzz-rewritten");
            CHECK(again.keys() == d.keys());
        } catch (const op::InputError&) {
            ++rejected;
        } catch (const std::exception& e) {
            FAIL("not an InputError: " << e.what());
        }
        try {
            std::string edited = op::setEntryInText(text, "sub/inner/x", "(1 2)");
            op::removeEntryFromText(edited, "sub/inner/x");
        } catch (const op::InputError&) {
        } catch (const std::exception& e) {
            FAIL("not an InputError from the editor: " << e.what());
        }
    }
    // Both outcomes must be common, or the mutations are not testing anything.
    CHECK(parsed > 300);
    CHECK(rejected > 300);
}
