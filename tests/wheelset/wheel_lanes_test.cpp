// The wheelset kernel side by side (wheelset/lanes.hpp) against the same
// kernel one wheelset at a time: every output and every state variable of
// every lane equal to the last bit, for both Polach kernels, over a grid of
// rail conditions, loads (an unloaded wheel included), speeds down to V = 0,
// wheel speeds (rolling, sliding, at rest), brake torques (none to far past
// what the rail can hold) and predictor guesses — so that the lanes of a batch
// lock, converge after different numbers of iterations, or not at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <type_traits>
#include <vector>

#include "environment/adhesion_condition.hpp"
#include "wheelset/lanes.hpp"
#include "wheelset/wheelset.hpp"

namespace labrador {
namespace {

constexpr double G = 8.4e10;
constexpr ContactGeometry geometry{.a = 5.78e-3, .b = 4.62e-3, .c11 = 4.45};
constexpr double dt = 5e-3;

std::vector<WheelsetLanes<double>> cases() {
  std::vector<WheelsetLanes<double>> all;
  constexpr double R = 0.42;
  for (const NamedAdhesionCondition& named : builtin_adhesion_conditions()) {
    const AdhesionCondition& c = named.condition;
    for (const double Q : {0.0, 2e3, 60e3}) {
      const PolachScale k = Q > 0.0 ? polach_scale(geometry, G, Q) : PolachScale{};
      for (const double V : {0.0, 1e-3, 0.5, 20.0, 44.7}) {
        for (const double roll : {1.0, 0.97, 0.5, 0.0}) {  // ω·R/V at the start of the step
          for (const double torque : {0.0, 2e3, 8e3, 3e4, 3e6}) {
            for (const double guess : {0.0, 0.02, 0.6}) {
              all.push_back({R, 90.0, 0.01, polach_terms(c, k), Q, 1.5, 1000.0, 0.99, 0.995, V, torque, 0.25 * torque,
                             roll * V / R, 0.5 * torque, guess, 0.5 * guess});
            }
          }
        }
      }
    }
  }
  return all;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Steps `all` one at a time and four at a time (a last batch padded with its
// last case) and counts the fields that differ in any bit.
__attribute__((target("avx2"))) int differences(const std::vector<WheelsetLanes<double>>& all, PolachKernel kernel) {
  constexpr std::size_t W = lanes::lane_width;
  using L = lanes::Lanes;
  int differing = 0;
  for (std::size_t first = 0; first < all.size(); first += W) {
    WheelsetLanes<L> batch;
    for (std::size_t i = 0; i < W; ++i) {
      WheelsetLanes<double> one = all[std::min(first + i, all.size() - 1)];
      zip_fields(batch, one, [i](L& lane, double x) { lane[i] = x; });
    }
    const BasicWheelsetOutputs<L> side_by_side = wheelset_step(batch, kernel, dt);
    for (std::size_t i = 0; i < W && first + i < all.size(); ++i) {
      WheelsetLanes<double> alone = all[first + i];
      const WheelsetOutputs out = wheelset_step(alone, kernel, dt);
      zip_fields(alone, batch, [&](double x, const L& lane) { differing += bits(x) != bits(lane[i]); });
      zip_fields(out, side_by_side, [&](const auto& x, const auto& lane) {
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(x)>, bool>) {
          differing += x != (lane[i] != 0);
        } else {
          differing += bits(x) != bits(lane[i]);
        }
      });
    }
  }
  return differing;
}

// The grid reaches every branch the lanes must reproduce.
TEST(WheelLanes, TheGridLocksSlidesAndRolls) {
  int locked = 0;
  int rolling = 0;  // turning, |s| < 1 %
  int sliding = 0;  // turning, |s| > 10 %
  for (WheelsetLanes<double> w : cases()) {
    const WheelsetOutputs out = wheelset_step(w, PolachKernel::reference, dt);
    locked += out.locked;
    rolling += !out.locked && std::abs(out.creepage) < 0.01;
    sliding += !out.locked && std::abs(out.creepage) > 0.1;
  }
  std::printf("%d locked, %d rolling, %d sliding of %zu\n", locked, rolling, sliding, cases().size());
  EXPECT_GT(locked, 100);
  EXPECT_GT(rolling, 100);
  EXPECT_GT(sliding, 100);
}

TEST(WheelLanes, FourSideBySideWithAvx2AreEachWhatOneAloneGives) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this processor has no AVX2: runs step one wheelset at a time";
  const std::vector<WheelsetLanes<double>> all = cases();
  EXPECT_EQ(differences(all, PolachKernel::reference), 0);
  EXPECT_EQ(differences(all, PolachKernel::fast), 0);
}

}  // namespace
}  // namespace labrador
