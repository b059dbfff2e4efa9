// The ground stage's plausibility warnings, found before it runs: forces of the file far beyond a tyre's
// (a dynamic force many times the static load, an absurd absolute force, a pulling tyre), wheels faster than
// road traffic or than the soil's waves, receivers too close to the box's absorbing boundary or beyond the
// reach of the run's waves. Printed as "warning: ..." and kept in run.json's "warnings".
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "roadvib/ground/layer.hpp"
#include "roadvib/sem/contact_forces.hpp"

namespace roadvib::stages {

/// A dynamic force beyond this many times the wheel's static load is implausible for a tyre.
inline constexpr double kGroundForceFactor = 10;
/// A force beyond this (N) is no road vehicle's wheel (a heavy truck's wheel carries some 10^4 to 10^5 N).
inline constexpr double kAbsurdWheelForce_N = 1e7;
/// Wheels faster than this (km/h) are beyond road traffic.
inline constexpr double kRoadTrafficSpeed_kmh = 150;

/// The forces' warnings over the samples in [t0, t1]: per wheel the largest dynamic force over its static
/// load, the largest absolute force, the most negative total force (a tyre cannot pull); the wheels' speed
/// against road traffic and the slowest shear speed of `soil`.
std::vector<std::string> force_warnings(const sem::WheelForces& f, double t0, double t1,
                                        const std::vector<ground::Layer>& soil);

/// Where the receivers lie in the box: `name` and position (x, y) of each, the box's inner extent inside its
/// absorbing boundary (the absorbing layer's inner edge, or the faces without a layer), the top soil layer's
/// shear wavelength at f_max.
struct ReceiverLayout {
  std::vector<std::pair<std::string, std::pair<double, double>>> receivers;
  double x_min_m = 0, x_max_m = 0, y_min_m = 0, y_max_m = 0;  ///< inside the absorbing boundary
  double wavelength_m = 0;
  std::string x_option = "--margin-m", y_option = "--y-margin-m";  ///< the options that move the boundary out
};

/// A receiver inside the absorbing boundary or within half a shear wavelength of it (the boundary's reflection
/// then arrives within a period of the direct waves: no window separates them), and one whose nearest wheel
/// track is farther than the fastest wave (c_p) travels in the run.
std::vector<std::string> receiver_warnings(const ReceiverLayout& layout, const std::vector<std::pair<double, double>>& wheel_y_m,
                                           double duration_s, const std::vector<ground::Layer>& soil);

}  // namespace roadvib::stages
