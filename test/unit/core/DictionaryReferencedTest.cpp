// Named values that other entries refer to ($a, #calc "$a") are the user's, not misspelled keys.
#include <catch2/catch.hpp>

#include "core/dictionary/Dictionary.hpp"

TEST_CASE("entries referred to by $variables are not reported as unknown", "[dictionary]") {
    const auto d = op::Dictionary::fromString(
        "a 1.5;\nwidth #calc \"2 * $a\";\nbox { max ($width $a); }\ndefaults { rho 1000; }\nwater { $defaults; }\n",
        "system/test");
    CHECK(d.subDict("box").get<op::Vec2>("max") == op::Vec2(3.0, 1.5));
    CHECK(d.subDict("water").get<double>("rho") == 1000);
    CHECK_NOTHROW(d.checkUnused());
    // A referred-to entry that is also read must still be read correctly; an unread, unreferred one is reported.
    const auto e = op::Dictionary::fromString("a 1;\nb $a;\nc 2;\n", "system/test");
    CHECK(e.get<int>("b") == 1);
    CHECK_THROWS_WITH(e.checkUnused(), Catch::Contains("system/test:3:") && Catch::Contains("'c'"));
}
