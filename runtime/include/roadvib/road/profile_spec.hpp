// A small description of a road profile (what an example or a case file gives) and its factory.
// Defaults: the validation case of Ducarne, Ainalis and Kouroussis (trapezoid 54 mm high, 1.7 m long;
// representative ramps 0.5 m up / 0.7 m flat / 0.5 m down), starting at x = 0.
#pragma once

#include <optional>
#include <string>

#include "roadvib/road/roughness.hpp"

namespace roadvib::road {

struct ProfileSpec {
  std::string kind = "trapezoid";     // flat | trapezoid | half-sine | cosine | step | pothole | csv
  double x_start_m = 0.0;             // where the obstacle starts
  std::optional<double> height_m;     // obstacle height (pothole: depth > 0); default 0.054 (pothole 0.05)
  std::optional<double> length_m;     // total length; default 1.7 (pothole 1.0; step: rise length, 0)
  std::optional<double> ramp_up_m;    // trapezoid: all three or none; pothole: wall length (default 0.05)
  std::optional<double> flat_m;
  std::optional<double> ramp_down_m;
  std::string pothole_shape = "ramps";  // ramps | cosine
  std::string csv_path;               // kind csv
  std::optional<RoughnessSpec> roughness;  // ISO 8608 roughness added to the obstacle when set
  // Lateral extent of the obstacle, vehicle frame (y to the left, 0 on the vehicle's centre line): a wheel whose
  // centre y lies in [y_from_m, y_to_m] gets the obstacle, any other a flat road (roughness, if any, under both).
  // Unset: -infinity / +infinity (default: the whole width). Used by make_road; make_profile ignores them.
  std::optional<double> y_from_m;
  std::optional<double> y_to_m;
};

/// Builds the profile (one, under every wheel: the lateral extent is not applied, a two-track CSV file and
/// two roughness tracks are InputErrors; make_road in road_tracks.hpp gives each wheel its own profile).
/// A trapezoid given only height and length uses the validation proportions:
/// ramps of 0.5/1.7 of the length each, flat 0.7/1.7. Errors: InputError naming the field
/// ("kind", "height_m", "length_m", "ramp_up_m", ...).
ProfilePtr make_profile(const ProfileSpec& spec);

}  // namespace roadvib::road
