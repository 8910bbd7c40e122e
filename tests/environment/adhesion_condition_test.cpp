// Tests for environment/adhesion_condition: the built-in Polach sets
// (docs/sources.md §2.2) and their lookup.
#include "environment/adhesion_condition.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace labrador {
namespace {

TEST(AdhesionCondition, DryIsPolach2005Recommended) {
  const auto dry = find_builtin_adhesion_condition("dry");
  ASSERT_TRUE(dry.has_value());
  EXPECT_DOUBLE_EQ(dry->mu0, 0.55);
  EXPECT_DOUBLE_EQ(dry->A, 0.40);
  EXPECT_DOUBLE_EQ(dry->B, 0.60);
  EXPECT_DOUBLE_EQ(dry->kA, 1.00);
  EXPECT_DOUBLE_EQ(dry->kS, 0.40);
}

TEST(AdhesionCondition, WetIsPolach2005Recommended) {
  const auto wet = find_builtin_adhesion_condition("wet");
  ASSERT_TRUE(wet.has_value());
  EXPECT_DOUBLE_EQ(wet->mu0, 0.30);
  EXPECT_DOUBLE_EQ(wet->A, 0.40);
  EXPECT_DOUBLE_EQ(wet->B, 0.20);
  EXPECT_DOUBLE_EQ(wet->kA, 0.30);
  EXPECT_DOUBLE_EQ(wet->kS, 0.10);
}

TEST(AdhesionCondition, UnknownNameIsNotFound) {
  EXPECT_FALSE(find_builtin_adhesion_condition("icy").has_value());
  EXPECT_FALSE(find_builtin_adhesion_condition("").has_value());
  EXPECT_FALSE(find_builtin_adhesion_condition("dry ").has_value());
}

// Paper §3.3: kS ≤ kA ≤ 1; A = μ∞/μ0 ∈ (0, 1]; μ0 > 0; B ≥ 0 (friction
// falls with slip velocity, never rises).
TEST(AdhesionCondition, BuiltinsSatisfyPolachConstraintsAndCiteSource) {
  const auto all = builtin_adhesion_conditions();
  ASSERT_EQ(all.size(), 2u);
  std::set<std::string> names;
  for (const NamedAdhesionCondition& named : all) {
    SCOPED_TRACE(std::string(named.name));
    names.insert(std::string(named.name));
    const AdhesionCondition& c = named.condition;
    EXPECT_GT(c.mu0, 0.0);
    EXPECT_GT(c.A, 0.0);
    EXPECT_LE(c.A, 1.0);
    EXPECT_GE(c.B, 0.0);
    EXPECT_LE(c.kS, c.kA);
    EXPECT_LE(c.kA, 1.0);
    EXPECT_NE(named.source.find("Polach 2005"), std::string_view::npos);
    EXPECT_NE(named.source.find("docs/sources.md §2.2"), std::string_view::npos);
    // The list and the lookup agree.
    const auto found = find_builtin_adhesion_condition(named.name);
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->mu0, c.mu0);
  }
  EXPECT_EQ(names, (std::set<std::string>{"dry", "wet"}));
}

// Wet rail is the lower-adhesion condition.
TEST(AdhesionCondition, WetHasLowerPeakFrictionThanDry) {
  EXPECT_LT(find_builtin_adhesion_condition("wet")->mu0, find_builtin_adhesion_condition("dry")->mu0);
}

}  // namespace
}  // namespace labrador
