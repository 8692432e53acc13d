#pragma once
// Physical dimensions as exponents of the seven SI base units, written [kg m s K mol A cd] as in
// OpenFOAM (5 numbers may be given: the last two are then zero).
#include <array>
#include <string>
#include <vector>

namespace op {

class DimensionSet {
public:
    enum Base { mass, length, time, temperature, moles, current, luminousIntensity, nBase };

    constexpr DimensionSet() = default;
    constexpr DimensionSet(double kg, double m, double s, double K = 0, double mol = 0, double A = 0, double cd = 0)
        : e_{kg, m, s, K, mol, A, cd} {}

    // From 5 or 7 exponents; throws InputError (plain message, no position) for any other count.
    static DimensionSet fromExponents(const std::vector<double>& exponents);
    // From text such as "[0 1 -1 0 0 0 0]"; throws InputError.
    static DimensionSet parse(const std::string& text);

    constexpr double operator[](int i) const { return e_[static_cast<std::size_t>(i)]; }
    bool operator==(const DimensionSet& o) const;
    bool operator!=(const DimensionSet& o) const { return !(*this == o); }
    DimensionSet operator*(const DimensionSet& o) const;
    DimensionSet operator/(const DimensionSet& o) const;
    bool dimensionless() const { return *this == DimensionSet(); }

    std::string toString() const;  // "[0 1 -1 0 0 0 0]"
    std::string units() const;     // "m s^-1", "dimensionless"

private:
    std::array<double, nBase> e_{};
};

DimensionSet pow(const DimensionSet& d, double p);

inline constexpr DimensionSet dimless{0, 0, 0};
inline constexpr DimensionSet dimMass{1, 0, 0};
inline constexpr DimensionSet dimLength{0, 1, 0};
inline constexpr DimensionSet dimTime{0, 0, 1};
inline constexpr DimensionSet dimTemperature{0, 0, 0, 1};
inline constexpr DimensionSet dimMoles{0, 0, 0, 0, 1};
inline constexpr DimensionSet dimCurrent{0, 0, 0, 0, 0, 1};
inline constexpr DimensionSet dimLuminousIntensity{0, 0, 0, 0, 0, 0, 1};
inline constexpr DimensionSet dimArea{0, 2, 0};
inline constexpr DimensionSet dimVolume{0, 3, 0};
inline constexpr DimensionSet dimFrequency{0, 0, -1};
inline constexpr DimensionSet dimVelocity{0, 1, -1};
inline constexpr DimensionSet dimAcceleration{0, 1, -2};
inline constexpr DimensionSet dimDensity{1, -3, 0};
inline constexpr DimensionSet dimForce{1, 1, -2};
inline constexpr DimensionSet dimPressure{1, -1, -2};
inline constexpr DimensionSet dimStress = dimPressure;
inline constexpr DimensionSet dimEnergy{1, 2, -2};
inline constexpr DimensionSet dimPower{1, 2, -3};
inline constexpr DimensionSet dimKinematicViscosity{0, 2, -1};
inline constexpr DimensionSet dimDynamicViscosity{1, -1, -1};
inline constexpr DimensionSet dimSurfaceTension{1, 0, -2};

}  // namespace op
