// A run whose stable step collapses stops with a message naming the key, instead of crawling on.
#include <catch2/catch.hpp>

#include "functionObjects/StepCollapseGuard.hpp"

TEST_CASE("a stable step under minDeltaTRatio of the first stops the run, naming the key", "[guard]") {
    op::StepCollapseGuard guard(1e-3);
    guard.check(1e-4, 0.0);
    guard.check(2e-5, 0.1);  // a factor of 5: an impact, not a collapse
    guard.check(1.01e-7, 0.2);
    CHECK_THROWS_WITH(guard.check(0.99e-7, 0.3), Catch::Contains("minDeltaTRatio 0.001") && Catch::Contains("t = 0.3"));
    op::StepCollapseGuard off(0.0);
    off.check(1.0, 0.0);
    CHECK_NOTHROW(off.check(1e-300, 1.0));
}
