// simulation/model.hpp — a compiled, immutable model: the scenario resolved
// into flat per-vehicle and per-wheelset arrays in SI, ready to step.
//
// One Model serves any number of runs (sweeps, threads): a run is
// (const Model&, State&) — see simulation/state.hpp. Models and their parts
// compare member by member (defaulted ==), so that two ways of reading a
// scenario can be shown to give the identical Model.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "environment/adhesion_condition.hpp"
#include "environment/brake_demand.hpp"
#include "environment/segment_map.hpp"
#include "simulation/scenario.hpp"
#include "wheelset/wsp_plugin.hpp"
#include "train/train.hpp"
#include "vehicle/vehicle.hpp"
#include "wheelset/dynamic_brake.hpp"
#include "wheelset/wheelset.hpp"

namespace labrador {

struct VehicleModel {
  bool operator==(const VehicleModel&) const = default;
  std::string name;
  double mass = 0.0;           // M [kg]
  double brake_mass = 0.0;     // mass the %g demand is multiplied by [kg]
  double centre_offset = 0.0;  // geometric centre behind the train's leading wheelset [m], eq. (4)
  std::size_t first_wheelset = 0;
  std::size_t wheelset_count = 0;
  std::size_t first_channel = 0;  // its WSP channels in State::wsp
  std::size_t channel_count = 0;
  DynamicBrakeParams dynamic_brake;
  WspParams wsp;
  std::uint64_t wsp_sample_steps = 1;           // controller sample period in steps
  double valve_force_per_pressure = 0.0;        // wsp.valves: brake force at the rail per Pa above the threshold [N/Pa]
  std::shared_ptr<const WspPlugin> wsp_plugin;  // wsp.controller = "plugin": the loaded library
  LoadTransferParams load_transfer;
  double bogie_spacing = 0.0;  // L of the pitch balance [m]
  double wheelbase = 0.0;      // w of the pitch balance [m]
};

struct Signal;  // simulation/signals.hpp

// A recorded time series: one signal at one place.
struct Column {
  bool operator==(const Column&) const = default;
  std::string name;  // "speed", "veh1.gradient", "ws3.creepage"
  const Signal* signal = nullptr;
  std::size_t index = 0;  // vehicle or wheelset index
};

// A sander fitted on a wheelset.
struct SanderModel {
  bool operator==(const SanderModel&) const = default;
  SanderParams params;
  std::size_t wheelset = 0;
};

// Four wheelsets side by side (wheelset/lanes.hpp): the kernel's constants
// of each batch of lanes::lane_width wheelsets, field by field
// (zip_constant_fields), lane by lane, so that a step loads them whole
// rather than wheelset by wheelset. Only where no wheelset of the batch has
// load transfer, whose loads move. A last batch that is not full repeats its
// last wheelset.
struct WheelsetBatch {
  bool operator==(const WheelsetBatch&) const = default;
  bool static_loads = false;
  std::array<double, wheelset_constant_count * lanes::lane_width> constants{};
};

struct Model {
  bool operator==(const Model&) const = default;
  std::vector<VehicleModel> vehicles;
  std::vector<WheelsetModel> wheelsets;
  std::vector<SanderModel> sanders;
  std::size_t channel_count = 0;        // WSP channels over the train
  ModelSet model = ModelSet::evidence;  // the scenario's `model`: its `model` defaults resolved below
  AllocationParams allocation;
  BlendingParams blending;
  ConditioningParams conditioning;  // laws resolved (never `model`)
  double map_origin = 0.0;          // adhesion map: first cell starts here [m]
  std::size_t map_cells = 0;
  double mass = 0.0;  // Σ M [kg]
  DavisParams davis;
  SegmentMap<AdhesionCondition> adhesion;
  SegmentMap<double> gradient;
  BrakeDemandSchedule brake_demand;
  double initial_speed = 0.0;
  double initial_position = 0.0;
  double rail_temperature = 0.0;  // [K], the base of every contact temperature
  double time_step = 0.0;
  double output_interval = 0.0;
  double time_limit = 0.0;
  double distance_limit = 0.0;
  double slide_creepage = 0.0;
  std::vector<Column> outputs;      // simulation.outputs resolved (simulation/output_selection.hpp)
  std::size_t delay_line_size = 0;  // total dead-time slots over all wheelsets
  // exp and atan of eqs. (8)–(9) in every contact (wheelset/contact_patch.hpp):
  // the bounded forms, within the accuracy guard of
  // tests/simulation/kernel_guard_test.cpp and faster side by side.
  PolachKernel polach_kernel = PolachKernel::fast;
  // simulation.numerics: the creepage step that ends the wheel's Newton
  // iteration (wheelset/wheel.hpp, creepage_tolerance()).
  double creepage_tolerance = fast_creepage_tolerance;
  // Wheelsets stepped side by side (wheelset/lanes.hpp): 1, or 4 where the
  // processor has AVX2. The results are the same to the last bit.
  std::size_t lane_width = 1;
  std::vector<WheelsetBatch> wheelset_batches;  // of `wheelsets`: wheelset_batches()
};

// The creepage step that ends the wheel's Newton iteration under the
// numerics `n` (wheelset/wheel.hpp, docs/model.md §Numerics).
[[nodiscard]] constexpr double creepage_tolerance(Numerics n) noexcept {
  return n == Numerics::reference ? reference_creepage_tolerance : fast_creepage_tolerance;
}

// The vehicle a WSP channel belongs to.
[[nodiscard]] inline std::size_t channel_vehicle(const Model& m, std::size_t channel) noexcept {
  for (std::size_t v = 0; v < m.vehicles.size(); ++v) {
    const VehicleModel& vm = m.vehicles[v];
    if (channel >= vm.first_channel && channel < vm.first_channel + vm.channel_count) return v;
  }
  return 0;
}

// A plug-in channel of `vehicle` as its create() sees it (labrador/wsp_controller.h).
[[nodiscard]] inline labrador_wsp_channel_info wsp_plugin_channel(const Model& m, std::size_t vehicle,
                                                                  std::size_t channel) noexcept {
  const VehicleModel& vm = m.vehicles[vehicle];
  return {static_cast<std::uint32_t>(channel), static_cast<std::uint32_t>(vehicle),
          static_cast<std::uint32_t>(vm.wheelset_count / vm.channel_count),
          static_cast<double>(vm.wsp_sample_steps) * m.time_step, ""};
}

// Whether a WSP channel acts on a dynamic brake: its vehicle has one and one
// of its wheelsets is motored. Only then does its isolation mean anything.
[[nodiscard]] inline bool channel_has_dynamic_brake(const Model& m, std::size_t channel) noexcept {
  for (const WheelsetModel& w : m.wheelsets) {
    if (w.wsp_channel == channel && m.vehicles[static_cast<std::size_t>(w.vehicle)].dynamic_brake.enabled &&
        w.dynamic_brake_share > 0.0) {
      return true;
    }
  }
  return false;
}

// A problem that compile() found: `path` names the field
// ("environment.adhesion[2].from"), `message` what was expected,
// `suggestion` the known name closest to a misspelt one, quoted
// (core/suggest.hpp), or empty.
struct ScenarioProblem {
  std::string path;
  std::string message;
  std::string suggestion;
};

// A scenario that cannot be compiled, with every problem found; what(),
// path() and suggestion() are the first's.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string path, const std::string& message, std::string suggestion = {})
      : ScenarioError(std::vector<ScenarioProblem>{{std::move(path), message, std::move(suggestion)}}) {}
  // `problems` must not be empty.
  explicit ScenarioError(std::vector<ScenarioProblem> problems)
      : std::runtime_error(problems.front().message), problems_(std::move(problems)) {}
  [[nodiscard]] const std::string& path() const noexcept { return problems_.front().path; }
  [[nodiscard]] const std::string& suggestion() const noexcept { return problems_.front().suggestion; }
  [[nodiscard]] const std::vector<ScenarioProblem>& problems() const noexcept { return problems_; }

 private:
  std::vector<ScenarioProblem> problems_;
};

// Validates what the field list cannot (segments contiguous, names known,
// demands readable, resource limits) and builds the Model. Throws
// ScenarioError with every problem found.
Model compile(const Scenario& scenario);

// The batches of m.wheelsets as compile() sets them: to be made again after
// a change to a compiled model's wheelsets.
[[nodiscard]] std::vector<WheelsetBatch> wheelset_batches(const Model& m);

}  // namespace labrador
