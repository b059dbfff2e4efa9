// A road that gives each wheel its own profile: the obstacle under the wheels whose centre lies inside its
// lateral extent (flat road beside it), per-track CSV profiles, and ISO 8608 roughness on one track (the same
// under every wheel) or on two coherent tracks (left and right).
// Vehicle frame: x forward along the road, y to the LEFT, z up; y = 0 is the vehicle's centre line. Wheels with
// y > 0 run on the left track, wheels with y < 0 on the right track.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "roadvib/road/profile_spec.hpp"

namespace roadvib::road {

class Road {
 public:
  /// The profile under a wheel whose centre is at lateral position y_wheel_m (vehicle frame):
  ///  - the obstacle when the wheel CENTRE lies inside the obstacle's lateral extent, y_from_m <= y <= y_to_m
  ///    (bounds included; unset bounds: the whole width), else a flat road (h = 0);
  ///  - of a two-track CSV file: column z_left_m for y > 0, z_right_m for y < 0;
  ///  - plus the roughness: with one track the same under every wheel; with two, the left track for y > 0
  ///    and the right track for y < 0.
  /// Wheels in the same situation get the same pointer. A wheel at y = 0 where the sides differ (two-track
  /// CSV obstacle under it, or two roughness tracks): InputError ("csv_path" with the file, or
  /// "roughness_tracks"). y not finite: InputError("wheel y_m").
  ProfilePtr under_wheel(double y_wheel_m) const;
  /// True when every wheel of the list gets the same profile (true for an empty list). A planar model, whose
  /// one tyre stands for a left and a right wheel, needs this for the ys of the wheels it stands for.
  /// Throws as under_wheel for each y.
  bool same_under_all(std::span<const double> wheel_y_m) const;
  /// Whether the road has a left (y > 0) and a right (y < 0) track that differ: a two-track CSV obstacle or
  /// two roughness tracks (then a wheel at y = 0 has no profile where they apply). A narrow obstacle alone is
  /// not two tracks: it differs between wheels by their y, whatever the side.
  bool two_tracks() const { return two_tracks_; }
  /// Every distinct profile under_wheel can return (at most four: obstacle or flat beside it, left or right),
  /// e.g. for the run window: the union of their extents x_begin_m .. x_end_m and their kinks.
  const std::vector<ProfilePtr>& profiles() const { return profiles_; }
  /// One line: the obstacle, its lateral extent and the roughness tracks (their coherence model).
  std::string describe() const { return description_; }

 private:
  friend Road make_road(const ProfileSpec& spec, double track_spacing_m);
  double y_from_m_ = 0, y_to_m_ = 0;
  ProfilePtr inside_[2], beside_[2];  // [0]: left track (y > 0), [1]: right track (y < 0)
  std::string y0_item_, y0_file_, y0_why_;  // why y = 0 has no profile (two_tracks_ only)
  bool two_tracks_ = false;
  std::vector<ProfilePtr> profiles_;
  std::string description_;
};

/// The road of `spec`. track_spacing_m: the lateral distance b between the left and right wheel tracks (m),
/// used only by two roughness tracks (spec.roughness->tracks == two; their coherence gamma(n, b), see
/// roughness.hpp), where it must be finite and > 0 (else InputError("track_spacing_m")). With one roughness
/// track and a full-width single-track obstacle every wheel gets the same profile, equal to make_profile(spec)
/// value for value. The roughness table (table_x_min_m .. table_x_max_m) is built once per track and shared by
/// the obstacle and the flat road beside it. Errors: those of make_profile, plus InputError("y_from_m" /
/// "y_to_m") for a bound that is not finite or y_to_m <= y_from_m.
Road make_road(const ProfileSpec& spec, double track_spacing_m);

}  // namespace roadvib::road
