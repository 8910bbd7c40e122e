// RunSummary (simulation/summary.hpp): its field list names every field
// once with a meaning, and summarise() reports what the run did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "simulation/summary.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

// Collects every key of a table; checks that each is new there and explained.
class FieldCollector {
 public:
  std::vector<std::string> keys;

  void number(const double&, const OutputField& f) { add(f); }
  void count(const int&, const OutputField& f) { add(f); }
  void index(const std::size_t&, const OutputField& f) { add(f); }
  void index_list(const std::vector<std::size_t>&, const OutputField& f) { add(f); }
  void flag(const bool&, const OutputField& f) { add(f); }
  template <class E>
  void choice(const E&, const OutputField& f, std::span<const Choice<E>> choices) {
    add(f);
    EXPECT_FALSE(choices.empty());
  }
  void optional_number(const std::optional<double>&, const OutputField& f) { add(f); }
  void optional_flag(const std::optional<bool>&, const OutputField& f) { add(f); }
  void optional_text(const std::optional<std::string>&, const OutputField& f) { add(f); }
  void text(const std::string&, const OutputField& f) { add(f); }
  template <class T>
  void table(const T& t, const OutputField& f) {
    add(f);
    FieldCollector inner;
    visit(inner, t);
    EXPECT_FALSE(inner.keys.empty()) << f.key;
  }
  template <class T>
  void table_list(const std::vector<T>&, const OutputField& f) {
    add(f);
    FieldCollector inner;
    visit(inner, T{});
    EXPECT_FALSE(inner.keys.empty()) << f.key;
  }

 private:
  void add(const OutputField& f) {
    EXPECT_FALSE(f.key.empty());
    EXPECT_FALSE(f.meaning.empty()) << f.key;
    EXPECT_EQ(std::count(keys.begin(), keys.end(), std::string(f.key)), 0) << "key named twice: " << f.key;
    keys.emplace_back(f.key);
  }
};

TEST(RunSummary, EveryFieldIsNamedOnceWithAMeaning) {
  FieldCollector c;
  visit(c, RunSummary{});
  EXPECT_GE(c.keys.size(), 15u);
  for (const char* key : {"stopping_distance_m", "adhesion_utilisation", "energy_J", "wsp", "sanding", "wheelsets"}) {
    EXPECT_EQ(std::count(c.keys.begin(), c.keys.end(), key), 1) << key;
  }
}

TEST(RunSummary, EveryEndReasonHasAName) {
  for (const EndReason r : {EndReason::standstill, EndReason::time_limit, EndReason::distance_limit,
                            EndReason::non_finite, EndReason::cancelled}) {
    std::size_t named = 0;
    for (const Choice<EndReason>& c : end_reasons()) named += c.value == r && c.name == end_reason_name(r);
    EXPECT_EQ(named, 1u) << end_reason_name(r);
  }
}

TEST(RunSummary, HoldsTheStopAndWhatEachWheelsetChannelAndSanderDid) {
  const auto s = io::load_default_scenario();
  const RunResult r = run(s.model);
  const RunSummary summary = summarise(s.model, r);
  EXPECT_EQ(summary.end, EndReason::standstill);
  EXPECT_TRUE(summary.stopped);
  EXPECT_FALSE(summary.failure.has_value());
  EXPECT_EQ(summary.stopping_distance, stopping_distance(s.model, r));
  ASSERT_TRUE(summary.adhesion_utilisation.has_value());
  EXPECT_GT(*summary.adhesion_utilisation, 0.0);
  EXPECT_LE(*summary.adhesion_utilisation, 1.0);
  ASSERT_EQ(summary.wheelsets.size(), s.model.wheelsets.size());
  double slide_time = 0.0;
  for (const WheelsetSummary& w : summary.wheelsets) slide_time += w.slide_time;
  EXPECT_GT(slide_time, 0.0) << "the default scenario slides on its wet section";
  ASSERT_EQ(summary.wsp.channels.size(), s.model.channel_count);
  for (const ChannelSummary& c : summary.wsp.channels) {
    EXPECT_FALSE(c.dynamic_brake_isolated.has_value()) << "a Class 158 has no dynamic brake to isolate";
  }
  ASSERT_EQ(summary.sanding.sanders.size(), s.model.sanders.size());
  double sand = 0.0;
  for (const SanderSummary& k : summary.sanding.sanders) sand += k.sand_used;
  EXPECT_DOUBLE_EQ(summary.sanding.sand_used, sand);
  EXPECT_GT(sand, 0.0);
  const EnergySummary& e = summary.energy;
  EXPECT_NEAR(e.initial_kinetic - e.final_kinetic - e.friction_brake - e.dynamic_brake - e.drag - e.gradient -
                  e.wheel_rail_slip,
              e.balance_residual, 1e-6 * e.initial_kinetic);
  EXPECT_LT(std::abs(e.relative_residual()), 0.005);
}

TEST(RunSummary, UtilisationIsAbsentWhenItsSignalsWereNotRecorded) {
  const auto s = testing::load(
      "name = \"speed only\"\n[train]\npreset = \"class158-tare\"\n"
      "[simulation]\noutputs = [\"speed\"]\n");
  EXPECT_FALSE(summarise(s.model, run(s.model)).adhesion_utilisation.has_value());
  EXPECT_FALSE(summarise(s.model, run(s.model, {false})).adhesion_utilisation.has_value());
}

}  // namespace
}  // namespace labrador
