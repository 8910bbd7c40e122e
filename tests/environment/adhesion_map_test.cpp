// Tests for environment/adhesion_map: the rail-head conditioning law and the
// map cells that carry it along the train (paper §2.1 items 4–5, §3.7).
#include "environment/adhesion_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace labrador {
namespace {

// ---- conditioning law -------------------------------------------------------

TEST(ConditioningLeftBehind, SandOnlyHalvesTheSandAndKeepsCleaning) {
  const ConditioningParams p;  // sand_only, residual 0.5
  const RailConditioning left = conditioning_left_behind(p, {0.06, 0.01}, 1e9);
  EXPECT_DOUBLE_EQ(left.sand, 0.03);
  EXPECT_EQ(left.cleaning, 0.01);  // no cleaning, however large the slip energy
}

TEST(ConditioningLeftBehind, SandOnlyUsesTheResidual) {
  ConditioningParams p;
  p.sand_residual = 0.3;
  EXPECT_DOUBLE_EQ(conditioning_left_behind(p, {0.05, 0.0}, 0.0).sand, 0.015);
  p.sand_residual = 0.0;
  EXPECT_EQ(conditioning_left_behind(p, {0.05, 0.0}, 0.0).sand, 0.0);
  p.sand_residual = 1.0;
  EXPECT_EQ(conditioning_left_behind(p, {0.05, 0.0}, 0.0).sand, 0.05);
}

// Lawton (docs/sources.md §9 item 12): a sander's 0.06 is seen as 0.06, 0.03,
// 0.015, 0.0075 by the sanded wheelset and the three behind it.
TEST(ConditioningLeftBehind, LawtonSequenceBehindASander) {
  const ConditioningParams p;
  const double expected[] = {0.06, 0.03, 0.015, 0.0075};
  RailConditioning seen{0.06, 0.0};  // the sanded wheelset: its sander's boost on a clean rail
  for (double e : expected) {
    EXPECT_DOUBLE_EQ(seen.sand, e);
    seen = conditioning_left_behind(p, seen, 0.0);
  }
}

ConditioningParams cleaning() {
  ConditioningParams p;
  p.law = ConditioningLaw::cleaning;  // cleaning_max 0.03, cleaning_energy 5000 J/m
  return p;
}

TEST(ConditioningLeftBehind, CleaningZeroEnergyChangesNothing) {
  const ConditioningParams p = cleaning();
  const RailConditioning left = conditioning_left_behind(p, {0.04, 0.012}, 0.0);
  EXPECT_EQ(left.cleaning, 0.012);
  EXPECT_DOUBLE_EQ(left.sand, 0.02);  // sand as in sand_only
}

// cleaning left = found + (max − found)(1 − e^(−E/E0)).
TEST(ConditioningLeftBehind, CleaningFollowsTheExponentialLaw) {
  const ConditioningParams p = cleaning();
  // E = E0 from a clean rail: 63.2 % of 0.03.
  EXPECT_NEAR(conditioning_left_behind(p, {0.0, 0.0}, 5000.0).cleaning, 0.03 * 0.6321205588, 1e-12);
  // E = E0·ln 2 from 0.01: half of the remaining 0.02.
  EXPECT_NEAR(conditioning_left_behind(p, {0.0, 0.01}, 5000.0 * std::log(2.0)).cleaning, 0.02, 1e-15);
}

TEST(ConditioningLeftBehind, CleaningSaturatesAtCleaningMax) {
  const ConditioningParams p = cleaning();
  EXPECT_NEAR(conditioning_left_behind(p, {0.0, 0.0}, 1e7).cleaning, 0.03, 1e-15);
  EXPECT_LE(conditioning_left_behind(p, {0.0, 0.0}, 1e7).cleaning, 0.03);
  // Already at the maximum: stays there.
  EXPECT_EQ(conditioning_left_behind(p, {0.0, 0.03}, 8000.0).cleaning, 0.03);
  // Many wheelsets over the same rail approach, never pass, the maximum.
  RailConditioning rail{};
  for (int n = 0; n < 50; ++n) {
    rail = conditioning_left_behind(p, rail, 3000.0);
    ASSERT_LE(rail.cleaning, 0.03);
  }
  EXPECT_NEAR(rail.cleaning, 0.03, 1e-12);
}

TEST(ConditioningLeftBehind, CleaningRisesWithEnergy) {
  const ConditioningParams p = cleaning();
  double previous = conditioning_left_behind(p, {0.0, 0.005}, 0.0).cleaning;
  for (double E = 250.0; E <= 50000.0; E += 250.0) {
    const double c = conditioning_left_behind(p, {0.0, 0.005}, E).cleaning;
    EXPECT_GT(c, previous) << "E = " << E;
    previous = c;
  }
}

// ---- sand layer (calibrated on RSSB T1107) -------------------------------------

ConditioningParams sand_layer() {
  ConditioningParams p;
  p.law = ConditioningLaw::sand_layer;  // Δμ_max 0.10, ρ_s 2 g/m, r 0.807
  return p;
}

TEST(SandLayer, BoostIsZeroOnCleanRailAndSaturatesAtMaxBoost) {
  const ConditioningParams p = sand_layer();
  EXPECT_EQ(sand_layer_boost(p, 0.0), 0.0);
  EXPECT_NEAR(sand_layer_boost(p, p.layer_scale), p.layer_max_boost * (1.0 - std::exp(-1.0)), 1e-15);
  // Small amounts: linear, Δμ_max·ρ/ρ_s.
  EXPECT_NEAR(sand_layer_boost(p, 1e-7), p.layer_max_boost * 1e-7 / p.layer_scale, 5e-6 * 1e-4);
  // Never beyond the sanded-rail level, however much sand, and rising with it.
  double previous = 0.0;
  for (double rho = 1e-5; rho < 20.0 * p.layer_scale; rho *= 1.5) {
    const double boost = sand_layer_boost(p, rho);
    ASSERT_GT(boost, previous) << rho;
    ASSERT_LE(boost, p.layer_max_boost) << rho;
    previous = boost;
  }
  EXPECT_NEAR(sand_layer_boost(p, 0.1), p.layer_max_boost, 1e-15);
}

// Each pass leaves r of the sand and uses the rest: nothing is created.
TEST(SandLayer, EachPassLeavesTheRetainedPartOfTheSand) {
  const ConditioningParams p = sand_layer();
  const RailConditioning left = conditioning_left_behind(p, {0.0, 0.0, 0.003}, 1e6);
  EXPECT_DOUBLE_EQ(left.sand_mass, p.layer_retention * 0.003);
  EXPECT_EQ(left.cleaning, 0.0);  // no cleaning by slip energy in this law
  EXPECT_EQ(left.sand, 0.0);
  // Over n wheelsets the rail keeps r^n of the sand.
  RailConditioning rail{0.0, 0.0, 0.003};
  for (int n = 1; n <= 16; ++n) {
    rail = conditioning_left_behind(p, rail, 0.0);
    ASSERT_NEAR(rail.sand_mass, 0.003 * std::pow(p.layer_retention, n), 1e-15);
  }
}

// The sanded wheelset: the sand layer gets the sand laid per metre; Lawton's
// laws get the boost and never a sand mass, so their sums are unchanged.
TEST(SandLayer, OwnSanderAddsSandToTheLayerAndBoostToLawtonsLaws) {
  const RailConditioning found{0.01, 0.002, 0.0005};
  const RailConditioning layer = with_own_sand(sand_layer(), found, 0.06, 0.0013);
  EXPECT_EQ(layer.sand, 0.01);
  EXPECT_EQ(layer.cleaning, 0.002);
  EXPECT_DOUBLE_EQ(layer.sand_mass, 0.0018);
  for (const ConditioningLaw law : {ConditioningLaw::sand_only, ConditioningLaw::cleaning}) {
    ConditioningParams p;
    p.law = law;
    const RailConditioning lawton = with_own_sand(p, {0.01, 0.002, 0.0}, 0.06, 0.0013);
    EXPECT_EQ(lawton.sand, 0.01 + 0.06);
    EXPECT_EQ(lawton.sand_mass, 0.0);
    EXPECT_EQ(own_sand_boost(p, {0.01, 0.002, 0.0}, lawton, 0.06), 0.06);
  }
}

// The sand laid adds what the saturating law gives on top of the layer found:
// less on a rail already sanded.
TEST(SandLayer, OwnSanderBoostIsWhatItsSandAddsToTheLayer) {
  const ConditioningParams p = sand_layer();
  const double laid = 0.0014;  // 2 kg/min at 55 mph
  const RailConditioning clean{};
  const RailConditioning sanded{0.0, 0.0, 0.003};
  const double on_clean = own_sand_boost(p, clean, with_own_sand(p, clean, 0.06, laid), 0.06);
  const double on_sanded = own_sand_boost(p, sanded, with_own_sand(p, sanded, 0.06, laid), 0.06);
  EXPECT_DOUBLE_EQ(on_clean, sand_layer_boost(p, laid));
  EXPECT_GT(on_clean, on_sanded);
  EXPECT_NEAR(sand_layer_boost(p, 0.003) + on_sanded, sand_layer_boost(p, 0.003 + laid), 1e-15);
}

// ---- map cells ----------------------------------------------------------------

// 8 cells of 0.5 m over [10, 14) m, reserved as a run's map is and none written.
AdhesionMapState clean_map() {
  AdhesionMapState m;
  m.origin = 10.0;
  m.cells_per_metre = 2.0;
  m.length = 8;
  m.cells.reserve(m.length);
  return m;
}

// The same with every cell written: sand 0.001, 0.002, … 0.008.
AdhesionMapState map() {
  AdhesionMapState m = clean_map();
  for (std::size_t i = 0; i < m.length; ++i) m.cells.push_back({0.001 * static_cast<double>(i + 1), 0.0});
  return m;
}

bool written(const AdhesionMapState& m, std::size_t i) { return m.cells[i].cleaning == 0.5; }
constexpr RailConditioning mark{0.0, 0.5};

TEST(AdhesionMap, ReadsTheCellAtThePosition) {
  const AdhesionMapState m = map();
  EXPECT_EQ(m.read(10.0).sand, 0.001);
  EXPECT_EQ(m.read(10.49).sand, 0.001);
  EXPECT_EQ(m.read(10.5).sand, 0.002);
  EXPECT_EQ(m.read(13.99).sand, 0.008);
}

TEST(AdhesionMap, ReadOutsideTheGridIsZero) {
  const AdhesionMapState m = map();
  for (double x : {-5.0, 9.0, 9.99, 14.0, 20.0}) {
    SCOPED_TRACE("x = " + std::to_string(x));
    EXPECT_EQ(m.read(x).sand, 0.0);
    EXPECT_EQ(m.read(x).cleaning, 0.0);
  }
}

// From 10.2 m (cell 0) to 11.7 m (cell 3): cells 0, 1, 2.
TEST(AdhesionMap, WritesTheCellsLeftNotTheOneReached) {
  AdhesionMapState m = map();
  m.write_behind(10.2, 11.7, mark);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(written(m, i), i < 3) << "cell " << i;
  EXPECT_EQ(m.cells[3].sand, 0.004);  // untouched
}

// Reaching a boundary exactly: 11.0 m is the start of cell 2, which is not written.
TEST(AdhesionMap, ReachingACellBoundaryDoesNotWriteThatCell) {
  AdhesionMapState m = map();
  m.write_behind(10.2, 11.0, mark);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(written(m, i), i < 2) << "cell " << i;
}

TEST(AdhesionMap, MovingWithinACellWritesNothing) {
  AdhesionMapState m = map();
  m.write_behind(10.6, 10.9, mark);
  m.write_behind(11.0, 11.0, mark);
  m.write_behind(12.0, 11.0, mark);  // backwards
  for (std::size_t i = 0; i < 8; ++i) EXPECT_FALSE(written(m, i)) << "cell " << i;
}

TEST(AdhesionMap, ClampsAtTheGridEnds) {
  AdhesionMapState before = map();
  before.write_behind(5.0, 10.7, mark);  // from before the grid into cell 1
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(written(before, i), i == 0) << "cell " << i;

  AdhesionMapState after = map();
  after.write_behind(13.2, 30.0, mark);  // from cell 6 past the end
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(written(after, i), i >= 6) << "cell " << i;

  AdhesionMapState outside = map();
  outside.write_behind(2.0, 9.9, mark);
  outside.write_behind(14.0, 40.0, mark);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_FALSE(written(outside, i)) << "cell " << i;
}

TEST(AdhesionMap, SuccessiveStepsWriteEachCellPassed) {
  AdhesionMapState m = map();
  double x = 10.1;
  while (x < 13.6) {
    m.write_behind(x, x + 0.13, mark);
    x += 0.13;
  }
  // Last position 13.61 m, in cell 7: cells 0–6 written.
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(written(m, i), i < 7) << "cell " << i;
}

// The written part grows as wheelsets write; the cells beyond it, and those it
// skipped, read as clean rail.
TEST(AdhesionMap, WritingBeyondTheWrittenPartLeavesTheCellsSkippedClean) {
  AdhesionMapState m = clean_map();
  EXPECT_EQ(m.read(12.0).sand, 0.0);
  m.write_behind(11.2, 12.7, mark);  // cells 2, 3, 4
  EXPECT_EQ(m.cells.size(), 5u);
  for (std::size_t i = 0; i < 8; ++i) {
    const double x = 10.25 + 0.5 * static_cast<double>(i);
    EXPECT_EQ(m.read(x).cleaning, i >= 2 && i <= 4 ? 0.5 : 0.0) << "cell " << i;
  }
  m.write_behind(12.7, 30.0, mark);  // cells 5, 6, 7: clamped at the map's end
  EXPECT_EQ(m.cells.size(), 8u);
  EXPECT_EQ(m.read(13.9).cleaning, 0.5);
  EXPECT_EQ(m.read(14.1).cleaning, 0.0);
}

// A copy keeps the whole map reserved: writing every cell of it moves nothing.
TEST(AdhesionMap, ACopyGrowsInPlaceAsTheOriginalDoes) {
  AdhesionMapState original = clean_map();
  original.write_behind(10.2, 11.7, mark);  // cells 0, 1, 2
  AdhesionMapState copy = original;
  AdhesionMapState assigned;
  assigned = original;
  for (AdhesionMapState* m : {&copy, &assigned}) {
    ASSERT_EQ(m->cells.size(), 3u);
    EXPECT_GE(m->cells.capacity(), 8u);
    const RailConditioning* storage = m->cells.data();
    m->write_behind(11.7, 20.0, mark);
    EXPECT_EQ(m->cells.size(), 8u);
    EXPECT_EQ(m->cells.data(), storage);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_TRUE(written(*m, i)) << "cell " << i;
  }
}

}  // namespace
}  // namespace labrador
