// Scenario → Model: resolve presets' geometry, validate what the field list
// cannot express, and flatten everything into per-wheelset arrays.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include "core/constants.hpp"
#include "core/excerpt.hpp"
#include "core/ranges.hpp"
#include "core/suggest.hpp"
#include "driver/brake_controller.hpp"
#include "simulation/model.hpp"
#include "simulation/output_selection.hpp"
#include "simulation/resource_limits.hpp"
#include "vehicle/vehicle.hpp"
#include "wheelset/hertz.hpp"
#include "wheelset/kalker.hpp"
#include "wheelset/lanes.hpp"

namespace labrador {
namespace {

// What compile() found wrong: it goes on past a problem, so that one
// `labrador check` reports them all.
using Problems = std::vector<ScenarioProblem>;

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string metres(double x) {
  if (std::isinf(x)) return x < 0 ? "−∞" : "+∞";
  std::ostringstream s;
  s << x << " m";
  return s.str();
}

// Contiguous segments [from, to) that cover the whole line; returns the
// starts, or nothing when they do not.
template <class Segment>
std::vector<double> segment_starts(const std::vector<Segment>& segments, const std::string& path, Problems& found) {
  const std::size_t before = found.size();
  if (segments.empty()) found.push_back({path, "at least one segment, covering the whole line", ""});
  std::vector<double> starts;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& seg = segments[i];
    if (i == 0 && !std::isinf(seg.from)) {
      found.push_back(
          {indexed(path, 0) + ".from", "the first segment to start at −∞ (omit `from`), got " + metres(seg.from), ""});
    }
    if (i > 0 && seg.from != segments[i - 1].to) {
      const char* what = seg.from > segments[i - 1].to ? "a gap" : "an overlap";
      found.push_back({indexed(path, i) + ".from",
                       std::string("segments to be contiguous: there is ") + what + " between " +
                           metres(segments[i - 1].to) + " (end of " + indexed(path, i - 1) + ") and " +
                           metres(seg.from),
                       ""});
    }
    if (i + 1 == segments.size() && !std::isinf(seg.to)) {
      found.push_back(
          {indexed(path, i) + ".to", "the last segment to end at +∞ (omit `to`), got " + metres(seg.to), ""});
    }
    starts.push_back(seg.from);
  }
  if (found.size() > before) starts.clear();
  return starts;
}

AdhesionCondition resolve_condition(const Scenario& sc, const AdhesionSegmentParams& seg, const std::string& path,
                                    Problems& found) {
  AdhesionCondition c;
  bool known = false;
  for (const NamedConditionParams& user : sc.adhesion_conditions) {
    if (user.name == seg.condition) {
      c = user.condition;
      known = true;
    }
  }
  if (!known) {
    if (const auto builtin = find_builtin_adhesion_condition(seg.condition)) {
      c = *builtin;
      known = true;
    }
  }
  if (!known) {
    std::string names = "\"dry\", \"wet\"";
    ClosestName closest(seg.condition);
    closest.consider("dry");
    closest.consider("wet");
    for (const NamedConditionParams& user : sc.adhesion_conditions) {
      names += ", \"" + user.name + "\"";
      closest.consider(user.name);
    }
    const auto near = closest.best();
    found.push_back({path + ".condition",
                     "a known adhesion condition (" + names + "), got \"" + excerpt(seg.condition) + "\"",
                     near ? "\"" + *near + "\"" : ""});
    return c;
  }
  if (seg.mu0) c.mu0 = *seg.mu0;
  if (seg.A) c.A = *seg.A;
  if (seg.B) c.B = *seg.B;
  if (seg.kA) c.kA = *seg.kA;
  if (seg.kS) c.kS = *seg.kS;
  if (c.kS > c.kA) {
    found.push_back({path + ".kS", "kS ≤ kA (paper §3.3) after the segment's overrides", ""});
  }
  return c;
}

BrakeDemandSchedule compile_brake_demand(const Scenario& sc, Problems& found) {
  const BrakeDemandParams& p = sc.environment.brake_demand;
  const std::string path = "environment.brake_demand";
  const auto demand = [&](const std::string& text, const std::string& field) {
    double value = 0.0;
    try {
      value = brake_demand_from_text(sc.brake_controller, text);
    } catch (const UnitError&) {
      found.push_back({field,
                       "a brake demand: \"release\", \"notch 1\", \"notch 2\", \"notch 3\", \"emergency\" "
                       "or a deceleration such as \"9 %g\" or \"0.8 m/s2\"",
                       ""});
      return 0.0;
    }
    if (!brake_demand_range.contains(value)) {
      std::ostringstream msg;
      msg.precision(3);
      msg << "a brake demand from " << brake_demand_range.min << " to " << brake_demand_range.max << " m/s², "
          << 100.0 * brake_demand_range.max / standard_gravity << " %g (" << brake_demand_range.reason << ")";
      found.push_back({field, msg.str(), ""});
    }
    return value;
  };
  const double initial = demand(p.demand, path + ".demand");
  std::vector<double> at;
  std::vector<double> values;
  ScheduleBasis basis = ScheduleBasis::time;
  for (std::size_t i = 0; i < p.schedule.size(); ++i) {
    const BrakeDemandStep& st = p.schedule[i];
    const std::string step_path = indexed(path + ".schedule", i);
    const ScheduleBasis b = st.time ? ScheduleBasis::time : ScheduleBasis::position;
    if (i == 0) basis = b;
    if (b != basis) found.push_back({step_path, "every step of the schedule by time, or every step by position", ""});
    const double key = st.time ? *st.time : st.position.value_or(0.0);  // neither: already reported
    if (!at.empty() && key <= at.back()) found.push_back({step_path, "schedule steps in increasing order", ""});
    at.push_back(key);
    values.push_back(demand(st.demand, step_path + ".demand"));
  }
  return {basis, initial, std::move(at), std::move(values)};
}

// Contact ellipse (given or Hertz) and Kalker's c11 for one wheel.
ContactGeometry contact_geometry(const VehicleParams& vp, double wheel_load, const std::string& path, Problems& found) {
  const ContactParams& c = vp.wheelset.contact;
  ContactGeometry g;
  try {
    if (c.semi_axis_a > 0.0) {
      g.a = c.semi_axis_a;
      g.b = c.semi_axis_b;
    } else {
      const HertzContact h =
          hertz_contact(wheel_load, vp.wheelset.wheel.radius, c.rail_crown_radius, c.youngs_modulus, c.poisson_ratio);
      g.a = h.a;
      g.b = h.b;
    }
    g.c11 = kalker_c11(g.a / g.b, c.poisson_ratio);
  } catch (const std::domain_error& e) {
    // Within the bounds only a given ellipse can leave the table (the Hertz
    // ellipse's a/b follows from the radii, whose ranges keep it inside).
    const std::string key = c.semi_axis_a > 0.0 ? ".semi_axis_a" : ".rail_crown_radius";
    found.push_back({path + key, std::string("a contact ellipse within Kalker's table: ") + e.what(), ""});
  }
  return g;
}

// The train's vehicles and wheelsets; none (and a problem) when there is no
// train to set up.
void compile_vehicles(const Scenario& sc, Model& m, Problems& found) {
  if (sc.train.vehicles.empty()) return found.push_back({"train.vehicles", "at least one vehicle", ""});
  if (sc.train.vehicles.size() > max_train_vehicles) {
    return found.push_back({"train.vehicles",
                            "at most " + std::to_string(max_train_vehicles) +
                                " vehicles in the train (units included), got " +
                                std::to_string(sc.train.vehicles.size()),
                            ""});
  }
  const std::vector<double> vehicle_offsets_m = vehicle_offsets(sc.train);
  for (std::size_t vi = 0; vi < sc.train.vehicles.size(); ++vi) {
    const VehicleParams& vp = sc.train.vehicles[vi];
    const std::string path = indexed("train.vehicles", vi);
    const std::vector<double> offsets = wheelset_offsets(vp);
    // Reading has reported a longer list: a hostile one must not be set up.
    if (offsets.size() > static_cast<std::size_t>(max_vehicle_wheelsets)) {
      found.push_back({path + ".wheelset_positions",
                       "at most " + std::to_string(max_vehicle_wheelsets) + " wheelsets in a vehicle", ""});
      continue;
    }
    if (offsets.front() != 0.0) found.push_back({path + ".wheelset_positions", "the first position to be 0", ""});
    for (std::size_t k = 1; k < offsets.size(); ++k) {
      if (!(offsets[k] > offsets[k - 1])) {
        found.push_back({path + ".wheelset_positions", "positions strictly increasing from 0", ""});
        break;
      }
    }
    const double n = static_cast<double>(offsets.size());
    const WheelParams& wheel = vp.wheelset.wheel;

    VehicleModel vm;
    vm.name = vp.name;
    vm.mass = vp.mass;
    vm.brake_mass =
        vp.mass + (sc.train.rotating_mass_in_demand ? n * wheel.inertia / (wheel.radius * wheel.radius) : 0.0);
    vm.centre_offset = vehicle_offsets_m[vi] + centre_offset(vp);
    vm.first_wheelset = m.wheelsets.size();
    vm.wheelset_count = offsets.size();
    vm.dynamic_brake = vp.dynamic_brake;

    const auto check_wheelset_numbers = [&](const std::vector<int>& numbers, const std::string& key) {
      for (const int k : numbers) {
        if (k > static_cast<int>(offsets.size())) {
          return found.push_back(
              {path + "." + key,
               "wheelset numbers from 1 to " + std::to_string(offsets.size()) + ", got " + std::to_string(k), ""});
        }
      }
    };
    check_wheelset_numbers(vp.dynamic_brake.motored_wheelsets, "dynamic_brake.motored_wheelsets");
    check_wheelset_numbers(vp.sander.wheelsets, "sander.wheelsets");
    const std::set<int> motored(vp.dynamic_brake.motored_wheelsets.begin(), vp.dynamic_brake.motored_wheelsets.end());
    std::set<int> sanded(vp.sander.wheelsets.begin(), vp.sander.wheelsets.end());
    for (const int axle : sc.train.sanded_axles) {
      const int number = axle - static_cast<int>(vm.first_wheelset);
      if (number >= 1 && number <= static_cast<int>(offsets.size())) sanded.insert(number);
    }
    const double motored_count = motored.empty() ? n : static_cast<double>(motored.size());

    // §3.6 channels: one per wheelset, or one per pair of wheelsets (bogie).
    const bool per_bogie = vp.wsp.channel == WspChannel::bogie;
    if (per_bogie && offsets.size() % 2 != 0) {
      found.push_back(
          {path + ".wsp.channel", "\"wheelset\" channels for a vehicle with an odd number of wheelsets", ""});
    }
    vm.wsp = vp.wsp;
    vm.first_channel = m.channel_count;
    vm.channel_count = per_bogie ? offsets.size() / 2 : offsets.size();
    vm.wsp_sample_steps = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(vp.wsp.sample_period / sc.simulation.time_step)));
    m.channel_count += vm.channel_count;
    if (!vp.wsp.diameter_errors.empty() && vp.wsp.diameter_errors.size() != offsets.size()) {
      throw ScenarioError(path + ".wsp.diameter_errors", "one error per wheelset of the vehicle (" +
                                                             std::to_string(offsets.size()) + "), got " +
                                                             std::to_string(vp.wsp.diameter_errors.size()));
    }
    // docs/wsp.md §2: the brake's force per pascal above the threshold.
    const WspValveParams& valves = vp.wsp.valves;
    vm.valve_force_per_pressure =
        vm.brake_mass * valves.max_pressure_deceleration / n / (valves.max_pressure - valves.threshold_pressure);

