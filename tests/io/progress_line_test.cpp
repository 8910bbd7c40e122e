// The progress line of `labrador run` (io/progress_line.hpp).
#include <gtest/gtest.h>

#include "io/progress_line.hpp"

namespace labrador::io {
namespace {

TEST(ProgressLine, ShowsTheRunAndTheWallTimeLeft) {
  // A quarter of the expected 40 s simulated in 2 s of wall time: 6 s left.
  const RunProgress p{10.0, 512.4, 20.04, 40.0, 0.25};
  EXPECT_EQ(progress_line(p, 2.0), "  t = 10.0 s  v = 20.0 m/s  x = 512 m  25 %  about 6 s left");
}

TEST(ProgressLine, MakesNoEstimateBeforeTheFirstStep) {
  const RunProgress p{0.0, 0.0, 40.2, 600.0, 0.0};
  EXPECT_EQ(progress_line(p, 0.01), "  t = 0.0 s  v = 40.2 m/s  x = 0 m  0 %");
}

}  // namespace
}  // namespace labrador::io
