// The bounds of a scenario key, found along its dotted path in the field list.
#include <gtest/gtest.h>

#include "io/key_bounds.hpp"

namespace labrador::io {
namespace {

TEST(KeyBounds, FollowsTablesArraysAndPerVehicleKeys) {
  const std::optional<Bounds> mu0 = key_bounds("environment.adhesion[1].mu0");
  ASSERT_TRUE(mu0.has_value());
  EXPECT_EQ(mu0->min, 0.0);
  EXPECT_TRUE(mu0->min_open);
  const std::optional<Bounds> a = key_bounds("adhesion_conditions[0].A");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->max, 1.0);
  ASSERT_TRUE(key_bounds("train.all_vehicles.mass").has_value());
  ASSERT_TRUE(key_bounds("train.overrides[0].mass").has_value());
  EXPECT_TRUE(key_bounds("train.units").has_value());  // an integer: [1, max_units]
  EXPECT_EQ(key_bounds("train.units")->max, 100.0);
  EXPECT_FALSE(key_bounds("train.all_vehicles.wsp.enabled").has_value());  // a flag
  EXPECT_FALSE(key_bounds("environment.no_such_key").has_value());
}

}  // namespace
}  // namespace labrador::io
