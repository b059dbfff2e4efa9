// Wheels and axles of a generated model, from its tyre elements at the design configuration (free
// coordinates 0, imposed ones at t = 0): each tyre's wheel-centre position gives its axle (tyres at the
// same x form one axle) and its lateral position y (x forward, y to the left, z up).
//
// A planar model (every tyre at y = 0) describes half the vehicle's width folded onto its centre line:
// each of its tyres stands for two wheels at y = +track/2 and -track/2 carrying half its force each.
// In a 3D model every tyre is one wheel at its own y, and a track width is not an input.
// Numbering: axles front to rear; wheels front to rear and, within an axle, from +y to -y.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "roadvib/vehicle/multibody_model.hpp"

namespace roadvib::vehicle {

struct Wheel {
  int tyre = 0;        ///< index into the model's tyre elements (declaration order)
  int axle = 0;        ///< 0-based axle, front to rear
  double share = 1;    ///< part of the tyre's force this wheel carries (planar: 1/2)
  double y_m = 0;      ///< lateral position at the design configuration
  bool folded = false; ///< planar model: y is fixed at -+track/2 (true) or follows the wheel centre (false)
};

struct WheelLayout {
  bool planar = false;
  double track_width_m = 0;         ///< planar models: wheel centre to wheel centre
  std::vector<double> tyre_x_m, tyre_y_m;  ///< per tyre, design configuration
  std::vector<int> tyre_axle;       ///< per tyre, 0-based axle
  int n_axles = 0;
  std::vector<Wheel> wheels;        ///< numbered as in the header comment
};

/// Default track width of a planar model when none is given, m (the validation case's truck).
inline constexpr double kDefaultTrackWidthM = 2.0;

/// The layout of `model`. `track_width_m` applies to planar models only (default kDefaultTrackWidthM;
/// must be finite and > 0); giving it for a 3D model is an InputError(`track_item`) that says the wheels'
/// y come from the model. InputError("--model") when the model declares no tyre.
WheelLayout wheel_layout(const MultibodyModel& model, std::optional<double> track_width_m,
                         const std::string& track_item = "--track-width-m");

/// Design-configuration position (ground frame) of point `k`, m.
void design_position(const MultibodyModel& model, int k, double pos[3]);

}  // namespace roadvib::vehicle
