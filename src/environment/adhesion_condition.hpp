// environment/adhesion_condition.hpp — a rail condition as Polach's parameter set.
//
// Paper §3.3, eqs. (8)–(10): μ = μ0[(1−A)e^(−B·w) + A] and the reduction
// factors kA (area of adhesion) and kS (area of slip), kS ≤ kA ≤ 1.
// Named sets are Polach (2005), Wear 258:992–1000, as tabulated in
// docs/sources.md §2.2.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace labrador {

struct AdhesionCondition {
  bool operator==(const AdhesionCondition&) const = default;
  double mu0 = 0.55;  // maximum friction coefficient μ0 [1]
  double A = 0.40;    // ratio μ∞/μ0 [1]
  double B = 0.60;    // coefficient of exponential friction decrease [s/m]
  double kA = 1.00;   // reduction factor in the area of adhesion [1]
  double kS = 0.40;   // reduction factor in the area of slip [1]
};

struct NamedAdhesionCondition {
  std::string_view name;
  AdhesionCondition condition;
  std::string_view source;
};

// The built-in conditions: "dry" and "wet" (Polach 2005 recommended sets).
std::span<const NamedAdhesionCondition> builtin_adhesion_conditions() noexcept;
std::optional<AdhesionCondition> find_builtin_adhesion_condition(std::string_view name) noexcept;

}  // namespace labrador
