// wheelset/bounded_math.hpp — e^(−z) and atan(y) for the Polach kernel,
// inline, with a stated error bound (docs/model.md §Numerics, "Fast kernel").
//
// Why: the library's exp and atan are out-of-line calls that handle every
// input (signs, subnormals, errno); the creep force of eq. (8)–(9) needs only
// z ≥ 0 and y ≥ 0, on every Newton iteration of every wheelset-step. Both
// functions are the classic fdlibm/Cephes reductions and rational forms (as
// in Go's math package): relative error within 2.3e-16 of the C library's
// over their whole domain (e^(−z) is 0 beyond z = 708, where the true value is
// subnormal); tests/wheelset/polach_kernel_test.cpp checks that bound on
// dense grids. NaN propagates.
#pragma once

#include <bit>
#include <cstdint>
#include <numbers>

namespace labrador::bounded {

// e^(−z) for z ≥ 0 (fdlibm's exp): z = k·ln2 − r with |r| ≤ ln2/2, e^(−r) by
// the rational form R(r) of fdlibm (error < 1 ulp), scaled by 2^(−k).
inline double exp_negative(double z) noexcept {
  if (!(z < 708.0)) return z == z ? 0.0 : z;  // e^(−708) is the smallest normal; NaN stays NaN
  constexpr double ln2_hi = 6.93147180369123816490e-01;
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr double P1 = 1.66666666666666657415e-01;
  constexpr double P2 = -2.77777777770155933842e-03;
  constexpr double P3 = 6.61375632143793436117e-05;
  constexpr double P4 = -1.65339022054652515390e-06;
  constexpr double P5 = 4.13813679705723846039e-08;
  // k = round(−z/ln2) by the 1.5·2^52 shifter (round to nearest, |k| < 2^51).
  constexpr double shifter = 0x1.8p52;
  const double kd = (-z * std::numbers::log2e + shifter) - shifter;
  const double hi = -z - kd * ln2_hi;
  const double lo = kd * ln2_lo;
  const double r = hi - lo;
  const double t = r * r;
  const double c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
  const double y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
  // 2^k, k ∈ [−1022, 0]: a normal number built from its exponent bits.
  const auto k = static_cast<std::int64_t>(kd);
  return y * std::bit_cast<double>(static_cast<std::uint64_t>(1023 + k) << 52);
}

// atan(y) for y ≥ 0 (Cephes atan): reduced to |x| ≤ 0.66 by atan(y) =
// π/4 + atan((y−1)/(y+1)) or π/2 − atan(1/y), then atan(x) = x + x·z·P(z)/Q(z),
// z = x². The low part of π/2 (6.12e-17) is added back after the reduction.
inline double atan_nonnegative(double y) noexcept {
  constexpr double P0 = -8.750608600031904122785e-01;
  constexpr double P1 = -1.615753718733365076637e+01;
  constexpr double P2 = -7.500855792314704667340e+01;
  constexpr double P3 = -1.228866684490136173410e+02;
  constexpr double P4 = -6.485021904942025371773e+01;
  constexpr double Q0 = +2.485846490142306297962e+01;
  constexpr double Q1 = +1.650270098316988542046e+02;
  constexpr double Q2 = +4.328810604912902668951e+02;
  constexpr double Q3 = +4.853903996359136964868e+02;
  constexpr double Q4 = +1.945506571482613964425e+02;
  constexpr double more_bits = 6.123233995736765886130e-17;  // π/2 − fl(π/2)
  constexpr double tan_3pi_8 = 2.41421356237309504880;
  double base = 0.0;
  double low = 0.0;
  double x = y;
  if (y > tan_3pi_8) {
    base = std::numbers::pi / 2.0;
    low = more_bits;
    x = -1.0 / y;
  } else if (y > 0.66) {
    base = std::numbers::pi / 4.0;
    low = 0.5 * more_bits;
    x = (y - 1.0) / (y + 1.0);
  }
  const double z = x * x;
  const double p =
      z * ((((P0 * z + P1) * z + P2) * z + P3) * z + P4) / (((((z + Q0) * z + Q1) * z + Q2) * z + Q3) * z + Q4);
  return base + ((x * p + x) + low);
}

}  // namespace labrador::bounded
