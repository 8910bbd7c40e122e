#include "vehicle/vehicle.hpp"

namespace labrador {

std::vector<double> wheelset_offsets(const VehicleParams& p) {
  if (!p.wheelset_positions.empty()) return p.wheelset_positions;
  // eqs. (2)–(3): x_v1 = x_v, x_v2 = x_v + Ws, x_v3 = x_v + Bs, x_v4 = x_v + Ws + Bs,
  // measured rearwards from the vehicle's first wheelset.
  return {0.0, p.wheelset_spacing, p.bogie_spacing, p.wheelset_spacing + p.bogie_spacing};
}

double centre_offset(const VehicleParams& p) {
  const std::vector<double> offsets = wheelset_offsets(p);
  return 0.5 * (offsets.front() + offsets.back());
}

}  // namespace labrador
