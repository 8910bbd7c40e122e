// wheelset/hertz.hpp — Hertz contact ellipse of a wheel on a rail (docs/sources.md §3.2).
//
// Wheel: radius R_w in the rolling direction, conical tread (flat laterally).
// Rail: longitudinally straight, crown radius R_c laterally. Relative
// curvatures A = 1/(2R_w), B = 1/(2R_c); the eccentricity e solves
// B/A = [(a/b)²E(e) − K(e)]/[K(e) − E(e)]; a³ = 3N[K−E]/(2π E* e² A) with
// E* = E/(2(1−ν²)) for two bodies of the same steel; b = a√(1−e²);
// p0 = 3N/(2πab). The major axis lies along the smaller relative curvature;
// the result is returned as longitudinal (a) and lateral (b) semi-axes.
#pragma once

namespace labrador {

struct HertzContact {
  double a = 0.0;   // longitudinal semi-axis (rolling direction) [m]
  double b = 0.0;   // lateral semi-axis [m]
  double p0 = 0.0;  // maximum contact pressure [Pa]
};

// Throws std::domain_error for non-positive inputs or ν outside [0, 0.5).
HertzContact hertz_contact(double normal_load, double wheel_radius, double rail_crown_radius, double youngs_modulus,
                           double poisson_ratio);

}  // namespace labrador
