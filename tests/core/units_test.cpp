// tests/core/units_test.cpp — parse_quantity against conversion factors from
// their definitions (NIST SP 811, ISO 80000), not against the program's output.
#include "core/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <iterator>
#include <set>
#include <string>
#include <string_view>

#include "core/constants.hpp"

namespace labrador {
namespace {

TEST(Units, EveryDimensionIsListedOnce) {
  const auto dims = all_dimensions();
  ASSERT_EQ(dims.size(), static_cast<std::size_t>(Dimension::jerk) + 1);
  for (std::size_t i = 0; i < dims.size(); ++i) EXPECT_EQ(static_cast<std::size_t>(dims[i]), i);
}

constexpr double rel = 1e-12;

void expect_si(std::string_view text, Dimension dim, double expected) {
  SCOPED_TRACE(std::string(text));
  double got = 0.0;
  try {
    got = parse_quantity(text, dim);
  } catch (const UnitError& e) {
    ADD_FAILURE() << "unexpected UnitError: " << e.what();
    return;
  }
  EXPECT_NEAR(got, expected, rel * std::abs(expected));
}

// The message of the UnitError that parsing `text` throws, or "" (and a failure).
std::string error_of(std::string_view text, Dimension dim) {
  try {
    const double value = parse_quantity(text, dim);
    ADD_FAILURE() << "\"" << text << "\" parsed to " << value << " instead of throwing UnitError";
  } catch (const UnitError& e) {
    return e.what();
  }
  return {};
}

void expect_error_mentions(std::string_view text, Dimension dim, std::initializer_list<std::string_view> parts) {
  const std::string message = error_of(text, dim);
  for (std::string_view part : parts) {
    EXPECT_NE(message.find(part), std::string::npos)
        << "error for \"" << text << "\" lacks \"" << part << "\": " << message;
  }
}

TEST(Units, Speed) {
  expect_si("90 mph", Dimension::speed, 40.2336);  // 1 mph = 0.44704 m/s exactly
  expect_si("145 km/h", Dimension::speed, 145.0 / 3.6);
  expect_si("145 kph", Dimension::speed, 145.0 / 3.6);
  expect_si("40 m/s", Dimension::speed, 40.0);
  expect_si("10 kn", Dimension::speed, 10.0 * 1852.0 / 3600.0);
  EXPECT_EQ(parse_quantity("36 km/h", Dimension::speed), 10.0);
}

TEST(Units, Acceleration) {
  expect_si("9 %g", Dimension::acceleration, 0.09 * 9.80665);  // 0.8825985
  expect_si("9%g", Dimension::acceleration, 0.8825985);
  expect_si("1 g", Dimension::acceleration, standard_gravity);
  expect_si("1.2 m/s²", Dimension::acceleration, 1.2);
  expect_si("1.2 m/s2", Dimension::acceleration, 1.2);
}

TEST(Units, LengthMassTime) {
  expect_si("38.5 t", Dimension::mass, 38500.0);
  expect_si("38.5 tonnes", Dimension::mass, 38500.0);
  expect_si("500 g", Dimension::mass, 0.5);
  expect_si("2 mi", Dimension::length, 3218.688);
  expect_si("1 ch", Dimension::length, 20.1168);
  expect_si("10 ft", Dimension::length, 3.048);
  expect_si("3 yd", Dimension::length, 2.7432);
  expect_si("1.5 km", Dimension::length, 1500.0);
  EXPECT_EQ(parse_quantity("500 ms", Dimension::time), 0.5);
  expect_si("2 min", Dimension::time, 120.0);
  expect_si("1.5 h", Dimension::time, 5400.0);
}

TEST(Units, Gradient) {
  expect_si("1 in 70", Dimension::gradient, 1.0 / 70.0);
  expect_si("1 in 70 falling", Dimension::gradient, -1.0 / 70.0);
  expect_si("1 in 70 rising", Dimension::gradient, 1.0 / 70.0);
  expect_si("2 in 100", Dimension::gradient, 0.02);
  expect_si("1in70", Dimension::gradient, 1.0 / 70.0);
  expect_si("5 ‰", Dimension::gradient, 0.005);
  expect_si("5‰", Dimension::gradient, 0.005);
  expect_si("5 permille", Dimension::gradient, 0.005);
  expect_si("5 ‰ falling", Dimension::gradient, -0.005);
  expect_si("-1 %", Dimension::gradient, -0.01);
  expect_si("1 % falling", Dimension::gradient, -0.01);
  expect_si("-1 in 70", Dimension::gradient, -1.0 / 70.0);
  expect_si("0.01", Dimension::gradient, 0.01);
  expect_si("0.01 falling", Dimension::gradient, -0.01);
  EXPECT_EQ(parse_quantity("0", Dimension::gradient), 0.0);
}

TEST(Units, Davis) {
  expect_si("0.02 kN/(km/h)", Dimension::force_per_speed, 72.0);
  expect_si("20 N/(km/h)", Dimension::force_per_speed, 72.0);
  expect_si("72 N s/m", Dimension::force_per_speed, 72.0);
  expect_si("1 kN/mph", Dimension::force_per_speed, 1000.0 / 0.44704);
  expect_si("0.00025 kN/(km/h)2", Dimension::force_per_speed_squared, 3.24);  // 0.25 · 3.6²
  expect_si("0.00025 kN/(km/h)²", Dimension::force_per_speed_squared, 3.24);
  expect_si("0.25 N/(km/h)2", Dimension::force_per_speed_squared, 3.24);
  expect_si("3.24 N s2/m2", Dimension::force_per_speed_squared, 3.24);
  expect_si("1 kN/mph2", Dimension::force_per_speed_squared, 1000.0 / (0.44704 * 0.44704));
}

TEST(Units, OtherDimensions) {
  expect_si("90 kg m2", Dimension::moment_of_inertia, 90.0);
  expect_si("90 kg·m²", Dimension::moment_of_inertia, 90.0);
  expect_si("90 kgm2", Dimension::moment_of_inertia, 90.0);
  expect_si("210 GPa", Dimension::pressure, 210e9);
  expect_si("5 bar", Dimension::pressure, 5e5);
  expect_si("1200 N/mm2", Dimension::pressure, 1.2e9);
  expect_si("100 L", Dimension::volume, 0.1);
  expect_si("0.25 m3", Dimension::volume, 0.25);
  expect_si("3 bar/s", Dimension::pressure_rate, 3e5);
  expect_si("50 m/s³", Dimension::jerk, 50.0);
  expect_si("50 m/s3", Dimension::jerk, 50.0);
  expect_si("1000 °C", Dimension::temperature_difference, 1000.0);
  expect_si("1000 degC", Dimension::temperature_difference, 1000.0);
  // An absolute temperature: °C is offset, a difference is not.
  expect_si("283.15 K", Dimension::temperature, 283.15);
  expect_si("10 °C", Dimension::temperature, 283.15);
  expect_si("-40 degC", Dimension::temperature, 233.15);
  expect_si("2 kg/min", Dimension::mass_rate, 2.0 / 60.0);
  expect_si("7.2 kg/h", Dimension::mass_rate, 0.002);
  expect_si("0.01 h/km", Dimension::inverse_speed, 0.036);
  expect_si("50 W/(m K)", Dimension::thermal_conductivity, 50.0);
  expect_si("50 W/m/K", Dimension::thermal_conductivity, 50.0);
  expect_si("14 mm²/s", Dimension::thermal_diffusivity, 14e-6);
  expect_si("2 kHz", Dimension::frequency, 2000.0);
  expect_si("1.5 g/m", Dimension::linear_density, 0.0015);
  expect_si("50 %", Dimension::dimensionless, 0.5);
  expect_si("0.35", Dimension::dimensionless, 0.35);
}

TEST(Units, NumberForms) {
  expect_si("+5 m", Dimension::length, 5.0);
  expect_si("-5 m", Dimension::length, -5.0);
  expect_si("1e3 m", Dimension::length, 1000.0);
  expect_si("2.5E-3 km", Dimension::length, 2.5);
  expect_si(".5 km", Dimension::length, 500.0);
  expect_si("5. km", Dimension::length, 5000.0);
}

TEST(Units, Whitespace) {
  expect_si("  90 mph  ", Dimension::speed, 40.2336);
  expect_si("\t90\tmph\n", Dimension::speed, 40.2336);
  expect_si("90mph", Dimension::speed, 40.2336);
  expect_si("90    mph", Dimension::speed, 40.2336);
  expect_si("72 N   s/m", Dimension::force_per_speed, 72.0);
  expect_si("90 kg \t m2", Dimension::moment_of_inertia, 90.0);
  expect_si("  1   in   70   falling ", Dimension::gradient, -1.0 / 70.0);
  expect_si(" 0.01 ", Dimension::gradient, 0.01);
}

TEST(UnitsError, UnknownUnitListsAccepted) {
  expect_error_mentions("30 mpg", Dimension::speed, {"\"mpg\"", "speed", "m/s, km/h, kph, mph, kn"});
  expect_error_mentions("1 furlong", Dimension::length, {"\"furlong\"", "length", "ch"});
  expect_error_mentions("1 in seventy", Dimension::gradient, {"1 in seventy", "1 in 70"});
  expect_error_mentions("2 steep", Dimension::gradient, {"\"steep\"", "permille", "falling"});
  expect_error_mentions("2 x", Dimension::dimensionless, {"\"x\"", "%"});
}

TEST(UnitsError, CaseSensitive) {
  expect_error_mentions("90 MPH", Dimension::speed, {"\"MPH\"", "mph"});
  expect_error_mentions("5 mN", Dimension::force, {"\"mN\"", "MN"});
  expect_error_mentions("1 in 70 Falling", Dimension::gradient, {"Falling"});
}

TEST(UnitsError, MissingUnit) {
  expect_error_mentions("90", Dimension::speed, {"\"90\"", "expected a unit", "e.g. \"90 m/s\""});
  expect_error_mentions(" 38.5 ", Dimension::mass, {"\"38.5\"", "expected a unit", "kg"});
}

TEST(UnitsError, BadNumber) {
  expect_error_mentions("fast", Dimension::speed, {"cannot read a number", "\"fast\""});
  expect_error_mentions("", Dimension::length, {"cannot read a number", "\"\""});
  expect_error_mentions("   ", Dimension::length, {"cannot read a number"});
  expect_error_mentions("mph 90", Dimension::speed, {"\"mph 90\""});
  expect_error_mentions("++5 m", Dimension::length, {"\"++5 m\""});
  expect_error_mentions("+-5 m", Dimension::length, {"\"+-5 m\""});
  expect_error_mentions("- 5 m", Dimension::length, {"\"- 5 m\""});
  expect_error_mentions("1.5.3 m", Dimension::length, {"cannot read a number", "\"1.5.3 m\""});
  expect_error_mentions("rising", Dimension::gradient, {"cannot read a number", "\"rising\""});
}

TEST(UnitsError, NonFinite) {
  expect_error_mentions("nan m", Dimension::length, {"\"nan m\"", "finite"});
  expect_error_mentions("-nan m", Dimension::length, {"\"-nan m\""});
  expect_error_mentions("inf km/h", Dimension::speed, {"\"inf km/h\"", "finite"});
  expect_error_mentions("infinity", Dimension::dimensionless, {"\"infinity\""});
  expect_error_mentions("1e400 m", Dimension::length, {"\"1e400 m\"", "out of range"});
  expect_error_mentions("1e308 km", Dimension::length, {"\"1e308 km\"", "out of range"});
  expect_error_mentions("1 in nan", Dimension::gradient, {"\"1 in nan\""});
}

TEST(UnitsError, WrongDimensionNamesTheOther) {
  expect_error_mentions("90 mph", Dimension::length, {"\"mph\"", "is a speed", "expected a length", "km"});
  expect_error_mentions("38.5 t", Dimension::force, {"\"t\"", "is a mass", "expected a force"});
  expect_error_mentions("9 %g", Dimension::gradient, {"\"%g\"", "is an acceleration", "gradient"});
  expect_error_mentions("3 kN", Dimension::force_per_speed, {"is a force", "kN/(km/h)"});
  // "g" is both a gram and standard gravity.
  expect_error_mentions("1 g", Dimension::length, {"\"g\"", "a mass or an acceleration"});
}

TEST(UnitsError, GradientRatio) {
  expect_error_mentions("1 in 0", Dimension::gradient, {"\"1 in 0\"", "positive"});
  expect_error_mentions("1 in -70", Dimension::gradient, {"\"1 in -70\"", "positive"});
  expect_error_mentions("1 in", Dimension::gradient, {"\"1 in\""});
  expect_error_mentions("1 in 70 m", Dimension::gradient, {"\"1 in 70 m\""});
  expect_error_mentions("-1 % falling", Dimension::gradient, {"\"-1 % falling\"", "minus"});
  expect_error_mentions("-1 in 70 rising", Dimension::gradient, {"\"-1 in 70 rising\""});
}

TEST(Units, SiUnitsAndNames) {
  EXPECT_EQ(si_unit(Dimension::speed), "m/s");
  EXPECT_EQ(si_unit(Dimension::acceleration), "m/s²");
  EXPECT_EQ(si_unit(Dimension::force_per_speed_squared), "N/(m/s)²");
  EXPECT_EQ(si_unit(Dimension::moment_of_inertia), "kg·m²");
  EXPECT_EQ(si_unit(Dimension::gradient), "1");
  EXPECT_EQ(si_unit(Dimension::dimensionless), "1");
  EXPECT_EQ(si_unit(Dimension::thermal_conductivity), "W/(m·K)");
  EXPECT_EQ(dimension_name(Dimension::speed), "speed");
  EXPECT_EQ(dimension_name(Dimension::acceleration), "acceleration");
  std::set<std::string_view> names;
  for (Dimension dim : all_dimensions()) {
    EXPECT_FALSE(dimension_name(dim).empty());
    EXPECT_TRUE(names.insert(dimension_name(dim)).second) << dimension_name(dim);
  }
}

// "1 <unit>" for each accepted unit: "1" stands for a bare number and
// "1 in N" for the ratio form.
std::string one_of(std::string_view unit) {
  if (unit == "1") return "1";
  if (unit == "1 in N") return "1 in 2";
  std::string text = "1 ";
  text += unit;
  return text;
}

TEST(Units, EveryAcceptedUnitParses) {
  for (Dimension dim : all_dimensions()) {
    SCOPED_TRACE(std::string(dimension_name(dim)));
    const auto units = accepted_units(dim);
    ASSERT_FALSE(units.empty());
    EXPECT_EQ(units.front(), si_unit(dim));
    EXPECT_EQ(parse_quantity(one_of(si_unit(dim)), dim), 1.0);
    std::set<std::string_view> seen;
    for (std::string_view unit : units) {
      SCOPED_TRACE(std::string(unit));
      EXPECT_TRUE(seen.insert(unit).second) << "listed twice";
      const double value = parse_quantity(one_of(unit), dim);
      EXPECT_TRUE(std::isfinite(value));
      EXPECT_GT(value, 0.0);
      // Also glued to the number, except where that would change the number
      // ("11/s") or the form is not a unit ("1", "1 in N").
      const bool glueable = unit.front() < '0' || unit.front() > '9';
      if (glueable) {
        std::string glued = "1";
        glued += unit;
        EXPECT_EQ(parse_quantity(glued, dim), value);
      }
    }
  }
}

}  // namespace
}  // namespace labrador
