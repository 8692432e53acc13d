#pragma once
// exp(x) for x <= 0 written so that g++ vectorises it inside `#pragma omp simd` pair loops (std::exp stays a
// scalar libm call there unless -ffast-math). Cody-Waite reduction x = k ln2 + r, |r| <= ln2/2, then the Taylor
// polynomial of degree 13 (remainder below 2e-16 relative) and the factor 2^k built from its bits.
// Accurate to 2 ulp against std::exp on [-708, 0] (unit test); arguments below -708 return exp(-708).
#include <algorithm>
#include <bit>
#include <cstdint>

namespace op {

inline double vectorisableExp(double x) {
    x = std::max(x, -708.0);
    constexpr double log2e = 1.4426950408889634;
    constexpr double ln2Hi = 6.93147180369123816490e-01;  // ln 2 split so that k ln2Hi is exact (fdlibm)
    constexpr double ln2Lo = 1.90821492927058770002e-10;
    constexpr double roundMagic = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
    const double kd = (x * log2e + roundMagic) - roundMagic;
    const double r = (x - kd * ln2Hi) - kd * ln2Lo;
    double p = 1.0 / 6227020800.0;  // 1/13!
    p = p * r + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    const auto k = static_cast<std::int64_t>(kd);
    return p * std::bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
}

}  // namespace op
