// Tests for environment/segment_map: segments [from, to) along the track,
// found by search or from a hint (paper §2.1).
#include "environment/segment_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace labrador {
namespace {

// Segments (−∞, 100), [100, 250), [250, 250) (empty), [250, ∞).
const SegmentMap<int> map({0.0, 100.0, 250.0, 250.0}, {10, 20, 30, 40});

TEST(SegmentMap, ASegmentStartsAtItsFromAndEndsBeforeItsTo) {
  EXPECT_EQ(map.index_at(-1e9), 0u);
  EXPECT_EQ(map.index_at(99.999), 0u);
  EXPECT_EQ(map.index_at(100.0), 1u);
  EXPECT_EQ(map.index_at(249.999), 1u);
  EXPECT_EQ(map.index_at(250.0), 3u);  // the empty segment is never found
  EXPECT_EQ(map.at(1e9), 40);
}

// From any hint, in range or not, the lookup finds what the search finds,
// at the boundaries, either side of them, at ±∞ and for NaN.
TEST(SegmentMap, AHintNeverChangesTheSegmentFound) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> positions{-inf,    -5.0,  0.0,     99.999, 100.0, 100.001,
                                      249.999, 250.0, 250.001, 1e9,    inf,   std::numeric_limits<double>::quiet_NaN()};
  for (const double x : positions) {
    for (std::size_t hint = 0; hint < 6; ++hint) {
      EXPECT_EQ(map.index_at(x, hint), map.index_at(x)) << "x = " << x << ", hint " << hint;
    }
  }
  const SegmentMap<int> one({0.0}, {7});
  EXPECT_EQ(one.index_at(-inf, 0), 0u);
  EXPECT_EQ(one.index_at(3.0, 2), 0u);
}

}  // namespace
}  // namespace labrador
