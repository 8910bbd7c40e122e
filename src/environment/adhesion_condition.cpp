// environment/adhesion_condition.cpp — the built-in Polach parameter sets.
#include "environment/adhesion_condition.hpp"

#include <array>

namespace labrador {
namespace {

// Polach (2005) recommended sets, docs/sources.md §2.2. Open Rails' linear fits of
// (kA, kS, B) against μ0 reproduce exactly these values at μ0 = 0.55 and 0.30.
constexpr std::array<NamedAdhesionCondition, 2> builtin_conditions{{
    {"dry", AdhesionCondition{.mu0 = 0.55, .A = 0.40, .B = 0.60, .kA = 1.00, .kS = 0.40},
     "Polach 2005, Wear 258:992–1000 (docs/sources.md §2.2)"},
    {"wet", AdhesionCondition{.mu0 = 0.30, .A = 0.40, .B = 0.20, .kA = 0.30, .kS = 0.10},
     "Polach 2005, Wear 258:992–1000 (docs/sources.md §2.2)"},
}};

}  // namespace

std::span<const NamedAdhesionCondition> builtin_adhesion_conditions() noexcept { return builtin_conditions; }

std::optional<AdhesionCondition> find_builtin_adhesion_condition(std::string_view name) noexcept {
  for (const NamedAdhesionCondition& named : builtin_conditions) {
    if (named.name == name) return named.condition;
  }
  return std::nullopt;
}

}  // namespace labrador
