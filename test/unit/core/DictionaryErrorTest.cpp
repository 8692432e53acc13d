// Bad input: every message must name the file, the line and the key (or enclosing dictionary).
#include <unistd.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>

#include "core/dictionary/Dictionary.hpp"

using op::Dictionary;

namespace {
const std::string dataDir = std::string(OP_TEST_DATA_DIR) + "/dictionary";

// Parses text as file "case/system/testDict", runs the look-ups, and returns the InputError message.
std::string errorOf(const std::string& text, const std::function<void(const Dictionary&)>& lookups = {}) {
    try {
        Dictionary d = Dictionary::fromString(text, "case/system/testDict");
        if (lookups) lookups(d);
    } catch (const op::InputError& e) {
        return e.what();
    }
    return "(no error)";
}

void checkMessage(const std::string& message, int line, const std::string& key, const std::string& what) {
    INFO(message);
    CHECK_THAT(message, Catch::Matchers::Contains("case/system/testDict:" + std::to_string(line) + ":"));
    CHECK_THAT(message, Catch::Matchers::Contains("'" + key + "'"));
    CHECK_THAT(message, Catch::Matchers::Contains(what));
    CHECK_THAT(message, !Catch::Matchers::Contains("op::") && !Catch::Matchers::Contains("Dictionary::"));
}
}  // namespace

TEST_CASE("lexical errors name file, line and key", "[dictionary]") {
    checkMessage(errorOf("a 1;\nb \"abc;\n"), 2, "b", "unterminated string");
    checkMessage(errorOf("a 1;\nb 2; /* never closed\n"), 2, "b", "unterminated comment");
    checkMessage(errorOf("a 1;\nb 2"), 2, "b", "missing ';'");
    checkMessage(errorOf("a 1;\n}\n"), 2, "a", "unexpected '}'");
    checkMessage(errorOf("a 1;\nw div(phi,U;\n"), 2, "w", "unbalanced '('");
    checkMessage(errorOf("a 1;\nq 'single';\n"), 2, "q", "unexpected character");
    checkMessage(errorOf("a 1;\nb 1e999;\n"), 2, "b", "out of range");
    checkMessage(errorOf("a 1;\nb 1e-400;\n"), 2, "b", "smaller than a double holds");  // not read as 0
    checkMessage(errorOf("a 1;\nb -1e-310;\n"), 2, "b", "smaller than a double holds");  // a denormal
    checkMessage(errorOf("a 1;\nb $;\n"), 2, "b", "variable name");
}

TEST_CASE("structural errors name file, line and key", "[dictionary]") {
    checkMessage(errorOf("a (1 2;\nb 3;"), 1, "a", "never closed");
    checkMessage(errorOf("\na (1 2];"), 2, "a", "does not match");
    checkMessage(errorOf("s\n{\n    a 1\n}\n"), 4, "s/a", "missing ';'");
    checkMessage(errorOf("s\n{\n    a 1;\n"), 3, "s/a", "missing '}'");
    checkMessage(errorOf("a 1;\n2 3;\n"), 2, "a", "expected a keyword");
    checkMessage(errorOf("a 1;\n\"(x\" 3;\n"), 2, "(x", "invalid regular expression");
    checkMessage(errorOf("FoamFile\n{\n    format binary;\n}\n"), 3, "FoamFile/format", "ascii");
    checkMessage(errorOf("s { a (1 ( 2); }"), 1, "s/a", "does not match");
}

TEST_CASE("expansion errors name file, line and key", "[dictionary]") {
    checkMessage(errorOf("s\n{\n    a $nope;\n}\n"), 3, "s/a", "unknown variable '$nope'");
    checkMessage(errorOf("alpha 1;\nb $alph;\n"), 2, "b", "did you mean '$alpha'");
    checkMessage(errorOf("x 1;\ns\n{\n    $x;\n}\n"), 4, "s/$x", "is a value");
    checkMessage(errorOf("d { a 1; }\nb ($d 1);\n"), 2, "b", "sub-dictionary");
    checkMessage(errorOf("a 1;\n#inclde \"x\"\n"), 2, "#inclde", "did you mean '#include'");
    checkMessage(errorOf("s\n{\n    #include \"doesNotExist\"\n}\n"), 3, "s/#include", "cannot find the included file");
    checkMessage(errorOf("a 1;\nx #calc \"1 +\";\n"), 2, "x", "#calc");
    checkMessage(errorOf("a 1;\nx #calc \"$a/2\";\n"), 2, "x", "unknown variable '$a/2'");
    checkMessage(errorOf("a 1;\nx #calc \"unknownFn(2)\";\n"), 2, "x", "unknown function");
    checkMessage(errorOf("a 1;\nx #calc \"sqrt(-1)\";\n"), 2, "x", "not a finite number");
    checkMessage(errorOf("a 1;\nx #include \"y\";\n"), 2, "x", "cannot be used inside a value");
    checkMessage(errorOf("a 1;\n#remove\n"), 2, "#remove", "must be followed by a key");
}

