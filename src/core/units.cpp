// core/units.cpp — "<number> <unit>" → SI, and the unit tables behind it.
//
// Each dimension has one table of exact unit strings with the factor to SI,
// written as numerator/denominator so that decimal submultiples ("500 ms",
// "36 km/h") divide by an exact integer and come out correctly rounded. The
// tables are constexpr: the module has no mutable state and allocates only
// while building a result's error message or normalising the unit string.
#include "core/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <system_error>

#include "core/constants.hpp"
#include "core/excerpt.hpp"

namespace labrador {
namespace {

// One accepted unit string: SI value = number · numerator / denominator + offset
// (the offset is non-zero only for an absolute temperature in °C).
struct Unit {
  std::string_view symbol;
  double numerator = 1.0;
  double denominator = 1.0;
  double offset = 0.0;
};

constexpr double mph = 0.44704;  // m/s, exact by definition (1609.344 m / 3600 s)

// The first entry of every table is the SI unit, as si_unit() spells it.
constexpr Unit length_units[] = {
    {"m", 1.0, 1.0},     {"km", 1000.0, 1.0}, {"mm", 1.0, 1000.0},   {"cm", 1.0, 100.0},
    {"ft", 0.3048, 1.0}, {"yd", 0.9144, 1.0}, {"mi", 1609.344, 1.0}, {"ch", 20.1168, 1.0},
};
constexpr Unit mass_units[] = {
    {"kg", 1.0, 1.0}, {"t", 1000.0, 1.0}, {"tonne", 1000.0, 1.0}, {"tonnes", 1000.0, 1.0}, {"g", 1.0, 1000.0},
};
constexpr Unit time_units[] = {
    {"s", 1.0, 1.0},
    {"ms", 1.0, 1000.0},
    {"min", 60.0, 1.0},
    {"h", 3600.0, 1.0},
};
constexpr Unit speed_units[] = {
    {"m/s", 1.0, 1.0}, {"km/h", 1000.0, 3600.0}, {"kph", 1000.0, 3600.0}, {"mph", mph, 1.0}, {"kn", 1852.0, 3600.0},
};
// "%g" is the paper's brake demand in percent of standard gravity (§3.5).
constexpr Unit acceleration_units[] = {
    {"m/s²", 1.0, 1.0},
    {"m/s2", 1.0, 1.0},
    {"%g", standard_gravity, 100.0},
    {"g", standard_gravity, 1.0},
};
constexpr Unit force_units[] = {
    {"N", 1.0, 1.0},
    {"kN", 1000.0, 1.0},
    {"MN", 1.0e6, 1.0},
};
// Davis B (eq. 12). 1 kN/(km/h) = 1000 N / (1/3.6 m/s) = 3600 N/(m/s).
constexpr Unit force_per_speed_units[] = {
    {"N/(m/s)", 1.0, 1.0},    {"N s/m", 1.0, 1.0},       {"kN/(km/h)", 3600.0, 1.0},
    {"N/(km/h)", 36.0, 10.0}, {"kN/(m/s)", 1000.0, 1.0}, {"kN/mph", 1000.0, mph},
};
// Davis C (eq. 12). 1 kN/(km/h)² = 1000 N · 3.6² s²/m² = 12960 N/(m/s)².
constexpr Unit force_per_speed_squared_units[] = {
    {"N/(m/s)²", 1.0, 1.0},        {"N/(m/s)2", 1.0, 1.0},       {"N s²/m²", 1.0, 1.0},
    {"N s2/m2", 1.0, 1.0},         {"kN/(km/h)²", 12960.0, 1.0}, {"kN/(km/h)2", 12960.0, 1.0},
    {"N/(km/h)²", 1296.0, 100.0},  {"N/(km/h)2", 1296.0, 100.0}, {"kN/mph²", 1000.0, mph* mph},
    {"kN/mph2", 1000.0, mph* mph},
};
constexpr Unit moment_of_inertia_units[] = {
    {"kg·m²", 1.0, 1.0}, {"kg·m2", 1.0, 1.0}, {"kg m²", 1.0, 1.0},
    {"kg m2", 1.0, 1.0}, {"kg*m2", 1.0, 1.0}, {"kgm2", 1.0, 1.0},
};
constexpr Unit pressure_units[] = {
    {"Pa", 1.0, 1.0},    {"kPa", 1.0e3, 1.0},   {"MPa", 1.0e6, 1.0},   {"GPa", 1.0e9, 1.0},
    {"bar", 1.0e5, 1.0}, {"N/mm²", 1.0e6, 1.0}, {"N/mm2", 1.0e6, 1.0},
};
// A temperature difference: one degree Celsius is one kelvin, no offset.
constexpr Unit temperature_difference_units[] = {
    {"K", 1.0, 1.0},
    {"°C", 1.0, 1.0},
    {"degC", 1.0, 1.0},
};
// An absolute temperature: 0 °C is 273.15 K (the definition of the kelvin scale).
constexpr Unit temperature_units[] = {
    {"K", 1.0, 1.0, 0.0},
    {"°C", 1.0, 1.0, 273.15},
    {"degC", 1.0, 1.0, 273.15},
};
// Gradient suffixes; "1 in N", the bare number and "rising"/"falling" are
// grammar, handled in parse_gradient.
constexpr Unit gradient_units[] = {
    {"%", 1.0, 100.0},
    {"‰", 1.0, 1000.0},
    {"permille", 1.0, 1000.0},
};
// Polach B (eq. 8).
constexpr Unit inverse_speed_units[] = {
    {"s/m", 1.0, 1.0},
    {"h/km", 3600.0, 1000.0},
};
constexpr Unit mass_rate_units[] = {
    {"kg/s", 1.0, 1.0},
    {"kg/min", 1.0, 60.0},
    {"kg/h", 1.0, 3600.0},
    {"g/s", 1.0, 1000.0},
};
constexpr Unit thermal_conductivity_units[] = {
    {"W/(m·K)", 1.0, 1.0}, {"W/(m K)", 1.0, 1.0}, {"W/m/K", 1.0, 1.0}, {"W/(m·°C)", 1.0, 1.0}, {"W/(m °C)", 1.0, 1.0},
};
constexpr Unit thermal_diffusivity_units[] = {
    {"m²/s", 1.0, 1.0},
    {"m2/s", 1.0, 1.0},
    {"mm²/s", 1.0, 1.0e6},
    {"mm2/s", 1.0, 1.0e6},
};
constexpr Unit frequency_units[] = {
    {"Hz", 1.0, 1.0},
    {"kHz", 1000.0, 1.0},
    {"1/s", 1.0, 1.0},
};
constexpr Unit linear_density_units[] = {
    {"kg/m", 1.0, 1.0},
    {"g/m", 1.0, 1000.0},
};
constexpr Unit volume_units[] = {
    {"m³", 1.0, 1.0}, {"m3", 1.0, 1.0}, {"L", 1.0, 1000.0}, {"l", 1.0, 1000.0}, {"litre", 1.0, 1000.0},
};
constexpr Unit pressure_rate_units[] = {
    {"Pa/s", 1.0, 1.0},
    {"kPa/s", 1.0e3, 1.0},
    {"bar/s", 1.0e5, 1.0},
};
constexpr Unit jerk_units[] = {
    {"m/s³", 1.0, 1.0},
    {"m/s3", 1.0, 1.0},
};
constexpr Unit dimensionless_units[] = {
    {"%", 1.0, 100.0},
};

// Every dimension, for finding which one a misplaced unit belongs to.
// (The static_assert after the list guards against one added to the enum.)
constexpr Dimension dimension_list[] = {
    Dimension::dimensionless,
    Dimension::length,
    Dimension::mass,
    Dimension::time,
    Dimension::speed,
    Dimension::acceleration,
    Dimension::force,
    Dimension::force_per_speed,
    Dimension::force_per_speed_squared,
    Dimension::moment_of_inertia,
    Dimension::pressure,
    Dimension::temperature_difference,
    Dimension::temperature,
    Dimension::gradient,
    Dimension::inverse_speed,
    Dimension::mass_rate,
    Dimension::thermal_conductivity,
    Dimension::thermal_diffusivity,
    Dimension::frequency,
    Dimension::linear_density,
    Dimension::volume,
    Dimension::pressure_rate,
    Dimension::jerk,
};
static_assert(std::size(dimension_list) == static_cast<std::size_t>(Dimension::jerk) + 1);

// The symbols of a table, for accepted_units().
template <std::size_t N>
consteval std::array<std::string_view, N> symbols_of(const Unit (&units)[N]) {
  std::array<std::string_view, N> symbols{};
  for (std::size_t i = 0; i < N; ++i) symbols[i] = units[i].symbol;
  return symbols;
}

constexpr auto length_symbols = symbols_of(length_units);
constexpr auto mass_symbols = symbols_of(mass_units);
constexpr auto time_symbols = symbols_of(time_units);
constexpr auto speed_symbols = symbols_of(speed_units);
constexpr auto acceleration_symbols = symbols_of(acceleration_units);
constexpr auto force_symbols = symbols_of(force_units);
constexpr auto force_per_speed_symbols = symbols_of(force_per_speed_units);
constexpr auto force_per_speed_squared_symbols = symbols_of(force_per_speed_squared_units);
constexpr auto moment_of_inertia_symbols = symbols_of(moment_of_inertia_units);
constexpr auto pressure_symbols = symbols_of(pressure_units);
constexpr auto temperature_difference_symbols = symbols_of(temperature_difference_units);
constexpr auto temperature_symbols = symbols_of(temperature_units);
constexpr auto inverse_speed_symbols = symbols_of(inverse_speed_units);
constexpr auto mass_rate_symbols = symbols_of(mass_rate_units);
constexpr auto thermal_conductivity_symbols = symbols_of(thermal_conductivity_units);
constexpr auto thermal_diffusivity_symbols = symbols_of(thermal_diffusivity_units);
constexpr auto frequency_symbols = symbols_of(frequency_units);
constexpr auto linear_density_symbols = symbols_of(linear_density_units);
constexpr auto volume_symbols = symbols_of(volume_units);
constexpr auto pressure_rate_symbols = symbols_of(pressure_rate_units);
constexpr auto jerk_symbols = symbols_of(jerk_units);
// "1" stands for a bare number; "1 in N" for the ratio form.
constexpr std::string_view dimensionless_symbols[] = {"1", "%"};
constexpr std::string_view gradient_symbols[] = {"1", "%", "‰", "permille", "1 in N"};

constexpr std::string_view bare_number = "1";

// The longest quantity text read: "0.00025 kN/(km/h)2" is 18 bytes.
constexpr std::size_t max_quantity_text = 100;

std::span<const Unit> units_of(Dimension dim) noexcept {
  switch (dim) {
    case Dimension::dimensionless:
      return dimensionless_units;
    case Dimension::length:
      return length_units;
    case Dimension::mass:
      return mass_units;
    case Dimension::time:
      return time_units;
    case Dimension::speed:
      return speed_units;
    case Dimension::acceleration:
      return acceleration_units;
    case Dimension::force:
      return force_units;
    case Dimension::force_per_speed:
      return force_per_speed_units;
    case Dimension::force_per_speed_squared:
      return force_per_speed_squared_units;
    case Dimension::moment_of_inertia:
      return moment_of_inertia_units;
    case Dimension::pressure:
      return pressure_units;
    case Dimension::temperature_difference:
      return temperature_difference_units;
    case Dimension::temperature:
      return temperature_units;
    case Dimension::gradient:
      return gradient_units;
    case Dimension::inverse_speed:
      return inverse_speed_units;
    case Dimension::mass_rate:
      return mass_rate_units;
    case Dimension::thermal_conductivity:
      return thermal_conductivity_units;
    case Dimension::thermal_diffusivity:
      return thermal_diffusivity_units;
    case Dimension::frequency:
      return frequency_units;
    case Dimension::linear_density:
      return linear_density_units;
    case Dimension::volume:
      return volume_units;
    case Dimension::pressure_rate:
      return pressure_rate_units;
    case Dimension::jerk:
      return jerk_units;
  }
  return {};
}

const Unit* find_unit(std::span<const Unit> units, std::string_view symbol) noexcept {
  for (const Unit& unit : units) {
    if (unit.symbol == symbol) return &unit;
  }
  return nullptr;
}

bool is_space(char c) noexcept { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Trims and collapses each internal run of whitespace to one space, so that
// "kN / (km/h)" stays wrong but "N  s/m" matches "N s/m".
std::string collapse_whitespace(std::string_view s) {
  s = trim(s);
  std::string out;
  out.reserve(s.size());
  bool in_space = false;
  for (char c : s) {
    if (is_space(c)) {
      in_space = true;
      continue;
    }
    if (in_space) out.push_back(' ');
    in_space = false;
    out.push_back(c);
  }
  return out;
}

// Joins the parts of an error message. Appending, rather than chaining
// `"literal" + std::string`, also keeps clear of GCC 12's false -Wrestrict
// warning on that operator+ at -O3 (GCC bug 105329).
std::string message(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view part : parts) out += part;
  return out;
}

// "a speed", "an acceleration".
std::string with_article(Dimension dim) {
  const std::string_view name = dimension_name(dim);
  const bool vowel = !name.empty() && std::string_view("aeiou").find(name.front()) != std::string_view::npos;
  std::string out = vowel ? "an " : "a ";
  out += name;
  return out;
}

// A valid quantity of `dim`, for "e.g." in messages.
std::string example_of(Dimension dim) {
  switch (dim) {
    case Dimension::dimensionless:
      return "\"0.5\"";
    case Dimension::gradient:
      return "\"1 in 70 falling\"";
    default:
      break;
  }
  std::string out = "\"1 ";
  out += si_unit(dim);
  out += '"';
  return out;
}

// "one of: m/s, km/h, kph, mph, kn", naming the bare-number and gradient forms.
std::string expected_units(Dimension dim) {
  std::span<const std::string_view> symbols = accepted_units(dim);
  std::string out;
  if (!symbols.empty() && symbols.front() == bare_number) {
    out = "a bare number or ";
    symbols = symbols.subspan(1);
  }
  out += "one of: ";
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    if (i > 0) out += ", ";
    out += symbols[i];
  }
  if (dim == Dimension::gradient) out += ", optionally followed by \"rising\" or \"falling\"";
  return out;
}

[[noreturn]] void throw_unreadable_number(std::string_view text, Dimension dim) {
  const bool unit_optional = dim == Dimension::dimensionless || dim == Dimension::gradient;
  throw UnitError(
      message({"cannot read a number in \"", text, "\"; expected a number", unit_optional ? "" : " and a unit", " for ",
               with_article(dim), ", e.g. ", example_of(dim)}));
}

// The leading number of `s` (optional sign, digits, point, exponent).
struct Number {
  double value = 0.0;
  std::string_view rest;  // what follows the number, untrimmed
  std::errc error{};      // invalid_argument: no number; result_out_of_range
};

Number read_number(std::string_view s) noexcept {
  const char* first = s.data();
  const char* const last = s.data() + s.size();
  // std::from_chars takes "-" but not "+"; "+-1" is still rejected below.
  if (first != last && *first == '+') {
    ++first;
    if (first != last && (*first == '+' || *first == '-')) return {0.0, s, std::errc::invalid_argument};
  }
  Number number;
  const auto [end, error] = std::from_chars(first, last, number.value);
  number.error = error;
  number.rest = s.substr(static_cast<std::size_t>(end - s.data()));
  return number;
}

// Reads the leading number of `text` or throws saying why it cannot.
Number read_leading_number(std::string_view text, Dimension dim) {
  const Number number = read_number(text);
  if (number.error == std::errc::result_out_of_range) {
    throw UnitError(message({"the number in \"", text, "\" is out of range"}));
  }
  if (number.error != std::errc{}) {
    throw_unreadable_number(text, dim);
  }
  if (!std::isfinite(number.value)) {
    throw UnitError(
        message({"the number in \"", text, "\" is not finite; expected a finite number, e.g. ", example_of(dim)}));
  }
  return number;
}

// `unit` is not in the table of `dim`: say whether it belongs to another
// dimension, or whether the number itself was malformed ("1.5.3 m").
[[noreturn]] void throw_unknown_unit(std::string_view unit, std::string_view text, Dimension dim,
                                     bool glued_to_number) {
  if (glued_to_number && std::string_view("0123456789.+-").find(unit.front()) != std::string_view::npos) {
    throw_unreadable_number(text, dim);
  }
  std::string others;
  for (Dimension other : dimension_list) {
    if (other == dim || find_unit(units_of(other), unit) == nullptr) continue;
    if (!others.empty()) others += " or ";
    others += with_article(other);
  }
  if (!others.empty()) {
    throw UnitError(message({"unit \"", unit, "\" in \"", text, "\" is ", others, ", expected ", with_article(dim),
                             " (", expected_units(dim), ")"}));
  }
  throw UnitError(message(
      {"unknown unit \"", unit, "\" in \"", text, "\" for ", with_article(dim), "; expected ", expected_units(dim)}));
}

bool strip_word_suffix(std::string& unit, std::string_view word) {
  if (unit == word) {
    unit.clear();
    return true;
  }
  if (unit.size() > word.size() && unit.ends_with(word) && unit[unit.size() - word.size() - 1] == ' ') {
    unit.resize(unit.size() - word.size() - 1);
    return true;
  }
  return false;
}

// Gradient grammar: <X> [% | ‰ | permille | in <N>] [rising | falling].
// "X in N" is X/N with N > 0; "falling" negates. A negative number together
// with a direction word is rejected: "-1 % falling" is more likely a slip
// than a deliberate double negative.
double parse_gradient(double value, std::string unit, std::string_view text, bool glued_to_number) {
  double direction = 1.0;
  const bool falling = strip_word_suffix(unit, "falling");
  const bool rising = !falling && strip_word_suffix(unit, "rising");
  if (falling) direction = -1.0;
  if ((falling || rising) && std::signbit(value)) {
    throw UnitError(message({"gradient \"", text, "\" has both a minus sign and \"", falling ? "falling" : "rising",
                             "\"; give one, e.g. \"1 in 70 falling\" or \"-1 in 70\""}));
  }

  if (unit.empty()) return direction * value;
  if (const Unit* u = find_unit(gradient_units, unit)) return direction * value * u->numerator / u->denominator;

  // "1 in N": "in" followed by the positive number N and nothing else.
  const std::string_view ratio = unit;
  if (ratio.starts_with("in") && (ratio.size() == 2 || ratio[2] == ' ' || ratio[2] == '.' ||
                                  (ratio[2] >= '0' && ratio[2] <= '9') || ratio[2] == '+' || ratio[2] == '-')) {
    const std::string_view n_text = trim(ratio.substr(2));
    const Number n = read_number(n_text);
    if (n.error != std::errc{} || !trim(n.rest).empty() || !std::isfinite(n.value)) {
      throw UnitError(message({"cannot read N in gradient \"", text,
                               "\"; expected \"X in N\" with a positive number N, e.g. \"1 in 70\""}));
    }
    if (!(n.value > 0.0)) {
      throw UnitError(message({"N must be positive in gradient \"", text, "\"; expected e.g. \"1 in 70\""}));
    }
    return direction * value / n.value;
  }
  throw_unknown_unit(unit, text, Dimension::gradient, glued_to_number);
}

}  // namespace

