// core/constants.hpp — physical constants shared by every layer (SI).
#pragma once

namespace labrador {

// Standard gravity, the g of "%g" brake demands (paper §3.5) and of eq. (13).
inline constexpr double standard_gravity = 9.80665;  // m/s²
inline constexpr double pi = 3.14159265358979323846;

}  // namespace labrador
