// wheelset/wheelset.hpp — Wheelset module, paper §2.4 (Fig. 3).
//
// The wheelset has no function of its own: it holds the dynamic brake (§2.6),
// the WSP & friction brake (§2.7), the sander (§2.8) and the wheel (§2.9)
// with its contact patch (§2.5), passes the vehicle's friction and dynamic
// brake demands and the train speed to them, and wires their outputs in the
// paper's order: brakes → wheel and contact patch → temperature rise.
// The WSP controller and the sander are stepped by the simulation (their
// channels may span wheelsets); the wheelset receives their effect: the
// cylinder target with WSP release applied, and the adhesion with sand.
#pragma once

#include <cmath>
#include <cstddef>

#include "core/fields.hpp"
#include "core/ranges.hpp"
#include "wheelset/contact_patch.hpp"
#include "wheelset/friction_brake.hpp"
#include "wheelset/wheel.hpp"

namespace labrador {

// Contact between each wheel and its rail: the ellipse given, or from Hertz.
struct ContactParams {
  double semi_axis_a = 0.0;           // longitudinal semi-axis a [m]; 0: from Hertz theory
  double semi_axis_b = 0.0;           // lateral semi-axis b [m]; 0: from Hertz theory
  double rail_crown_radius = 0.30;    // rail head crown radius [m] (Hertz)
  double youngs_modulus = 210e9;      // E of wheel and rail steel [Pa] (Hertz)
  double poisson_ratio = 0.30;        // ν of wheel and rail steel (Hertz, Kalker c11)
  double shear_modulus = 8.4e10;      // G [Pa], eq. (10)
  double min_reference_speed = 0.01;  // V_min of the creepage regularisation [m/s]
  ContactThermalParams thermal;
};

struct WheelsetParams {
  WheelParams wheel;
  ContactParams contact;
  FrictionBrakeParams friction_brake;
};

template <class V>
void visit(V& v, ContactThermalParams& p) {
  v.quantity(p.conductivity,
             {"conductivity", Dimension::thermal_conductivity, "Thermal conductivity K of steel", "paper §3.9"},
             between(1.0, 500.0, "steels conduct 15-60 W/(m·K); copper, the best metal, 400"));
  v.quantity(p.diffusivity,
             {"diffusivity", Dimension::thermal_diffusivity, "Thermal diffusivity α of steel", "paper §3.9"},
             between(1e-7, 1e-3, "steels diffuse heat at 4-20 mm²/s; all metals within 0.1-1000 mm²/s"));
  v.quantity(p.cap,
             {"cap", Dimension::temperature_difference, "Upper limit of the temperature rise of eq. (14)",
              "choice, docs/model.md §3.9"},
             above(0.0, 5000.0, "steel melts ~1500 K above ambient; 5000 K is beyond any contact"));
  v.quantity(p.austenitising_temperature,
             {"austenitising_temperature", Dimension::temperature,
              "Contact temperature above which the wheel steel austenitises (martensite on cooling: the start of a "
              "wheel flat); the time above it is reported per wheelset",
              "727 °C, the eutectoid (A1) temperature of the iron–carbon diagram; docs/wsp.md §4"},
             between(600.0, 1800.0, "steels austenitise at 720-900 °C"));
}

// Semi-axes of a given contact ellipse [m]; 0 asks for the Hertz ellipse.
inline constexpr Bounds contact_semi_axis = between(0.0, 0.05, "wheel–rail contact ellipses have semi-axes of 3-10 mm");

template <class V>
void visit(V& v, ContactParams& p) {
  v.quantity(p.semi_axis_a,
             {"semi_axis_a", Dimension::length, "Longitudinal contact semi-axis a (0: Hertz)", "paper §3.3"},
             contact_semi_axis);
  v.quantity(p.semi_axis_b, {"semi_axis_b", Dimension::length, "Lateral contact semi-axis b (0: Hertz)", "paper §3.3"},
             contact_semi_axis);
  v.check((p.semi_axis_a == 0.0) == (p.semi_axis_b == 0.0), "semi_axis_b",
          "semi_axis_a and semi_axis_b both given, or both 0 (Hertz)");
  v.quantity(p.rail_crown_radius,
             {"rail_crown_radius", Dimension::length, "Rail head crown radius (Hertz)",
              "estimate: UIC60 ≈ 300 mm (docs/sources.md §3.2)"},
             between(0.05, 1.5, "rail heads are crowned at 80-600 mm; Hertz stays within Kalker's table"));
  v.quantity(p.youngs_modulus,
             {"youngs_modulus", Dimension::pressure, "Young's modulus of steel (Hertz)", "docs/sources.md §3.2"},
             between(5e10, 5e11, "steels 190-215 GPa; 50-500 GPa spans cast iron to tungsten carbide"));
  v.quantity(
      p.poisson_ratio,
      {"poisson_ratio", Dimension::dimensionless, "Poisson's ratio of steel (Hertz, c11)", "docs/sources.md §3.2"},
      between(0.0, 0.49, "an elastic solid has 0 ≤ ν < 0.5; steel 0.3"));
  v.quantity(p.shear_modulus, {"shear_modulus", Dimension::pressure, "Shear modulus G of eq. (10)", "paper §3.3"},
             between(2e10, 2e11, "steels 80 GPa; 20-200 GPa spans the metals of wheels and rails"));
  v.quantity(p.min_reference_speed,
             {"min_reference_speed", Dimension::speed,
              "Lower limit of the speed dividing the creepage (regularisation as V → 0)", "choice, docs/model.md §2.5"},
             above(0.0, 10.0, "a regularisation near standstill, well below running speeds"));
  v.table(p.thermal, {"thermal", Dimension::dimensionless, "Contact temperature (Tanvir)", "paper §3.9"});
}

template <class V>
void visit(V& v, WheelsetParams& p) {
  v.table(p.wheel, {"wheel", Dimension::dimensionless, "Wheel module", "paper §2.9"});
  v.table(p.contact, {"contact", Dimension::dimensionless, "Contact patch module", "paper §2.5"});
  v.table(p.friction_brake,
          {"friction_brake", Dimension::dimensionless, "Friction brake (pneumatic model)", "paper §2.7"});
}

// A wheelset as compiled for a run: geometry resolved, loads static.
struct WheelsetModel {
  bool operator==(const WheelsetModel&) const = default;
  WheelParams wheel;
  FrictionBrakeParams friction_brake;
  FrictionBrakeDecay friction_brake_decay;  // its lag over one time step
  ContactThermalParams thermal;
  ContactGeometry geometry;
  double shear_modulus = 8.4e10;
  double min_reference_speed = 0.01;
  double wheel_load = 0.0;           // Q of one wheel [N] (static: half the wheelset load)
  PolachScale polach;                // of `geometry` at the static `wheel_load`, eqs. (9)–(10)
  double temperature_scale = 0.0;    // 2.26·P_m/K·(aα/π)^½ of eq. (14) at `wheel_load` [K·(s/m)^½]
  int vehicle = 0;                   // index of its vehicle
  double offset = 0.0;               // distance behind the leading wheelset of the train [m]
  double dynamic_brake_share = 0.0;  // its share of the vehicle's F_max,dynamic [1] (0: not motored)
  std::size_t wsp_channel = 0;       // its WSP channel (train-wide index)
  double wsp_speed_scale = 1.0;      // its speed as the WSP measures it, per ωR: 1 + diameter error [1]
  int sander = -1;                   // index of its sander in Model::sanders, or −1
  std::size_t delay_begin = 0;       // its slots in the run's dead-time delay line
  std::size_t delay_length = 0;
};

// Continuous and discrete state of one wheelset.
struct WheelsetState {
  double angular_speed = 0.0;     // ω [rad/s]
  double friction_torque = 0.0;   // brake-cylinder torque after dead time, WSP and lag [N·m]
  double creepage = 0.0;          // of the last step [1]
  double creepage_before = 0.0;   // of the step before: with `creepage`, the solver's predictor [1]
  double wheel_rail_force = 0.0;  // of the last step: for the load transfer [N]
  std::size_t delay_slot = 0;     // next slot of its dead-time ring (0 … delay_length − 1)
};

struct WheelsetInputs {
  double train_speed = 0.0;                     // V [m/s]
  double friction_torque_demand = 0.0;          // cylinder target after dead time and WSP [N·m]
  double dynamic_torque_demand = 0.0;           // [N·m]
  const AdhesionCondition* adhesion = nullptr;  // incoming adhesion at its position, sand included
  double load_ratio = 1.0;                      // wheel load / static wheel load (load transfer)
};

// D is double for one wheelset, lanes::Lanes for four side by side
// (wheelset/lanes.hpp); `locked` is then a lane mask.
template <class D>
struct BasicWheelsetOutputs {
  D wheel_rail_force{};      // braking force on the train, both wheels [N]
  D creepage{};              // [1]
  D adhesion{};              // utilised adhesion F/(n·Q), eq. (11) [1]
  D friction_coefficient{};  // μ(w), eq. (8)
  D temperature_rise{};      // flash temperature rise θ_w above the rail, eq. (14) [K]
  D friction_torque{};       // transmitted by the friction brake [N·m]
  D dynamic_torque{};        // transmitted by the dynamic brake [N·m]
  lanes::MaskOf<D> locked{};
};
using WheelsetOutputs = BasicWheelsetOutputs<double>;

// One wheelset-step as the kernel sees it, for one wheelset or lanes of them:
// the model's constants at this step's wheel load, the step's inputs, and the
// state it advances (`angular_speed` … `creepage_before`). Not initialised:
// wheelset_lanes fills every field, and the step fills every lane.
template <class D>
struct WheelsetLanes {
  D radius;               // R [m]
  D inertia;              // J [kg·m²]
  D min_reference_speed;  // V_min [m/s]
  PolachTerms<D> polach;  // eqs. (8)–(10) at this step's wheel load
  D wheel_load;           // Q of one wheel [N]
  D temperature_scale;    // of eq. (14) at that load [K·(s/m)^½]
  D temperature_cap;      // [K]
  D apply_decay;          // FrictionBrakeDecay
  D release_decay;
  D train_speed;             // V [m/s]
  D friction_torque_demand;  // [N·m]
  D dynamic_torque_demand;   // [N·m]
  D angular_speed;
  D friction_torque;
  D creepage;
  D creepage_before;
};

// f(a.x, b.x) for every field x of two WheelsetLanes (of any D) that the
// model fixes at a wheelset's static wheel load: what stays from step to step
// where no load transfer moves the load.
template <class A, class B, class F>
constexpr void zip_constant_fields(A& a, B& b, F f) {
  f(a.radius, b.radius);
  f(a.inertia, b.inertia);
  f(a.min_reference_speed, b.min_reference_speed);
  f(a.polach.normal_load, b.polach.normal_load);
  f(a.polach.C, b.polach.C);
  f(a.polach.force, b.polach.force);
  f(a.wheel_load, b.wheel_load);
  f(a.temperature_scale, b.temperature_scale);
  f(a.temperature_cap, b.temperature_cap);
  f(a.apply_decay, b.apply_decay);
  f(a.release_decay, b.release_decay);
}

// The same for the fields each step gives: the rail condition, the train
// speed, the demands and the state.
template <class A, class B, class F>
constexpr void zip_step_fields(A& a, B& b, F f) {
  f(a.polach.mu0, b.polach.mu0);
  f(a.polach.A, b.polach.A);
  f(a.polach.B, b.polach.B);
  f(a.polach.kA, b.polach.kA);
  f(a.polach.kS, b.polach.kS);
  f(a.train_speed, b.train_speed);
  f(a.friction_torque_demand, b.friction_torque_demand);
  f(a.dynamic_torque_demand, b.dynamic_torque_demand);
  f(a.angular_speed, b.angular_speed);
  f(a.friction_torque, b.friction_torque);
  f(a.creepage, b.creepage);
  f(a.creepage_before, b.creepage_before);
}

// Every field: how lanes are filled from single wheelsets and read back.
template <class A, class B, class F>
constexpr void zip_fields(A& a, B& b, F f) {
  zip_constant_fields(a, b, f);
  zip_step_fields(a, b, f);
}

// The number of fields a zip of WheelsetLanes visits.
template <class Zip>
constexpr std::size_t count_lane_fields(Zip zip) {
  WheelsetLanes<double> w{};
  std::size_t n = 0;
  zip(w, w, [&n](double&, double&) { ++n; });
  return n;
}

inline constexpr std::size_t wheelset_constant_count = 11;
static_assert(count_lane_fields([](auto& a, auto& b, auto f) { zip_constant_fields(a, b, f); }) ==
                  wheelset_constant_count,
              "wheelset_constant_count counts the fields of zip_constant_fields");
// Every field of the lanes, the model's and the step's.
inline constexpr std::size_t wheelset_lane_field_count =
    count_lane_fields([](auto& a, auto& b, auto f) { zip_fields(a, b, f); });

// The same for two BasicWheelsetOutputs, `locked` included.
template <class A, class B, class F>
void zip_fields(A& a, B& b, F f) requires requires {
  a.temperature_rise;
}
{
  f(a.wheel_rail_force, b.wheel_rail_force);
  f(a.creepage, b.creepage);
  f(a.adhesion, b.adhesion);
  f(a.friction_coefficient, b.friction_coefficient);
  f(a.temperature_rise, b.temperature_rise);
  f(a.friction_torque, b.friction_torque);
  f(a.dynamic_torque, b.dynamic_torque);
  f(a.locked, b.locked);
}

// The kernel's view of wheelset m with inputs `in` and state s. Hertz: with
// the load transfer's wheel load the semi-axes grow as Q^(1/3), a/b (so c11) stays.
[[nodiscard]] WheelsetLanes<double> wheelset_lanes(const WheelsetModel& m, const WheelsetInputs& in,
                                                   const WheelsetState& s) noexcept;
// Only the fields each step gives (zip_step_fields), the rail condition's at
// `scale`, the model's constants left at 0: for lanes that hold them already
// (Model::wheelset_batches).
[[nodiscard]] WheelsetLanes<double> wheelset_step_lanes(const WheelsetInputs& in, const WheelsetState& s,
                                                        const PolachScale& scale = {}) noexcept;

// One step of the wheelset: §2.7 friction brake lag → §2.6 dynamic brake →
// §2.9 wheel with §2.5 contact patch → §3.9 temperature rise. Inline, with the
// wheel's solver and the Polach force: the inner loop of every step. D as
// above: each lane gets what the scalar form gives it, to the last bit.
// `creepage_tolerance` ends the wheel's Newton iteration (wheel.hpp).
template <class D>
[[nodiscard]] BasicWheelsetOutputs<D> wheelset_step(WheelsetLanes<D>& w, PolachKernel kernel, double dt,
                                                    double creepage_tolerance = reference_creepage_tolerance) noexcept;

// The same for one wheelset and its state.
[[nodiscard]] WheelsetOutputs wheelset_step(const WheelsetModel& m, const WheelsetInputs& in, double dt,
                                            WheelsetState& s, PolachKernel kernel = PolachKernel::reference,
                                            double creepage_tolerance = reference_creepage_tolerance) noexcept;

inline WheelsetLanes<double> wheelset_step_lanes(const WheelsetInputs& in, const WheelsetState& s,
                                                 const PolachScale& scale) noexcept {
  WheelsetLanes<double> w{};
  w.polach = polach_terms(*in.adhesion, scale);
  w.train_speed = in.train_speed;
  w.friction_torque_demand = in.friction_torque_demand;
  w.dynamic_torque_demand = in.dynamic_torque_demand;
  w.angular_speed = s.angular_speed;
  w.friction_torque = s.friction_torque;
  w.creepage = s.creepage;
  w.creepage_before = s.creepage_before;
  return w;
}

inline WheelsetLanes<double> wheelset_lanes(const WheelsetModel& m, const WheelsetInputs& in,
                                            const WheelsetState& s) noexcept {
  const double wheel_load = m.wheel_load * in.load_ratio;
  PolachScale scale = m.polach;
  double temperature_scale = m.temperature_scale;
  if (in.load_ratio != 1.0) {
    const double factor = std::cbrt(in.load_ratio);
    ContactGeometry geometry = m.geometry;
    geometry.a *= factor;
    geometry.b *= factor;
    scale = polach_scale(geometry, m.shear_modulus, wheel_load);
    temperature_scale = contact_temperature_scale(m.thermal, geometry, wheel_load);
  }
  WheelsetLanes<double> w = wheelset_step_lanes(in, s, scale);
  w.wheel_load = wheel_load;
  w.temperature_scale = temperature_scale;
  w.radius = m.wheel.radius;
  w.inertia = m.wheel.inertia;
  w.min_reference_speed = m.min_reference_speed;
  w.temperature_cap = m.thermal.cap;
  w.apply_decay = m.friction_brake_decay.apply;
  w.release_decay = m.friction_brake_decay.release;
  return w;
}

template <class D>
[[gnu::always_inline]] inline BasicWheelsetOutputs<D> wheelset_step(WheelsetLanes<D>& w, PolachKernel kernel, double dt,
                                                                    double creepage_tolerance) noexcept {
  using lanes::select;
  // §2.7: brake-cylinder torque follows the (already delayed) demand through the lag.
  w.friction_torque = friction_brake_lag(w.apply_decay, w.release_decay, w.friction_torque, w.friction_torque_demand);
  // §2.6: the dynamic brake follows its demand without delay.
  const D dynamic_torque = w.dynamic_torque_demand;
  const D total_torque = w.friction_torque + dynamic_torque;

  // §2.9 with §2.5: backward-Euler wheel update through the Polach contact,
  // started from the creepage extrapolated from the last two steps.
  const D predicted = 2.0 * w.creepage - w.creepage_before;
  const WheelLanes<D> wheel{w.radius,      w.inertia,       w.min_reference_speed, w.polach,
                            w.train_speed, w.angular_speed, total_torque,          predicted};
  const BasicWheelStep<D> step = wheel_update(wheel, 2, kernel, dt, creepage_tolerance);
  w.angular_speed = step.angular_speed;
  w.creepage_before = w.creepage;
  w.creepage = step.creepage;

  BasicWheelsetOutputs<D> out;
  out.wheel_rail_force = step.wheel_rail_force;
  out.creepage = step.creepage;
  out.adhesion = step.wheel_rail_force / (2.0 * w.wheel_load);
  out.friction_coefficient = step.friction_coefficient;
  out.locked = step.locked;
  // When the wheel is held, the transmitted torque is shared in proportion to demand.
  // Turning, it transmits the whole demand (step.brake_torque is total_torque).
  const D zero = lanes::broadcast<D>(0.0);
  const D one = lanes::broadcast<D>(1.0);
  const auto braked = total_torque > 0.0;
  const D transmitted_fraction =
      select(braked, select(step.locked, step.brake_torque / select(braked, total_torque, one), one), zero);
  out.friction_torque = w.friction_torque * transmitted_fraction;
  out.dynamic_torque = dynamic_torque * transmitted_fraction;
  // §3.9, eq. (14): heating by the adhesion actually transmitted (docs/model.md).
  out.temperature_rise = contact_temperature(w.temperature_scale, w.temperature_cap, lanes::abs(out.adhesion),
                                             w.train_speed, step.creepage);
  return out;
}

// What the step advanced, and its force, back into the state of the
// wheelset in lane i.
template <class D>
[[gnu::always_inline]] inline void store_state(const WheelsetLanes<D>& w, const BasicWheelsetOutputs<D>& out,
                                               std::size_t i, WheelsetState& s) noexcept {
  s.angular_speed = lanes::get(w.angular_speed, i);
  s.friction_torque = lanes::get(w.friction_torque, i);
  s.creepage = lanes::get(w.creepage, i);
  s.creepage_before = lanes::get(w.creepage_before, i);
  s.wheel_rail_force = lanes::get(out.wheel_rail_force, i);
}

inline WheelsetOutputs wheelset_step(const WheelsetModel& m, const WheelsetInputs& in, double dt, WheelsetState& s,
                                     PolachKernel kernel, double creepage_tolerance) noexcept {
  WheelsetLanes<double> w = wheelset_lanes(m, in, s);
  const WheelsetOutputs out = wheelset_step(w, kernel, dt, creepage_tolerance);
  store_state(w, out, 0, s);
  return out;
}

}  // namespace labrador