TEST_CASE("include loops and missing includes are errors", "[dictionary]") {
    try {
        Dictionary::fromFile(dataDir + "/loop/a");
        FAIL("no error for an include loop");
    } catch (const op::InputError& e) {
        std::string m = e.what();
        INFO(m);
        CHECK_THAT(m, Catch::Matchers::Contains("include loop") && Catch::Matchers::Contains("loop/b:2") &&
                          Catch::Matchers::Contains("key '#include'"));
    }
    CHECK_THROWS_WITH(Dictionary::fromFile(dataDir + "/loop/self"), Catch::Matchers::Contains("include loop"));
    CHECK_THROWS_WITH(Dictionary::fromFile(dataDir + "/loop/missing"),
                      Catch::Matchers::Contains("loop/missing") && Catch::Matchers::Contains("cannot open"));
}

TEST_CASE("includes nested deeper than 32 files are an error", "[dictionary]") {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("opDictionaryDepth" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (int k = 0; k < 40; ++k)
        std::ofstream(dir / ("f" + std::to_string(k))) << "k" << k << " 1;\n#include \"f" << k + 1 << "\"\n";
    std::ofstream(dir / "f40") << "last 1;\n";
    std::ofstream(dir / "f25short") << "#include \"f10\"\n";
    CHECK_THROWS_WITH(Dictionary::fromFile(dir / "f0"), Catch::Matchers::Contains("more than 32") &&
                                                            Catch::Matchers::Contains("f31:2") &&
                                                            Catch::Matchers::Contains("key '#include'"));
    auto d = Dictionary::fromFile(dir / "f25short");  // 30 levels are fine
    CHECK(d.get<int>("last") == 1);
    CHECK(d.found("k39"));
    fs::remove_all(dir);
}

TEST_CASE("look-up errors name file, line, key, expected and found", "[dictionary]") {
    const std::string text = R"D(n 3.5;
functions
{
    probes
    {
        fields 3;
    }
}
v (1 2);
l 3(1 2);
rho [1 -3 0 0 0 0 0] 1000;
bad [1 -3 0] 1000;
w (a (b) c);
t (1 2 3);
c nonsense;
s { }
)D";
    checkMessage(errorOf(text, [](const Dictionary& d) { d.get<int>("n"); }), 1, "n", "expected an integer");
    checkMessage(errorOf(text,
                         [](const Dictionary& d) {
                             d.subDict("functions").subDict("probes").get<std::vector<std::string>>("fields");
                         }),
                 6, "functions/probes/fields", "expected a list of words, found the number 3");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.get<op::Vec3>("v"); }), 9, "v", "(x y z)");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.get<std::vector<double>>("l"); }), 10, "l",
                 "declares 3 items but holds 2");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.getDimensioned("rho", op::dimPressure); }), 11, "rho",
                 "do not match");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.getDimensioned("bad", op::dimDensity); }), 12, "bad",
                 "5 or 7");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.get<std::vector<std::string>>("w"); }), 13, "w",
                 "list of words");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.get<Eigen::Matrix3d>("t"); }), 14, "t", "9 numbers");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.getChoice("c", {"a", "b"}); }), 15, "c", "(a b)");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.get<double>("s"); }), 16, "s", "sub-dictionary");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.subDict("n"); }), 1, "n", "expected a sub-dictionary");
    checkMessage(errorOf(text, [](const Dictionary& d) { d.get<double>("rhoo"); }), 1, "rhoo", "did you mean 'rho'");
    checkMessage(errorOf(text,
                         [](const Dictionary& d) {
                             d.markUsed("n");
                             d.checkUnused();
                         }),
                 2, "functions", "unknown key");
}
