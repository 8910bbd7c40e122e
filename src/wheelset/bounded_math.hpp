// wheelset/bounded_math.hpp — e^(−z) and atan(y) for the Polach kernel,
// inline, with a stated error bound (docs/model.md §Numerics, "Fast kernel").
//
// Why: the library's exp and atan are out-of-line calls that handle every
// input (signs, subnormals, errno); the creep force of eq. (8)–(9) needs only
// z ≥ 0 and y ≥ 0, on every Newton iteration of every wheelset-step. The exp
// is Tang's table-driven method, which needs no division (divisions are what
// the wheel solver waits on, docs/performance.md); the atan is Cephes'
// reduction and rational form (as in Go's math package). Both have a relative
// error within 2.3e-16 of the C library's
// over their whole domain (e^(−z) is 0 beyond z = 708, where the true value is
// subnormal); tests/wheelset/polach_kernel_test.cpp checks that bound on
// dense grids. NaN propagates.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <numbers>

#include "wheelset/lanes.hpp"

namespace labrador::bounded {

namespace detail {

// 2^(j/128) for j = 0…127 as hi + lo: hi a double, lo the rest to about 2^-59
// of the value. From the Taylor series of e^(j·ln2/128) in long double (64-bit
// significand) at compile time: a table, not 128 calls at start-up.
struct TwoPowers {
  double hi[128];
  double lo[128];
};
consteval TwoPowers two_powers() {
  TwoPowers t{};
  constexpr long double ln2 = 0.693147180559945309417232121458176568L;
  for (int j = 0; j < 128; ++j) {
    const long double x = ln2 * j / 128;
    long double term = 1.0L;
    long double sum = 1.0L;
    for (int n = 1; n < 30; ++n) {
      term *= x / n;
      sum += term;
    }
    t.hi[j] = static_cast<double>(sum);
    t.lo[j] = static_cast<double>(sum - t.hi[j]);
  }
  return t;
}
inline constexpr TwoPowers two_power_table = two_powers();

}  // namespace detail

// e^(−z) for z ≥ 0, without a division (Tang's table method): −z = (128m + j)·ln2/128 + r,
// |r| ≤ ln2/256, so e^(−z) = 2^m · 2^(j/128) · e^r, with e^r − 1 by its Taylor
// polynomial of degree 5 (truncation below 6e-19) and 2^(j/128) from the table
// as hi + lo. Error: about half an ulp beyond the rounding of the last sum.
// D is double or lanes::Lanes (wheelset/lanes.hpp): no branch, the same
// operations in every lane.
template <class D>
[[nodiscard, gnu::always_inline]] inline D exp_negative(D z) noexcept {
  using lanes::broadcast;
  using lanes::select;
  // e^(−708) is the smallest normal: beyond it 0, and NaN stays NaN. Such a
  // lane computes e^0 and discards it.
  const auto in_range = z < 708.0;
  const D w = select(in_range, z, broadcast<D>(0.0));
  // ln2/128 in two parts; hi has 32 significant bits, so kd·hi is exact for |kd| < 2^21.
  constexpr double ln2_hi = 6.93147180369123816490e-01 / 128.0;
  constexpr double ln2_lo = 1.90821492927058770002e-10 / 128.0;
  constexpr double per_ln2 = 128.0 * std::numbers::log2e;
  // k = round(−z·128/ln2) by the 1.5·2^52 shifter (round to nearest, |k| < 2^51):
  // t = shifter + k exactly, so k is also the difference of their bits.
  constexpr double shifter = 0x1.8p52;
  const D t = -w * per_ln2 + shifter;
  const D kd = t - shifter;
  const auto k = lanes::to_bits(t) - std::bit_cast<std::int64_t>(shifter);
  const D r = (-w - kd * ln2_hi) - kd * ln2_lo;
  // Estrin's scheme, not Horner's: the exp is on the wheel solver's critical
  // path, and the two halves of the polynomial are evaluated side by side.
  const D r2 = r * r;
  const D p = (r + r2 * (0.5 + r * (1.0 / 6.0))) + (r2 * r2) * (1.0 / 24.0 + r * (1.0 / 120.0));
  const auto j = k & 127;
  const D two_j = lanes::gather<D>(detail::two_power_table.hi, j);
  const D y = two_j + (lanes::gather<D>(detail::two_power_table.lo, j) + two_j * p);
  // 2^m, m = (k − j)/128 ∈ [−1022, 0]: a normal number built from its exponent
  // bits 1023 + m, shifted as (k − j + 1023·128)·2^45 > 0.
  const D two_m = lanes::from_bits<D>((k - j + 1023 * 128) << 45);
  return select(in_range, y * two_m, select(z == z, broadcast<D>(0.0), z));
}

// atan(y) for y ≥ 0 (Cephes atan): reduced to |x| ≤ 0.66 by atan(y) =
// π/4 + atan((y−1)/(y+1)) or π/2 − atan(1/y), then atan(x) = x + x·z·P(z)/Q(z),
// z = x². The low part of π/2 (6.12e-17) is added back after the reduction.
// D as for exp_negative; the three reductions are one division, x = y/1
// below 0.66.
template <class D>
[[nodiscard, gnu::always_inline]] inline D atan_nonnegative(D y) noexcept {
  using lanes::broadcast;
  using lanes::select;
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
  const auto large = y > tan_3pi_8;
  const auto middle = y > 0.66;
  const D x = select(large, broadcast<D>(-1.0), select(middle, y - 1.0, y)) /
              select(large, y, select(middle, y + 1.0, broadcast<D>(1.0)));
  const D base = select(large, broadcast<D>(std::numbers::pi / 2.0),
                        select(middle, broadcast<D>(std::numbers::pi / 4.0), broadcast<D>(0.0)));
  const D low =
      select(large, broadcast<D>(more_bits), select(middle, broadcast<D>(0.5 * more_bits), broadcast<D>(0.0)));
  const D z = x * x;
  const D p = z * ((((P0 * z + P1) * z + P2) * z + P3) * z + P4) / (((((z + Q0) * z + Q1) * z + Q2) * z + Q3) * z + Q4);
  return base + ((x * p + x) + low);
}

}  // namespace labrador::bounded
