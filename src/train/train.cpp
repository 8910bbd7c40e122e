#include "train/train.hpp"

namespace labrador {

std::vector<double> vehicle_offsets(const TrainParams& p) {
  std::vector<double> offsets;
  offsets.reserve(p.vehicles.size());
  double offset = 0.0;
  for (const VehicleParams& vehicle : p.vehicles) {
    offsets.push_back(offset);
    offset += vehicle.length + vehicle.spacing;
  }
  return offsets;
}

}  // namespace labrador
