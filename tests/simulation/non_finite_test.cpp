// A run that goes non-finite ends with an error naming time, wheelset and quantity.
#include <gtest/gtest.h>

#include <limits>

#include "support/scenarios.hpp"

namespace labrador {
namespace {

TEST(NonFinite, ARunThatGoesNonFiniteEndsWithAnErrorNamingWheelsetAndQuantity) {
  auto s = testing::load("name = \"nan\"\n[train]\npreset = \"class158-tare\"\n");
  // Corrupt one wheelset of the compiled model, as a bad parameter set could
  // (and the batches made from it, as compile() would).
  s.model.wheelsets[5].wheel.radius = std::numeric_limits<double>::quiet_NaN();
  s.model.wheelset_batches = wheelset_batches(s.model);
  const RunResult r = run(s.model);
  EXPECT_EQ(r.reason, EndReason::non_finite);
  EXPECT_NE(r.failure.find("wheelset 6"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("t = "), std::string::npos) << r.failure;
  EXPECT_TRUE(r.failure.find("wheel-rail force") != std::string::npos ||
              r.failure.find("angular speed") != std::string::npos)
      << r.failure;
}

}  // namespace
}  // namespace labrador
