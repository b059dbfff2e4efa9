// Factories of the deterministic road profiles: flat, trapezoidal plateau, half-sine bump,
// one-minus-cosine hump, step, pothole, CSV table.
// Every factory validates its arguments and throws roadvib::InputError naming the bad argument.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "roadvib/road/profile.hpp"

namespace roadvib::road {

using ProfilePtr = std::shared_ptr<const Profile>;

/// h = 0 everywhere.
ProfilePtr make_flat();

/// Trapezoidal plateau (traffic plateau): s = x - x_start; linear rise over ramp_up_m to height_m,
/// constant over flat_m, linear fall over ramp_down_m. Lengths > 0 (flat_m >= 0), height finite, != 0.
ProfilePtr make_trapezoid(double x_start_m, double height_m, double ramp_up_m, double flat_m,
                          double ramp_down_m);

/// Half-sine bump: h = H sin(pi s / L) for 0 <= s <= L, else 0.
ProfilePtr make_half_sine(double x_start_m, double height_m, double length_m);

/// One-minus-cosine hump: h = H/2 (1 - cos(2 pi s / L)) for 0 <= s <= L, else 0 (slope continuous).
ProfilePtr make_cosine(double x_start_m, double height_m, double length_m);

/// Step up (or down, height < 0) at x_start. rise_m = 0: exact jump, h(x_start) = H (right-continuous);
/// rise_m > 0: smoothed step h = H/2 (1 - cos(pi s / rise_m)) for 0 <= s <= rise_m.
ProfilePtr make_step(double x_start_m, double height_m, double rise_m = 0.0);

enum class PotholeShape { ramps, cosine };
/// Pothole of depth_m > 0 (h goes down to -depth_m) and total length_m.
/// ramps: linear walls of horizontal length ramp_m each (0 = vertical walls), flat bottom between,
///        requires 2 ramp_m <= length_m;  cosine: h = -D/2 (1 - cos(2 pi s / L)), ramp_m ignored.
ProfilePtr make_pothole(double x_start_m, double depth_m, double length_m, PotholeShape shape,
                        double ramp_m = 0.0);

/// Profile from a CSV file with a header and columns x_m, z_m ('#' comment lines allowed).
/// x strictly increasing (else InputError with file and line), at least 2 rows, finite values.
/// Linear interpolation, slope of the segment (right-sided at nodes); flat at the end values outside.
/// A two-track file (see make_csv_tracks) is an InputError("z_m") naming the file and the header line.
ProfilePtr make_csv_profile(const std::filesystem::path& path);

/// The profiles of a CSV file per wheel track. Track columns (names "z" or "z_..."): either z_m (one profile
/// under every wheel: left == right, the same pointer) or z_left_m and z_right_m (left: wheels with y > 0,
/// right: wheels with y < 0, vehicle frame, y to the left). Any other track column (z_middle_m), z_m with
/// z_left_m/z_right_m, or one of z_left_m/z_right_m alone: InputError naming the column, the file and the
/// header's line, and the track columns that exist. Other columns are ignored. Rows as make_csv_profile.
struct CsvTracks {
  ProfilePtr left, right;
  bool two_tracks = false;  // the file has z_left_m and z_right_m
  std::string file;         // the path as given
  int header_line = 0;
};
CsvTracks make_csv_tracks(const std::filesystem::path& path);

}  // namespace roadvib::road
