// Trains of any length: 1, 2, 4 and 12 cars (the paper stops at 4).
#include <gtest/gtest.h>

#include "support/scenarios.hpp"
#include "train/train.hpp"
#include "vehicle/vehicle.hpp"

namespace labrador {
namespace {

io::LoadedScenario train_of(const std::string& preset, int units) {
  return testing::load("name = \"length\"\n[train]\npreset = \"" + preset + "\"\nunits = " + std::to_string(units) +
                       "\n[environment]\ninitial_speed = \"75 mph\"\nbrake_demand = { demand = \"notch 3\" }\n");
}

TEST(TrainLength, EveryLengthStopsWithFourWheelsetsPerCarPlacedByEquationsOneToThree) {
  const struct {
    const char* preset;
    int units;
    std::size_t cars;
  } cases[] = {{"class153", 1, 1}, {"class158-tare", 1, 2}, {"class158-tare", 2, 4}, {"class158-tare", 6, 12}};
  double reference = 0.0;
  for (const auto& c : cases) {
    const auto s = train_of(c.preset, c.units);
    const Model& m = s.model;
    ASSERT_EQ(m.vehicles.size(), c.cars);
    ASSERT_EQ(m.wheelsets.size(), 4 * c.cars);
    // eqs. (1)–(3): the last wheelset of the last car.
    const VehicleParams& v = s.scenario.train.vehicles.back();
    const double pitch = v.length + v.spacing;
    EXPECT_NEAR(m.wheelsets.back().offset,
                static_cast<double>(c.cars - 1) * pitch + v.wheelset_spacing + v.bogie_spacing, 1e-9);
    // eq. (4): each vehicle's gradient point is midway between its end wheelsets.
    EXPECT_NEAR(m.vehicles.back().centre_offset,
                static_cast<double>(c.cars - 1) * pitch + 0.5 * (v.wheelset_spacing + v.bogie_spacing), 1e-9);

    const RunResult r = run(m, {false});
    ASSERT_EQ(r.reason, EndReason::standstill);
    const double d = testing::stopping_distance(s, r);
    // Allocation by mass and drag per unit: every length of 158s brakes alike.
    if (c.preset == std::string("class158-tare")) {
      if (reference == 0.0) reference = d;
      EXPECT_NEAR(d, reference, 0.02 * reference) << c.cars << " cars";
    }
  }
}

TEST(TrainLength, CoupledUnitsAddTheirMassAndTheirDavisResistance) {
  const auto one = train_of("class158-tare", 1);
  const auto two = train_of("class158-tare", 2);
  EXPECT_DOUBLE_EQ(davis_drag(two.model.davis, 40.0), 2.0 * davis_drag(one.model.davis, 40.0));
  EXPECT_DOUBLE_EQ(two.model.mass, 2.0 * one.model.mass);
}

}  // namespace
}  // namespace labrador
