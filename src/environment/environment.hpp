// environment/environment.hpp — Environment layer, paper §2.1.
//
// Provides the train module with its initial conditions (position and speed),
// the driver's brake demand, the adhesion along the track that each contact
// patch reads at its own position, the gradient along the track, and the rail
// temperature to which the contact patch adds its flash temperature rise.
// Positions are absolute track positions [m]; the train runs towards +x.
// Track data are contiguous segments [from, to) that together cover the whole
// line (the first starts at −∞, the last ends at +∞): a gap or an overlap is
// an input error, never silently filled.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/fields.hpp"
#include "core/ranges.hpp"
#include "environment/adhesion_condition.hpp"
#include "environment/adhesion_map.hpp"
#include "environment/brake_demand.hpp"

namespace labrador {

inline constexpr double track_start = -std::numeric_limits<double>::infinity();
inline constexpr double track_end = std::numeric_limits<double>::infinity();

// One stretch of rail with one condition: a named set ("dry", "wet" or one of
// the scenario's [adhesion_conditions]), optionally with some of its Polach
// parameters overridden (e.g. condition = "wet", mu0 = 0.05).
struct AdhesionSegmentParams {
  double from = track_start;
  double to = track_end;
  std::string condition = "dry";
  std::optional<double> mu0, A, B, kA, kS;
};

struct GradientSegmentParams {
  double from = track_start;
  double to = track_end;
  double gradient = 0.0;  // rise per unit length, positive rising in the direction of travel
};

// A user-defined adhesion condition, usable by name in adhesion segments.
struct NamedConditionParams {
  std::string name;
  AdhesionCondition condition;
};

struct EnvironmentParams {
  double initial_speed = 40.2336;    // 90 mph
  double initial_position = 0.0;     // position of the leading wheelset, x(0)
  double rail_temperature = 283.15;  // [K] (10 °C); eq. (14) gives the rise above it
  BrakeDemandParams brake_demand;
  std::vector<AdhesionSegmentParams> adhesion{AdhesionSegmentParams{}};
  std::vector<GradientSegmentParams> gradient{GradientSegmentParams{}};
  ConditioningParams conditioning;
};

// Ranges of the Polach parameters (eqs. 8–10).
inline constexpr Bounds polach_mu0 = above(0.0, 1.0, "wheel–rail friction: ~0.02 on leaves to ~0.6 on dry sanded rail");
inline constexpr Bounds polach_ratio = above(0.0, 1.0, "a ratio of friction coefficients or a reduction factor");
inline constexpr Bounds polach_B = between(0.0, 10.0, "Polach's fits have B = 0.1-1 s/m");

template <class V>
void visit_polach(V& v, AdhesionCondition& c) {
  constexpr std::string_view src = "paper eqs. (8)–(10); Polach 2005";
  v.quantity(c.mu0, {"mu0", Dimension::dimensionless, "Maximum friction coefficient μ0", src}, polach_mu0);
  v.quantity(c.A, {"A", Dimension::dimensionless, "Ratio of friction coefficients μ∞/μ0", src}, polach_ratio);
  v.quantity(c.B, {"B", Dimension::inverse_speed, "Coefficient of exponential friction decrease", src}, polach_B);
  v.quantity(c.kA, {"kA", Dimension::dimensionless, "Reduction factor in the area of adhesion", src}, polach_ratio);
  v.quantity(c.kS, {"kS", Dimension::dimensionless, "Reduction factor in the area of slip", src}, polach_ratio);
  v.check(c.kS <= c.kA, "kS", "kS ≤ kA (paper §3.3)");
}

template <class V>
void visit(V& v, NamedConditionParams& p) {
  v.text(p.name, {"name", Dimension::dimensionless, "Name used by adhesion segments", "user"});
  visit_polach(v, p.condition);
}

template <class V>
void visit(V& v, AdhesionSegmentParams& p) {
  constexpr std::string_view src = "paper §2.1 item 5";
  v.quantity(p.from, {"from", Dimension::length, "Start of the segment (omit on the first: −∞)", src}, track_position);
  v.quantity(p.to, {"to", Dimension::length, "End of the segment (omit on the last: +∞)", src}, track_position);
  v.text(p.condition, {"condition", Dimension::dimensionless,
                       "Adhesion condition: \"dry\", \"wet\" or a name from [[adhesion_conditions]]", src});
  constexpr std::string_view over = "overrides the condition's value";
  v.optional_quantity(p.mu0, {"mu0", Dimension::dimensionless, "μ0 for this segment", over}, polach_mu0);
  v.optional_quantity(p.A, {"A", Dimension::dimensionless, "A for this segment", over}, polach_ratio);
  v.optional_quantity(p.B, {"B", Dimension::inverse_speed, "B for this segment", over}, polach_B);
  v.optional_quantity(p.kA, {"kA", Dimension::dimensionless, "kA for this segment", over}, polach_ratio);
  v.optional_quantity(p.kS, {"kS", Dimension::dimensionless, "kS for this segment", over}, polach_ratio);
  v.check(p.to > p.from, "to", "to > from");
}

template <class V>
void visit(V& v, GradientSegmentParams& p) {
  constexpr std::string_view src = "paper §3.4, eq. (13)";
  v.quantity(p.from, {"from", Dimension::length, "Start of the segment (omit on the first: −∞)", src}, track_position);
  v.quantity(p.to, {"to", Dimension::length, "End of the segment (omit on the last: +∞)", src}, track_position);
  v.quantity(p.gradient,
             {"gradient", Dimension::gradient,
              "Gradient i, positive rising in the direction of travel (\"1 in 70 falling\", \"5 ‰\")", src},
             between(-0.2, 0.2, "the steepest adhesion railways climb 1 in 11 (9 %)"));
  v.check(p.to > p.from, "to", "to > from");
}

template <class V>
void visit(V& v, EnvironmentParams& p) {
  v.quantity(p.initial_speed,
             {"initial_speed", Dimension::speed, "Train speed when braking begins", "paper §2.1 item 2"},
             train_speed_range);
  v.quantity(p.initial_position,
             {"initial_position", Dimension::length, "Position of the leading wheelset when braking begins",
              "paper §2.1 item 2, §3 eq. (1)"},
             track_position);
  v.quantity(p.rail_temperature,
             {"rail_temperature", Dimension::temperature,
              "Rail (and ambient) temperature: the contact temperature is this plus the rise "
              "of eq. (14) (\"10 °C\", \"283.15 K\")",
              "choice: a mild 10 °C, docs/model.md §3.9"},
             between(223.15, 343.15, "rails in service range from −50 °C in arctic cold to +70 °C in desert sun"));
  v.table(p.brake_demand, {"brake_demand", Dimension::dimensionless, "Driver's brake demand", "paper §3.5"});
  v.table_list(p.adhesion, {"adhesion", Dimension::dimensionless,
                            "Adhesion segments along the track, contiguous, covering the whole line", "paper §2.1"});
  v.table_list(p.gradient,
               {"gradient", Dimension::dimensionless,
                "Gradient segments along the track, contiguous, covering the whole line", "paper §2.1 item 6"});
  v.table(p.conditioning, {"conditioning", Dimension::dimensionless,
                           "Adhesion map fed back by the wheelsets (sand, cleaning)", "paper §2.1 items 4–5"});
}

}  // namespace labrador
