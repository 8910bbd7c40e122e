// wheelset/lanes.hpp — several wheelsets at once, for the §2.4 kernel.
//
// The wheel solver (wheel.hpp) and the Polach force (contact_patch.hpp) are
// written once, as templates over their number type D: `double` for one
// wheelset, Lanes for four side by side. Lanes is GCC's vector
// extension (also clang's), whose +, −, ×, ÷, comparisons, & and | and ?:
// work lane by lane as they do on double; so one text serves both and each
// lane performs exactly the operations the scalar code would, in the same
// order. Nothing is contracted into an FMA (-ffp-contract=off), so a lane's
// result is the scalar result to the last bit.
//
// Why: one wheelset's step is a chain of dependent divisions and
// polynomials; side by side, those of four wheelsets run in the same AVX2
// instructions (docs/performance.md). Two side by side in SSE2, which every
// x86-64 has, were no faster than one at a time, so there is no Lanes<2>.
//
// Every function here, and every function of the kernel that takes or
// returns lanes, is always inlined: a Lanes passed to a function compiled
// without AVX would change the calling convention.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

namespace labrador::lanes {

// Four doubles side by side: one AVX2 register.
inline constexpr std::size_t lane_width = 4;
using Lanes = double __attribute__((vector_size(lane_width * sizeof(double))));

// The type of a comparison of D: bool for double, for lanes a mask whose
// lanes are all ones where true.
template <class D>
using MaskOf = decltype(std::declval<D>() < std::declval<D>());

template <class D>
inline constexpr bool is_lanes = !std::is_same_v<D, double>;

// The number of lanes of D.
template <class D>
inline constexpr std::size_t width = sizeof(D) / sizeof(double);

template <class D>
[[nodiscard, gnu::always_inline]] inline D broadcast(double x) noexcept {
  if constexpr (is_lanes<D>) {
    D v;
    for (std::size_t i = 0; i < width<D>; ++i) v[i] = x;
    return v;
  } else {
    return x;
  }
}

// Lane i of x (x itself for double).
template <class D>
[[nodiscard, gnu::always_inline]] inline auto get(D x, std::size_t i) noexcept {
  if constexpr (!is_lanes<D>) {
    return x;
  } else {
    return x[i];
  }
}

// m ? a : b, lane by lane.
template <class M, class D>
[[nodiscard, gnu::always_inline]] inline D select(M m, D a, D b) noexcept {
  return m ? a : b;
}

// Masks combine with & and | (for bool too: && and || on lanes would compare
// them with 0 as 64-bit integers first); invert is their !.
template <class M>
[[nodiscard, gnu::always_inline]] inline M invert(M m) noexcept {
  if constexpr (std::is_same_v<M, bool>) {
    return !m;
  } else {
    return ~m;
  }
}

// Whether any lane is true: what a scalar `if` or loop condition becomes.
template <class M>
[[nodiscard, gnu::always_inline]] inline bool any(M m) noexcept {
  if constexpr (std::is_same_v<M, bool>) {
    return m;
  } else {
    std::int64_t r = 0;
    for (std::size_t i = 0; i < sizeof(M) / sizeof(std::int64_t); ++i) r |= m[i];
    return r != 0;
  }
}

// std::min and std::max as the standard defines them (the first argument
// where they compare false, so a NaN there is returned), lane by lane.
template <class D>
[[nodiscard, gnu::always_inline]] inline D min(D a, D b) noexcept {
  return select(b < a, b, a);
}
template <class D>
[[nodiscard, gnu::always_inline]] inline D max(D a, D b) noexcept {
  return select(a < b, b, a);
}
// std::clamp: lo if v < lo, else hi if hi < v, else v.
template <class D>
[[nodiscard, gnu::always_inline]] inline D clamp(D v, D lo, D hi) noexcept {
  return select(v < lo, lo, select(hi < v, hi, v));
}

// A double's bits as a signed integer, lane by lane, and back.
template <class D>
[[nodiscard, gnu::always_inline]] inline auto to_bits(D x) noexcept {
  if constexpr (is_lanes<D>) {
    return reinterpret_cast<MaskOf<D>>(x);
  } else {
    return std::bit_cast<std::int64_t>(x);
  }
}
template <class D, class B>
[[nodiscard, gnu::always_inline]] inline D from_bits(B b) noexcept {
  if constexpr (is_lanes<D>) {
    return reinterpret_cast<D>(b);
  } else {
    return std::bit_cast<double>(b);
  }
}

inline constexpr std::int64_t magnitude_bits = std::numeric_limits<std::int64_t>::max();

template <class D>
[[nodiscard, gnu::always_inline]] inline D abs(D x) noexcept {
  if constexpr (is_lanes<D>) {
    return from_bits<D>(to_bits(x) & magnitude_bits);
  } else {
    return std::fabs(x);
  }
}

// The magnitude of x with the sign of y.
template <class D>
[[nodiscard, gnu::always_inline]] inline D copysign(D x, D y) noexcept {
  if constexpr (is_lanes<D>) {
    return from_bits<D>((to_bits(x) & magnitude_bits) | (to_bits(y) & ~magnitude_bits));
  } else {
    return std::copysign(x, y);
  }
}

// f applied to each lane: sqrt (which the vector extension lacks) and the C
// library's exp and atan.
template <class F, class D>
[[nodiscard, gnu::always_inline]] inline D each_lane(F f, D x) noexcept {
  if constexpr (is_lanes<D>) {
    for (std::size_t i = 0; i < width<D>; ++i) x[i] = f(x[i]);
    return x;
  } else {
    return f(x);
  }
}

template <class D>
[[nodiscard, gnu::always_inline]] inline D sqrt(D x) noexcept {
  return each_lane([](double v) { return std::sqrt(v); }, x);
}

// table[j], lane by lane.
template <class D, class J>
[[nodiscard, gnu::always_inline]] inline D gather(const double* table, J j) noexcept {
  if constexpr (is_lanes<D>) {
    D v;
    for (std::size_t i = 0; i < width<D>; ++i) v[i] = table[j[i]];
    return v;
  } else {
    return table[j];
  }
}

// Lanes from lane_width doubles in memory, p[i] into lane i.
[[nodiscard, gnu::always_inline]] inline Lanes load(const double* p) noexcept {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace labrador::lanes