double parse_quantity(std::string_view input, Dimension dim) {
  const std::string_view text = trim(input);
  // Messages below quote the text (some twice): a long one is refused first,
  // quoted only in part, so that no message grows with the input.
  if (text.size() > max_quantity_text) {
    throw UnitError(message({"\"", excerpt(text), "\" is too long for a quantity (", std::to_string(text.size()),
                             " bytes; at most ", std::to_string(max_quantity_text), ")"}));
  }
  const Number number = read_leading_number(text, dim);
  const bool glued = !number.rest.empty() && !is_space(number.rest.front());
  const std::string unit = collapse_whitespace(number.rest);

  double si = 0.0;
  if (dim == Dimension::gradient) {
    si = parse_gradient(number.value, unit, text, glued);
  } else if (unit.empty()) {
    if (dim != Dimension::dimensionless) {
      throw UnitError(message({"missing unit in \"", text, "\": expected a unit for ", with_article(dim), ", e.g. \"",
                               text, " ", si_unit(dim), "\"; ", expected_units(dim)}));
    }
    si = number.value;
  } else if (const Unit* u = find_unit(units_of(dim), unit)) {
    si = number.value * u->numerator / u->denominator + u->offset;
  } else {
    throw_unknown_unit(unit, text, dim, glued);
  }

  // A finite number can still overflow in conversion ("1e308 km").
  if (!std::isfinite(si)) throw UnitError(message({"the value of \"", text, "\" is out of range in SI"}));
  return si;
}

