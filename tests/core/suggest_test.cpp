// tests/core/suggest_test.cpp — edit distance by its definition, and which
// names are close enough to suggest.
#include "core/suggest.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

namespace labrador {
namespace {

TEST(EditDistance, CountsEachKindOfEditOnce) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("speed", "speed"), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("initial_sped", "initial_speed"), 1u);    // insertion
  EXPECT_EQ(edit_distance("initial_speeed", "initial_speed"), 1u);  // deletion
  EXPECT_EQ(edit_distance("mass", "mast"), 1u);                     // substitution
  EXPECT_EQ(edit_distance("msas", "mass"), 1u);                     // swap of neighbours
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(EditDistance, IsSymmetric) {
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"creep", "creepage"}, {"wet", "dry"}, {"class158", "class158-tare"}, {"ab", "ba"}}) {
    EXPECT_EQ(edit_distance(a, b), edit_distance(b, a)) << a << " " << b;
  }
}

TEST(ClosestName, SuggestsTheNearestCloseName) {
  const std::vector<std::string> keys{"initial_position", "initial_speed", "brake_demand", "adhesion"};
  EXPECT_EQ(closest_name("initial_sped", keys), "initial_speed");
  EXPECT_EQ(closest_name("adhesoin", keys), "adhesion");
  EXPECT_EQ(closest_name("brake-demand", keys), "brake_demand");
}

TEST(ClosestName, SuggestsNothingForAnUnrelatedWord) {
  const std::vector<std::string_view> keys{"mass", "name", "wheelsets"};
  EXPECT_EQ(closest_name("frobnicate", keys), std::nullopt);
  EXPECT_EQ(closest_name("x", std::vector<std::string>{"A", "B"}), std::nullopt);
  EXPECT_EQ(closest_name("anything", std::vector<std::string>{}), std::nullopt);
}

TEST(ClosestName, AllowsMoreEditsInLongerNames) {
  // Three edits in a 13-character name (limit 13/3 = 4), not in a 5-character one (limit 2).
  EXPECT_EQ(closest_name("klass158-tor", std::vector<std::string>{"class153", "class158-tare"}), "class158-tare");
  EXPECT_EQ(closest_name("sxxxd", std::vector<std::string>{"speed"}), std::nullopt);
  EXPECT_EQ(closest_name("spxed", std::vector<std::string>{"speed"}), "speed");
}

TEST(ClosestName, AHugeWordIsComparedCheaplyAndGetsNoSuggestion) {
  const std::string huge(1'000'000, 'm');
  EXPECT_EQ(closest_name(huge, std::vector<std::string>{"mph", "mass"}), std::nullopt);
}

TEST(ClosestName, AWordThatBeginsANameSuggestsThatName) {
  // "class158" is one edit from "class153", but the Class 158 presets were meant.
  const std::vector<std::string> presets{"class153", "class158-crush", "class158-tare", "class387"};
  EXPECT_EQ(closest_name("class158", presets), "class158-crush");  // the first of them
  EXPECT_EQ(closest_name("class15", presets), "class153");         // no separator follows: edits decide
  EXPECT_EQ(closest_name("stop", std::vector<std::string>{"stop_x", "step"}), "stop_x");
}

TEST(ClosestName, TiesGoToTheFirstCandidate) {
  EXPECT_EQ(closest_name("kB", std::vector<std::string>{"kA", "kS"}), "kA");
}

}  // namespace
}  // namespace labrador
