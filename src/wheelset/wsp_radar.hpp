// wheelset/wsp_radar.hpp — a Doppler radar ground-speed sensor as the WSP's
// train speed reference (`wsp.reference = "radar"`, docs/wsp.md §2.6).
//
// The paper's WSP knows the train speed perfectly (§3.6); a WSP judging the
// slide from its wheels alone is blind when every wheel slides at once. A
// radar looking at the track measures the ground speed without the wheels,
// with its own errors, modelled here:
//   reading = (1 + bias) · ẋ(t − latency) + noise · N(0, 1),
// taken every `update_period` and held in between; ẋ(t − τ) ≈ ẋ − ẍ·τ from
// the last step's acceleration (a braking train's speed is smooth over tens
// of ms, so first order is enough and no history is kept). Below `min_speed`
// the Doppler shift is too small to measure and the radar drops out: the
// reference falls back to the wheels' estimate (wsp.hpp) until the stop.
// The noise is a deterministic Gaussian sequence from `seed` and the
// vehicle's index, so a run is repeatable. The reference's deceleration,
// which the library's controllers compare the wheels' with (docs/wsp.md §3),
// is the readings' rate of change through a first-order filter of
// `rate_time`: differenced readings would turn 0.05 m/s of noise every 20 ms
// into several m/s² — the hold threshold — so a WSP must filter them.
//
// Inputs: train speed ẋ [m/s] and acceleration ẍ [m/s²], the step dt [s].
// Output: the reading [m/s], whether it is valid, and its filtered rate [m/s²].
#pragma once

#include <cmath>
#include <cstdint>

#include "core/fields.hpp"
#include "core/ranges.hpp"

namespace labrador {

struct RadarParams {
  bool operator==(const RadarParams&) const = default;
  double bias = 0.0;             // scale error of the reading [1]
  double noise = 0.05;           // standard deviation of each reading [m/s]
  double update_period = 0.02;   // a new reading every [s]
  double latency = 0.05;         // age of the speed a reading gives [s]
  double min_speed = 1.0 / 3.6;  // no reading below [m/s]
  double rate_time = 0.5;        // time constant of the filtered rate of the readings [s]
  int seed = 1;
};

template <class V>
void visit(V& v, RadarParams& p) {
  v.quantity(p.bias,
             {"bias", Dimension::dimensionless, "Scale error of the radar's reading (mounting angle, calibration)",
              "user; 24 GHz Doppler radars measure the ground speed to about 1 % (Schubert, Heide, Mágori, MIOP "
              "1995): 0 for a calibrated radar"},
             between(-0.1, 0.1, "a few % at most"));
  v.quantity(p.noise,
             {"noise", Dimension::speed, "Standard deviation of each reading",
              "estimate: 3σ = 0.54 km/h, against a 0.47 km/h peak error up to 130 km/h (Reissland et al., IEEE "
              "Microwave Magazine 2023)"},
             between(0.0, 5.0, "m/s: tenths of a km/h for a working radar"));
  v.quantity(p.update_period,
             {"update_period", Dimension::time, "A new reading every", "estimate: radar processors give 10–100 Hz"},
             between(1e-4, 1.0, "a period of ms to 1 s"));
  v.quantity(
      p.latency,
      {"latency", Dimension::time, "Age of the speed a reading gives (signal processing and filtering)", "estimate"},
      between(0.0, 1.0, "up to 1 s"));
  v.quantity(p.min_speed,
             {"min_speed", Dimension::speed, "Below this the radar gives no reading (too small a Doppler shift)",
              "estimate: 0.8 km/h for a Delta DRS1000 (GMH Engineering, application note 1003)"},
             between(0.0, 10.0, "a few km/h at most"));
  v.quantity(p.rate_time,
             {"rate_time", Dimension::time,
              "Time constant of the filter on the readings' rate (the reference's deceleration)", "estimate"},
             between(1e-3, 10.0, "ms to s"));
  v.integer(p.seed,
            {"seed", Dimension::dimensionless, "Seed of the reading's noise (with the vehicle's index)", "user"}, 0,
            2147483647);
}

struct RadarState {
  double reading = 0.0;       // [m/s]
  double rate = 0.0;          // filtered rate of change of the readings [m/s²]
  double since_update = 0.0;  // [s]
  bool valid = false;         // above min_speed at the last reading
  std::uint64_t random = 0;   // splitmix64 state of the noise
};

// The radar at the start of a run at `speed`, for vehicle `vehicle`.
[[nodiscard]] inline RadarState initial_radar(const RadarParams& p, double speed, std::size_t vehicle) noexcept {
  RadarState s;
  s.reading = (1.0 + p.bias) * speed;
  s.valid = speed >= p.min_speed;
  s.random = static_cast<std::uint64_t>(p.seed) * 0x9E3779B97F4A7C15ull ^ (vehicle + 1) * 0xD1B54A32D192ED03ull;
  return s;
}

namespace radar_detail {
// splitmix64 (Steele, Lea, Flood 2014): a uniform in (0, 1) from 53 bits.
inline double uniform(std::uint64_t& x) noexcept {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;
}
}  // namespace radar_detail

// One step: a new reading when update_period has passed since the last one.
inline void radar_update(const RadarParams& p, double speed, double acceleration, double dt, RadarState& s) noexcept {
  s.since_update += dt;
  if (s.since_update < p.update_period * (1.0 - 1e-9)) return;
  s.since_update = 0.0;
  const double delayed = speed - acceleration * p.latency;  // ẋ(t − τ), first order
  s.valid = delayed >= p.min_speed;
  // Box–Muller: one normal deviate from two uniforms.
  const double u1 = radar_detail::uniform(s.random);
  const double u2 = radar_detail::uniform(s.random);
  const double normal = std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  const double reading = (1.0 + p.bias) * delayed + p.noise * normal;
  // The rate through a first-order lag of rate_time, stepped once per reading.
  const double raw_rate = (reading - s.reading) / p.update_period;
  s.rate += (raw_rate - s.rate) * (1.0 - std::exp(-p.update_period / p.rate_time));
  s.reading = reading;
}

}  // namespace labrador
