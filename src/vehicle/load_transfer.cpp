#include "vehicle/load_transfer.hpp"

namespace labrador {

std::array<double, 4> wheelset_loads(const LoadTransferParams& p, const LoadTransferInputs& in) noexcept {
  const double m_g = p.bogie_mass;
  const double m_b = in.mass - 2.0 * m_g;
  const double D = in.deceleration;
  const auto& F = in.wheel_rail_force;
  const double coupler = F[0] + F[1] + F[2] + F[3] - in.mass * D;

  // Body on its two pivots.
  const double body_moment =
      m_b * D * (p.body_cog_height - p.pivot_height) + coupler * (p.coupler_height - p.pivot_height);
  const double W_b = m_b * in.normal_gravity;
  const double W_g = m_g * in.normal_gravity;
  const double N[2] = {0.5 * W_b + body_moment / in.bogie_spacing, 0.5 * W_b - body_moment / in.bogie_spacing};

  // Each bogie on its two wheelsets.
  std::array<double, 4> Q{};
  for (int k = 0; k < 2; ++k) {
    const double P = F[2 * k] + F[2 * k + 1] - m_g * D;
    const double transfer = (P * p.pivot_height + m_g * D * p.bogie_cog_height) / in.wheelbase;
    Q[2 * k] = 0.5 * (N[k] + W_g) + transfer;
    Q[2 * k + 1] = 0.5 * (N[k] + W_g) - transfer;
  }
  return Q;
}

}  // namespace labrador
