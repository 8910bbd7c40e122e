// core/units.hpp — quantities at the edges: "90 mph", "9 %g", "1 in 70" → SI.
//
// Inside labrador every quantity is SI. Scenario files may give a quantity as a
// bare number (taken as SI) or as a string "<number> <unit>" in the units
// engineers think in; this module turns such a string into SI for one
// dimension and names the accepted units when it cannot.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace labrador {

// Every physical dimension a parameter may have. The SI unit of each is what
// the model uses internally and what the resolved scenario echo writes.
enum class Dimension {
  dimensionless,            // 1
  length,                   // m
  mass,                     // kg
  time,                     // s
  speed,                    // m/s
  acceleration,             // m/s²  ("%g" accepted: brake demand, §3.5)
  force,                    // N
  force_per_speed,          // N/(m/s)   (Davis B, eq. 12)
  force_per_speed_squared,  // N/(m/s)²  (Davis C, eq. 12)
  moment_of_inertia,        // kg·m²
  pressure,                 // Pa (also elastic and shear moduli)
  temperature_difference,   // K (a difference, so °C is the same size)
  temperature,              // K absolute ("°C" accepted: 0 °C = 273.15 K)
  gradient,                 // 1 (rise per unit length; positive = rising in the direction of travel)
  inverse_speed,            // s/m   (Polach B, eq. 8)
  mass_rate,                // kg/s  (sand rate, §3.7)
  thermal_conductivity,     // W/(m·K)
  thermal_diffusivity,      // m²/s
  frequency,                // Hz
  linear_density,           // kg/m  (sand per metre of track, §2.1 item 4)
  volume,                   // m³    (brake cylinders and reservoirs, docs/wsp.md)
  pressure_rate,            // Pa/s  (brake-cylinder fill and exhaust rates, docs/wsp.md)
  jerk,                     // m/s³  (rate of change of a deceleration, docs/wsp.md §3.2)
};

// A unit string that is not understood, or a number that cannot be read.
class UnitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses "<number> <unit>" for `dim` and returns the value in SI.
//
// The number is read as std::from_chars does (sign, digits, point, exponent;
// a leading "+" is also taken) and must be finite. Whitespace around the text
// is ignored, the space between number and unit is optional ("90mph", "9%g"),
// and internal runs of whitespace in the unit count as one space. Units match
// accepted_units(dim) exactly, case included ("MN" is not "mN").
// A bare number without a unit is accepted only for dimensionless ("0.5") and
// gradient ("0.01"); dimensionless also takes "%".
// Gradients also accept "X in N" (X/N, N > 0), "X %" and "X ‰" or
// "X permille", each optionally followed by "rising" (as given) or "falling"
// (negated); a minus sign together with "rising"/"falling" is rejected.
// Throws UnitError saying what was wrong and naming the accepted units; a unit
// of another dimension is reported as such ("mph" is a speed, not a length).
// A text longer than 100 bytes is refused, so that messages stay short.
double parse_quantity(std::string_view text, Dimension dim);

// The SI unit symbol of `dim`, as written in outputs and `labrador params`.
std::string_view si_unit(Dimension dim) noexcept;

// A short human name of `dim` ("speed", "mass", …) for error messages.
std::string_view dimension_name(Dimension dim) noexcept;

// Every dimension, in the order of the enum.
std::span<const Dimension> all_dimensions() noexcept;

// The unit strings parse_quantity accepts for `dim`, for help and errors. The
// first is always si_unit(dim); for dimensionless and gradient that is "1",
// standing for a bare number, and gradient lists its ratio form as "1 in N".
std::span<const std::string_view> accepted_units(Dimension dim) noexcept;

}  // namespace labrador