std::string_view si_unit(Dimension dim) noexcept {
  switch (dim) {
    case Dimension::dimensionless:
      return "1";
    case Dimension::length:
      return "m";
    case Dimension::mass:
      return "kg";
    case Dimension::time:
      return "s";
    case Dimension::speed:
      return "m/s";
    case Dimension::acceleration:
      return "m/s²";
    case Dimension::force:
      return "N";
    case Dimension::force_per_speed:
      return "N/(m/s)";
    case Dimension::force_per_speed_squared:
      return "N/(m/s)²";
    case Dimension::moment_of_inertia:
      return "kg·m²";
    case Dimension::pressure:
      return "Pa";
    case Dimension::temperature_difference:
      return "K";
    case Dimension::temperature:
      return "K";
    case Dimension::gradient:
      return "1";
    case Dimension::inverse_speed:
      return "s/m";
    case Dimension::mass_rate:
      return "kg/s";
    case Dimension::thermal_conductivity:
      return "W/(m·K)";
    case Dimension::thermal_diffusivity:
      return "m²/s";
    case Dimension::frequency:
      return "Hz";
    case Dimension::linear_density:
      return "kg/m";
    case Dimension::volume:
      return "m³";
    case Dimension::pressure_rate:
      return "Pa/s";
    case Dimension::jerk:
      return "m/s³";
  }
  return "?";
}

