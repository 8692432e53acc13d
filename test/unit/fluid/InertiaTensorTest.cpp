// A 3D body's inertia tensor from constant/rigidBodies is refused unless a rigid body can have it.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "fluid/rigid/InertiaTensor.hpp"

namespace {

void check(const std::string& tensor) {
    const op::Dictionary d =
        op::Dictionary::fromString("region box;\ninertia " + tensor + ";\n", "constant/rigidBodies");
    op::requirePhysicalInertia(d, "inertia", d.get<Eigen::Matrix3d>("inertia"));
}

}  // namespace

TEST_CASE("a 3D body's inertia tensor must be one a rigid body can have", "[rigid][fast]") {
    // a 1 x 2 x 3 block of mass 6: diag(13, 10, 5) / 2, and the same turned about z by 30 degrees
    CHECK_NOTHROW(check("(6.5 0 0 0 5 0 0 0 2.5)"));
    const double c = std::cos(std::acos(-1.0) / 6), s = std::sin(std::acos(-1.0) / 6);
    Eigen::Matrix3d R;
    R << c, -s, 0, s, c, 0, 0, 0, 1;
    const Eigen::Matrix3d I = R * Eigen::Vector3d(6.5, 5, 2.5).asDiagonal() * R.transpose();
    std::ostringstream turned;
    turned.precision(17);
    turned << "(" << I(0, 0) << " " << I(0, 1) << " " << I(0, 2) << " " << I(1, 0) << " " << I(1, 1) << " " << I(1, 2)
           << " " << I(2, 0) << " " << I(2, 1) << " " << I(2, 2) << ")";
    CHECK_NOTHROW(check(turned.str()));
    // a thin rod: I1 + I2 = I3 exactly is a body (the limit)
    CHECK_NOTHROW(check("(1 0 0 0 1 0 0 0 2)"));

    CHECK_THROWS_WITH(check("(6.5 1 0 0 5 0 0 0 2.5)"),
                      Catch::Contains("rigidBodies:2") && Catch::Contains("symmetric"));
    CHECK_THROWS_WITH(check("(6.5 0 0 0 -5 0 0 0 2.5)"), Catch::Contains("positive definite"));
    CHECK_THROWS_WITH(check("(1 0 0 0 1 0 0 0 3)"), Catch::Contains("no rigid body has the principal moments"));
    CHECK_THROWS_WITH(check("(0 0 0 0 0 0 0 0 0)"), Catch::Contains("not zero"));
}
