#pragma once
// Linear (Airy) wave theory and the wave-maker transfer functions a paddle's stroke is computed from:
//   dispersion:  omega^2 = g k tanh(k d)                              (solved for k by Newton's method)
//   piston:      H / S = 2 (cosh 2kd - 1) / (sinh 2kd + 2 kd)         (Biesel 1951; S the stroke, peak to peak)
//   flap:        H / S = 4 (sinh kd / kd) (kd sinh kd - cosh kd + 1) / (sinh 2kd + 2 kd)
//                (hinged at the bottom, S the stroke at the still-water level)
//   Madsen (1971), piston, second order, long waves: the stroke's 2 omega component that cancels the free second
//   harmonic (as kd -> 0; at kd ~ 1 and beyond see waves/SecondOrderWavemaker.hpp),
//     x2(t) = (H^2 / (32 d)) (3 cosh kd / sinh^3 kd - 2 / m1) sin(2 omega t),   m1 = H / S.
//   Stokes (1847), second order: the bound second harmonic of a wave of height H rides on it with amplitude
//     a_2 = (k H^2 / 16) cosh kd (2 + cosh 2kd) / sinh^3 kd        (deep water: k a^2 / 2, a = H/2);
//   group velocity c_g = (omega / k) (1 + 2kd / sinh 2kd) / 2.
// Shallow water (kd -> 0): piston H/S -> kd, flap -> kd/2; deep water: both -> 2.
#include <cmath>

namespace op::waves {

// The wave number k [1/m] of angular frequency omega [rad/s] in depth d [m] under gravity g; relative residual of
// the dispersion relation below 1e-14.
inline double waveNumber(double omega, double depth, double g) {
    const double k0 = omega * omega / g;  // deep water
    // Start from the shallow or the deep-water value, whichever the depth is closer to; tanh is monotone, so Newton
    // on f(k) = g k tanh(kd) - omega^2 converges from above (f is convex for k > 0).
    double k = std::max(k0, omega / std::sqrt(g * depth));
    for (int it = 0; it < 100; ++it) {
        const double t = std::tanh(k * depth);
        const double f = g * k * t - omega * omega;
        const double df = g * (t + k * depth * (1 - t * t));
        const double step = f / df;
        k -= step;
        if (std::abs(step) <= 1e-15 * k) break;
    }
    return k;
}

// Miche's breaking limit: a regular wave of wavenumber k in water of depth d higher than 0.142 L tanh(kd) breaks
// (L = 2 pi / k); deep water 0.142 L, shallow water 0.89 d.
inline double micheBreakingHeight(double k, double depth) { return 0.142 * (2 * M_PI / k) * std::tanh(k * depth); }

// Wave height per paddle stroke (peak to peak) for a piston and for a bottom-hinged flap, at relative depth kd.
inline double pistonHeightPerStroke(double kd) {
    return 2 * (std::cosh(2 * kd) - 1) / (std::sinh(2 * kd) + 2 * kd);
}
inline double flapHeightPerStroke(double kd) {
    return 4 * (std::sinh(kd) / kd) * (kd * std::sinh(kd) - std::cosh(kd) + 1) / (std::sinh(2 * kd) + 2 * kd);
}

// Madsen's second-order piston correction (a long-wave theory: waves/SecondOrderWavemaker.hpp has the complete
// one): the amplitude of the stroke's sin(2 omega t) term for a wave of height H in depth d with wave number k.
inline double madsenSecondOrderAmplitude(double H, double depth, double k) {
    const double kd = k * depth, s = std::sinh(kd);
    return H * H / (32 * depth) * (3 * std::cosh(kd) / (s * s * s) - 2 / pistonHeightPerStroke(kd));
}

// The amplitude of the bound second harmonic of a wave of height H, wave number k, in depth d (Stokes' second order).
inline double stokesSecondOrderAmplitude(double H, double k, double depth) {
    // cosh kd (2 + cosh 2kd) / sinh^3 kd written as coth kd (2 + 3 / sinh^2 kd), finite in deep water
    const double kd = k * depth, s = std::sinh(kd);
    return k * H * H / 16 * (2 + 3 / (s * s)) / std::tanh(kd);
}

// The group velocity [m/s] of waves of angular frequency omega and wave number k in depth d.
inline double groupVelocity(double omega, double k, double depth) {
    const double kd = k * depth;
    return 0.5 * omega / k * (1 + (kd < 300 ? 2 * kd / std::sinh(2 * kd) : 0.0));
}

}  // namespace op::waves
