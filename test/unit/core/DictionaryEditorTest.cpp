// Text edits for opDictionary -set / -remove: only the entry changes, byte for byte.
#include <catch2/catch.hpp>

#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/DictionaryEditor.hpp"

using op::Dictionary;
using op::removeEntryFromText;
using op::setEntryInText;

namespace {
const std::string controlDict = R"D(/*--------------------------------*- C++ -*----------------------------------*\
  banner
\*---------------------------------------------------------------------------*/
FoamFile
{
    format      ascii;
    class       dictionary;
    object      controlDict;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

application     deltaSphFluid;   // the solver

endTime         1;  /* seconds */

functions
{
    probes
    {
        type        probes;
        fields      (p U);
    }
}

// ************************************************************************* //
)D";
}  // namespace

TEST_CASE("setting an existing value changes only its text", "[dictionary]") {
    std::string out = setEntryInText(controlDict, "endTime", "2.5");
    std::string expected = controlDict;
    expected.replace(expected.find("1;  /* seconds"), 1, "2.5");
    CHECK(out == expected);
    CHECK(Dictionary::fromString(out).get<double>("endTime") == 2.5);

    out = setEntryInText(controlDict, "functions/probes/fields", "(p U rho);");
    expected = controlDict;
    expected.replace(expected.find("(p U)"), 5, "(p U rho)");
    CHECK(out == expected);
    CHECK(setEntryInText(controlDict, "FoamFile/object", "other").find("object      other;") != std::string::npos);
}

TEST_CASE("setting a missing entry adds it at the end of its dictionary", "[dictionary]") {
    std::string out = setEntryInText(controlDict, "functions/probes/writeControl", "timeStep");
    std::string expected = controlDict;
    expected.insert(expected.find("    }\n}"), "        writeControl    timeStep;\n");
    CHECK(out == expected);

    out = setEntryInText(controlDict, "deltaT", "1e-4");
    expected = controlDict;
    expected.insert(expected.find("}\n\n// ****") + 2, "deltaT          1e-4;\n");
    CHECK(out == expected);

    // missing sub-dictionaries are created
    out = setEntryInText(controlDict, "functions/forces/patches", "(wall)");
    Dictionary d = Dictionary::fromString(out);
    CHECK(d.subDict("functions").subDict("forces").get<std::vector<std::string>>("patches") ==
          std::vector<std::string>{"wall"});
    CHECK(out.find("    forces\n    {\n        patches         (wall);\n    }\n}") != std::string::npos);
    CHECK(out.substr(0, out.find("    forces")) == controlDict.substr(0, controlDict.find("}\n\n// ****")));

    // a dictionary written on one line stays on one line
    CHECK(setEntryInText("s { a 1; }\n", "s/b", "2") == "s { a 1; b 2; }\n");
    CHECK(setEntryInText("", "a/b", "1") == "a\n{\n    b               1;\n}\n");
}

TEST_CASE("the last definition of a duplicated key is the one edited", "[dictionary]") {
    std::string text = "a 1;\na 2; // later wins\n";
    CHECK(setEntryInText(text, "a", "3") == "a 1;\na 3; // later wins\n");
    CHECK(setEntryInText("k;\n", "k", "v") == "k v;\n");
    CHECK(setEntryInText("s { x 1; }\n", "s", "none") == "s none;\n");
}

TEST_CASE("removing an entry keeps the rest of the file", "[dictionary]") {
    std::string out = removeEntryFromText(controlDict, "endTime");
    std::string expected = controlDict;
    expected.erase(expected.find("endTime"), std::string("endTime         1;  /* seconds */\n").size());
    CHECK(out == expected);

    out = removeEntryFromText(controlDict, "functions/probes");
    expected = controlDict;
    std::size_t b = expected.find("    probes\n");
    expected.erase(b, expected.find("    }\n", b) + 6 - b);
    CHECK(out == expected);
    CHECK(removeEntryFromText("a 1; b 2; c 3;", "b") == "a 1; c 3;");
    CHECK(removeEntryFromText("a 1;\na 2;\nb 3;\n", "a") == "b 3;\n");
    CHECK_THROWS_WITH(
        removeEntryFromText(controlDict, "functions/nope", "system/controlDict"),
        Catch::Matchers::Contains("system/controlDict") && Catch::Matchers::Contains("key 'functions/nope'"));
}

TEST_CASE("bad values and bad files are rejected by the editor", "[dictionary]") {
    CHECK_THROWS_AS(setEntryInText(controlDict, "endTime", "1; startTime 0"), op::InputError);
    CHECK_THROWS_AS(setEntryInText(controlDict, "endTime", "(1 2"), op::InputError);
    CHECK_THROWS_AS(setEntryInText(controlDict, "endTime", "\"open"), op::InputError);
    CHECK_THROWS_AS(setEntryInText("a 1", "a", "2"), op::InputError);
    CHECK_THROWS_AS(setEntryInText("a 1;", "", "2"), op::InputError);
    CHECK_THROWS_WITH(setEntryInText(controlDict, "endTime", "(1", "system/controlDict"),
                      Catch::Matchers::Contains("system/controlDict:14") && Catch::Matchers::Contains("key 'endTime'"));
    CHECK_NOTHROW(op::checkTextSyntax(controlDict));
    CHECK_THROWS_WITH(op::checkTextSyntax("a { b 1; ", "f"), Catch::Matchers::Contains("f:1"));
}