    // §2.3 load transfer: a body on two bogies of two wheelsets.
    vm.load_transfer = vp.load_transfer;
    vm.bogie_spacing = vp.bogie_spacing;
    vm.wheelbase = vp.wheelset_spacing;
    if (vp.load_transfer.enabled) {
      if (offsets.size() != 4 || !vp.wheelset_positions.empty()) {
        found.push_back({path + ".load_transfer.enabled",
                         "load transfer only for the four-wheelset vehicle of eqs. (2)–(3) (no wheelset_positions)",
                         ""});
      }
      if (!(2.0 * vp.load_transfer.bogie_mass < vp.mass)) {
        found.push_back({path + ".load_transfer.bogie_mass", "two bogies lighter than the vehicle", ""});
      }
    }

    // Static loads: the weight shared equally.
    const double wheel_load = vp.mass * standard_gravity / n / 2.0;
    const ContactGeometry geometry = contact_geometry(vp, wheel_load, path + ".wheelset.contact", found);
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      const int number = static_cast<int>(k) + 1;
      WheelsetModel wm;
      wm.wheel = wheel;
      wm.friction_brake = vp.wheelset.friction_brake;
      // With valves as fitted, the cylinder pressure carries the pneumatics: no lag after it.
      wm.friction_brake_decay = valves.enabled
                                    ? FrictionBrakeDecay{}
                                    : friction_brake_decay(vp.wheelset.friction_brake, sc.simulation.time_step);
      if (!vp.wsp.diameter_errors.empty()) wm.wsp_speed_scale = 1.0 + vp.wsp.diameter_errors[k];
      wm.thermal = vp.wheelset.contact.thermal;
      wm.geometry = geometry;
      wm.shear_modulus = vp.wheelset.contact.shear_modulus;
      wm.min_reference_speed = vp.wheelset.contact.min_reference_speed;
      wm.wheel_load = wheel_load;
      wm.polach = polach_scale(geometry, wm.shear_modulus, wheel_load);
      wm.temperature_scale = contact_temperature_scale(wm.thermal, geometry, wheel_load);
      wm.vehicle = static_cast<int>(vi);
      wm.offset = vehicle_offsets_m[vi] + offsets[k];
      const bool is_motored = motored.empty() || motored.count(number) > 0;
      wm.dynamic_brake_share = is_motored ? 1.0 / motored_count : 0.0;
      wm.wsp_channel = vm.first_channel + (per_bogie ? k / 2 : k);
      if (sanded.count(number) > 0) {
        wm.sander = static_cast<int>(m.sanders.size());
        SanderParams sander = vp.sander;
        if (sander.control == SanderControl::model) {
          sander.control = sc.model == ModelSet::paper ? SanderControl::wsp : SanderControl::gm_rt2461;
        }
        m.sanders.push_back({sander, m.wheelsets.size()});
      }
      // §2.7 dead time as a whole number of steps.
      wm.delay_length = static_cast<std::size_t>(std::llround(wm.friction_brake.dead_time / sc.simulation.time_step));
      wm.delay_begin = m.delay_line_size;
      m.delay_line_size += wm.delay_length;
      m.wheelsets.push_back(wm);
    }
    m.mass += vp.mass;
    m.vehicles.push_back(vm);
  }
  for (std::size_t i = 0; i < sc.train.sanded_axles.size(); ++i) {
    if (sc.train.sanded_axles[i] > static_cast<int>(m.wheelsets.size())) {
      found.push_back({indexed("train.sanded_axles", i),
                       "wheelset numbers from 1 to " + std::to_string(m.wheelsets.size()) + ", got " +
                           std::to_string(sc.train.sanded_axles[i]),
                       ""});
    }
  }
}

}  // namespace