std::string_view dimension_name(Dimension dim) noexcept {
  switch (dim) {
    case Dimension::dimensionless:
      return "dimensionless number";
    case Dimension::length:
      return "length";
    case Dimension::mass:
      return "mass";
    case Dimension::time:
      return "time";
    case Dimension::speed:
      return "speed";
    case Dimension::acceleration:
      return "acceleration";
    case Dimension::force:
      return "force";
    case Dimension::force_per_speed:
      return "force per speed";
    case Dimension::force_per_speed_squared:
      return "force per speed squared";
    case Dimension::moment_of_inertia:
      return "moment of inertia";
    case Dimension::pressure:
      return "pressure";
    case Dimension::temperature_difference:
      return "temperature difference";
    case Dimension::temperature:
      return "temperature";
    case Dimension::gradient:
      return "gradient";
    case Dimension::inverse_speed:
      return "inverse speed";
    case Dimension::mass_rate:
      return "mass rate";
    case Dimension::thermal_conductivity:
      return "thermal conductivity";
    case Dimension::thermal_diffusivity:
      return "thermal diffusivity";
    case Dimension::frequency:
      return "frequency";
    case Dimension::linear_density:
      return "mass per length";
    case Dimension::volume:
      return "volume";
    case Dimension::pressure_rate:
      return "pressure rate";
    case Dimension::jerk:
      return "jerk";
  }
  return "unknown dimension";
}

