#include "engine/strip/batch_math.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace seasweep::engine {
namespace {

// Adding and subtracting 1.5 * 2^52 rounds a double of magnitude below 2^51 to the nearest integer, and
// the sum's low bits hold that integer.
constexpr double kRound = 0x1.8p52;

bool all_within(const double* x, std::size_t n, double low, double high) {
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) ok = ok && x[i] >= low && x[i] <= high;  // false for NaN
  return ok;
}

}  // namespace

void exp_batch(const double* x, double* out, std::size_t n) {
  // Results stay normal numbers: 2^k below needs -1022 <= k <= 1023.
  if (!all_within(x, n, -708.0, 709.0)) {
    for (std::size_t i = 0; i < n; ++i) out[i] = std::exp(x[i]);
    return;
  }
  // x = k ln 2 + r, |r| <= ln 2 / 2, with ln 2 in two parts (Cody-Waite; fdlibm's ln2_hi has 32
  // significant bits, so k ln2_hi is exact); e^r by its Taylor series to r^13 (truncation below 2e-17).
  constexpr double kLog2e = 1.4426950408889634074, kLn2Hi = 6.93147180369123816490e-01,
                   kLn2Lo = 1.90821492927058770002e-10;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = x[i] * kLog2e + kRound;
    const double k = m - kRound;
    const double r = (x[i] - k * kLn2Hi) - k * kLn2Lo;
    double p = 1.6059043836821613e-10;  // 1/13!
    p = p * r + 2.08767569878681e-09;
    p = p * r + 2.505210838544172e-08;
    p = p * r + 2.755731922398589e-07;
    p = p * r + 2.7557319223985893e-06;
    p = p * r + 2.48015873015873e-05;
    p = p * r + 0.0001984126984126984;
    p = p * r + 0.001388888888888889;
    p = p * r + 0.008333333333333333;
    p = p * r + 0.041666666666666664;
    p = p * r + 0.16666666666666666;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    const std::uint64_t exponent =
        std::bit_cast<std::uint64_t>(m) - std::bit_cast<std::uint64_t>(kRound) + 1023;
    out[i] = p * std::bit_cast<double>(exponent << 52);
  }
}

void cos_sin_batch(const double* x, double* c, double* s, std::size_t n) {
  if (!all_within(x, n, -1e5, 1e5)) {
    for (std::size_t i = 0; i < n; ++i) c[i] = std::cos(x[i]), s[i] = std::sin(x[i]);
    return;
  }
  // x = j 2 pi + r, |r| <= pi, with 2 pi in two parts (the first of 33 significant bits, so that j 2pi_hi
  // is exact for |j| < 2^20); then sin r to r^27 and cos r to r^28 (truncation below 3e-17 at |r| = pi).
  constexpr double kInverseTwoPi = 0.15915494309189535, kTwoPiHi = 6.2831853069365025,
                   kTwoPiLo = 2.430840202602477e-10;
  for (std::size_t i = 0; i < n; ++i) {
    const double j = (x[i] * kInverseTwoPi + kRound) - kRound;
    const double r = (x[i] - j * kTwoPiHi) - j * kTwoPiLo;
    const double z = r * r;
    double ps = -9.183689863795546e-29;  // (-1)^13 / 27!
    ps = ps * z + 6.446950284384474e-26;
    ps = ps * z - 3.868170170630684e-23;
    ps = ps * z + 1.9572941063391263e-20;
    ps = ps * z - 8.22063524662433e-18;
    ps = ps * z + 2.8114572543455206e-15;
    ps = ps * z - 7.647163731819816e-13;
    ps = ps * z + 1.6059043836821613e-10;
    ps = ps * z - 2.505210838544172e-08;
    ps = ps * z + 2.7557319223985893e-06;
    ps = ps * z - 0.0001984126984126984;
    ps = ps * z + 0.008333333333333333;
    ps = ps * z - 0.16666666666666666;
    ps = ps * z + 1.0;
    s[i] = ps * r;
    double pc = 3.279889237069838e-30;  // 1 / 28!
    pc = pc * z - 2.4795962632247976e-27;
    pc = pc * z + 1.6117375710961184e-24;
    pc = pc * z - 8.896791392450574e-22;
    pc = pc * z + 4.110317623312165e-19;
    pc = pc * z - 1.5619206968586225e-16;
    pc = pc * z + 4.779477332387385e-14;
    pc = pc * z - 1.1470745597729725e-11;
    pc = pc * z + 2.08767569878681e-09;
    pc = pc * z - 2.755731922398589e-07;
    pc = pc * z + 2.48015873015873e-05;
    pc = pc * z - 0.001388888888888889;
    pc = pc * z + 0.041666666666666664;
    pc = pc * z - 0.5;
    pc = pc * z + 1.0;
    c[i] = pc;
  }
}

}  // namespace seasweep::engine