// docs/wsp.md "Plug-in controllers": each plug-in vehicle's library through
// the host's loader (once per file), and its create() tried on the first
// channel with the options, so that a refusal is bad input, before any run.
void compile_wsp_plugins(Model& m, Problems& found) {
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    VehicleModel& vm = m.vehicles[vi];
    if (vm.wsp.controller != WspController::plugin) continue;
    const std::string path = indexed("train.vehicles", vi) + ".wsp.";
    try {
      vm.wsp_plugin = load_wsp_plugin({vm.wsp.plugin});
    } catch (const WspPluginHostNeeded&) {
      throw;
    } catch (const std::runtime_error& e) {
      found.push_back({path + "plugin", e.what(), ""});
      continue;
    }
    WspPluginInstances trial;
    trial.resize(m.channel_count);
    std::string error;
    if (!trial.create(vm.wsp_plugin, wsp_plugin_channel(m, vi, vm.first_channel), vm.wsp.plugin_options, error)) {
      found.push_back({path + "plugin_options", error, ""});
    }
  }
}

Model compile(const Scenario& sc) {
  Model m;
  Problems found;
  compile_vehicles(sc, m, found);
  m.davis = sc.train.davis;

  // Adhesion conditions: names must be unique and must not hide the built-ins
  // (a built-in may be listed with its own values, as the resolved echo does).
  std::set<std::string> names;
  for (std::size_t i = 0; i < sc.adhesion_conditions.size(); ++i) {
    const std::string& name = sc.adhesion_conditions[i].name;
    const std::string path = indexed("adhesion_conditions", i) + ".name";
    const auto builtin = find_builtin_adhesion_condition(name);
    if (name.empty()) {
      found.push_back({path, "a non-empty name", ""});
    } else if (builtin && !(*builtin == sc.adhesion_conditions[i].condition)) {
      found.push_back(
          {path, "a name other than the built-in \"" + name + "\" (a built-in may be listed only with its own values)",
           ""});
    } else if (!names.insert(name).second) {
      found.push_back({path, "a unique name, got \"" + excerpt(name) + "\" twice", ""});
    }
  }

  const auto& adhesion = sc.environment.adhesion;
  std::vector<double> adhesion_starts = segment_starts(adhesion, "environment.adhesion", found);
  std::vector<AdhesionCondition> conditions;
  for (std::size_t i = 0; i < adhesion.size(); ++i) {
    conditions.push_back(resolve_condition(sc, adhesion[i], indexed("environment.adhesion", i), found));
  }
  if (!adhesion_starts.empty()) {
    m.adhesion = SegmentMap<AdhesionCondition>(std::move(adhesion_starts), std::move(conditions));
  }

  const auto& gradient = sc.environment.gradient;
  std::vector<double> gradient_starts = segment_starts(gradient, "environment.gradient", found);
  std::vector<double> gradients;
  for (const GradientSegmentParams& g : gradient) gradients.push_back(g.gradient);
  if (!gradient_starts.empty()) m.gradient = SegmentMap<double>(std::move(gradient_starts), std::move(gradients));

  m.brake_demand = compile_brake_demand(sc, found);
  m.allocation = sc.train.allocation;
  m.blending = sc.train.blending;
  for (std::size_t i = 1; i < m.blending.curve.size(); ++i) {
    if (!(m.blending.curve[i].speed > m.blending.curve[i - 1].speed)) {
      found.push_back({indexed("train.blending.curve", i) + ".speed", "blending curve speeds strictly increasing", ""});
    }
  }
  m.initial_speed = sc.environment.initial_speed;
  m.initial_position = sc.environment.initial_position;
  m.rail_temperature = sc.environment.rail_temperature;

  const SimulationParams& sim = sc.simulation;
  m.time_step = sim.time_step;
  m.output_interval = sim.output_interval;
  m.time_limit = sim.time_limit;
  m.distance_limit = sim.distance_limit;
  m.slide_creepage = sim.slide_creepage;
  m.creepage_tolerance = creepage_tolerance(sim.numerics);
  try {
    m.outputs = select_outputs(m, sim.outputs, "simulation.outputs");
  } catch (const ScenarioError& e) {
    found.insert(found.end(), e.problems().begin(), e.problems().end());
  }

  // §2.1 items 4–5: the adhesion map spans the train at the start to the
  // distance limit. A cell must be shorter than the closest wheelset spacing,
  // so that a wheelset never reads a cell the one ahead has not yet left.
  m.model = sc.model;
  m.conditioning = resolve_conditioning(sc.environment.conditioning, sc.model == ModelSet::paper);
  const double cell = m.conditioning.resolution;
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t j = 1; j < m.wheelsets.size(); ++j) {
    closest = std::min(closest, m.wheelsets[j].offset - m.wheelsets[j - 1].offset);
  }
  if (!(cell < closest)) {
    std::ostringstream msg;
    msg << "a map resolution shorter than the closest wheelset spacing (" << closest << " m)";
    found.push_back({"environment.conditioning.resolution", msg.str(), ""});
  }
  // Without a train there is no map to size, nor work to estimate.
  if (!m.wheelsets.empty()) {
    m.map_origin = m.initial_position - m.wheelsets.back().offset - cell;
    m.map_cells =
        static_cast<std::size_t>(std::ceil((m.distance_limit + m.wheelsets.back().offset + 2.0 * cell) / cell));
    const std::vector<ScenarioProblem> limits = resource_limit_problems(m);
    found.insert(found.end(), limits.begin(), limits.end());
  }
  compile_wsp_plugins(m, found);
  if (!found.empty()) throw ScenarioError(std::move(found));
  // Four wheelsets side by side where the processor has AVX2 (simulation/step.cpp).
  m.lane_width = __builtin_cpu_supports("avx2") ? lanes::lane_width : 1;
  m.wheelset_batches = wheelset_batches(m);
  return m;
}

std::vector<WheelsetBatch> wheelset_batches(const Model& m) {
  constexpr std::size_t W = lanes::lane_width;
  const std::size_t n = m.wheelsets.size();
  std::vector<WheelsetBatch> batches((n + W - 1) / W);
  // The constants do not depend on the rail condition or the state.
  const WheelsetInputs at_static_load{0.0, 0.0, 0.0, &m.adhesion.value(0), 1.0};
  for (std::size_t b = 0; b < batches.size(); ++b) {
    WheelsetBatch& batch = batches[b];
    batch.static_loads = true;
    for (std::size_t i = 0; i < W; ++i) {
      const WheelsetModel& wm = m.wheelsets[std::min(b * W + i, n - 1)];
      batch.static_loads =
          batch.static_loads && !m.vehicles[static_cast<std::size_t>(wm.vehicle)].load_transfer.enabled;
      const WheelsetLanes<double> one = wheelset_lanes(wm, at_static_load, WheelsetState{});
      std::size_t f = 0;
      zip_constant_fields(one, one, [&](double x, double) { batch.constants[f++ * W + i] = x; });
    }
  }
  return batches;
}

}  // namespace labrador