std::span<const Dimension> all_dimensions() noexcept { return dimension_list; }

std::span<const std::string_view> accepted_units(Dimension dim) noexcept {
  switch (dim) {
    case Dimension::dimensionless:
      return dimensionless_symbols;
    case Dimension::length:
      return length_symbols;
    case Dimension::mass:
      return mass_symbols;
    case Dimension::time:
      return time_symbols;
    case Dimension::speed:
      return speed_symbols;
    case Dimension::acceleration:
      return acceleration_symbols;
    case Dimension::force:
      return force_symbols;
    case Dimension::force_per_speed:
      return force_per_speed_symbols;
    case Dimension::force_per_speed_squared:
      return force_per_speed_squared_symbols;
    case Dimension::moment_of_inertia:
      return moment_of_inertia_symbols;
    case Dimension::pressure:
      return pressure_symbols;
    case Dimension::temperature_difference:
      return temperature_difference_symbols;
    case Dimension::temperature:
      return temperature_symbols;
    case Dimension::gradient:
      return gradient_symbols;
    case Dimension::inverse_speed:
      return inverse_speed_symbols;
    case Dimension::mass_rate:
      return mass_rate_symbols;
    case Dimension::thermal_conductivity:
      return thermal_conductivity_symbols;
    case Dimension::thermal_diffusivity:
      return thermal_diffusivity_symbols;
    case Dimension::frequency:
      return frequency_symbols;
    case Dimension::linear_density:
      return linear_density_symbols;
    case Dimension::volume:
      return volume_symbols;
    case Dimension::pressure_rate:
      return pressure_rate_symbols;
    case Dimension::jerk:
      return jerk_symbols;
  }
  return {};
}

}  // namespace labrador
