// vehicle/load_transfer.hpp — load transfer of the vehicle module, paper §2.3.
//
// Quasi-static pitch balance of a body on two bogies of two wheelsets each,
// under the along-track loads D·m of every mass (D = −(ẍ + g·i): the train's
// deceleration plus the gradient's pull, the d'Alembert load), the wheel–rail
// forces F at rail level and the net coupler force C = ΣF − m·D at coupler
// height (drag is left out of the balance). With L the bogie spacing, w the
// wheelbase, h_b, h_g, h_p, h_c the heights of body and bogie centres of
// gravity, of the body–bogie longitudinal connection and of the couplers:
//   pivot loads  N_1,2 = W_b/2 ± [m_b·D·(h_b − h_p) + C·(h_c − h_p)] / L
//   bogie k      P_k = F_k1 + F_k2 − m_g·D  (longitudinal force body → bogie)
//   wheelsets    Q_k1,2 = (N_k + W_g)/2 ± (P_k·h_p + m_g·D·h_g) / w
// where W = m·g·cos θ are normal weights. The loads always sum to the
// vehicle weight's normal component. The forces used are those of the
// previous step (a one-step lag of a slow quantity).
#pragma once

#include <array>

#include "core/fields.hpp"
#include "core/ranges.hpp"

namespace labrador {

struct LoadTransferParams {
  bool operator==(const LoadTransferParams&) const = default;
  bool enabled = false;
  double bogie_mass = 7000.0;      // m_g, each bogie with its wheelsets [kg]
  double body_cog_height = 1.6;    // h_b above rail [m]
  double bogie_cog_height = 0.55;  // h_g above rail [m]
  double pivot_height = 0.75;      // h_p: where longitudinal forces pass from body to bogie [m]
  double coupler_height = 1.0;     // h_c [m]
};

// Heights above the rail [m]: within the loading gauge (~4-5 m).
inline constexpr Bounds cog_height = between(0.0, 5.0, "above the rail, within the loading gauge (< 5 m)");

template <class V>
void visit(V& v, LoadTransferParams& p) {
  constexpr std::string_view est = "estimate for UK multiple units";
  v.flag(p.enabled,
         {"enabled", Dimension::dimensionless, "Wheel loads follow the pitch balance (else static)", "paper §2.3"});
  v.quantity(p.bogie_mass, {"bogie_mass", Dimension::mass, "Mass of each bogie including its wheelsets", est},
             between(500.0, 5e4, "bogies weigh 3-15 t; motor bogies of locomotives up to ~40 t"));
  v.quantity(p.body_cog_height, {"body_cog_height", Dimension::length, "Height of the body's centre of gravity", est},
             cog_height);
  v.quantity(p.bogie_cog_height, {"bogie_cog_height", Dimension::length, "Height of a bogie's centre of gravity", est},
             cog_height);
  v.quantity(p.pivot_height,
             {"pivot_height", Dimension::length,
              "Height of the longitudinal body–bogie connection (traction rods / pivot)", est},
             cog_height);
  v.quantity(p.coupler_height, {"coupler_height", Dimension::length, "Height of the couplers", est}, cog_height);
}

struct LoadTransferInputs {
  double mass = 0.0;                         // vehicle mass m [kg]
  double normal_gravity = 0.0;               // g·cos θ [m/s²]
  double deceleration = 0.0;                 // D = −(ẍ + g·i) [m/s²]
  std::array<double, 4> wheel_rail_force{};  // braking forces of wheelsets 1–4 [N]
  double bogie_spacing = 0.0;                // L [m]
  double wheelbase = 0.0;                    // w [m]
};

// Normal loads of the four wheelsets (both wheels) [N].
[[nodiscard]] std::array<double, 4> wheelset_loads(const LoadTransferParams& p, const LoadTransferInputs& in) noexcept;

}  // namespace labrador
