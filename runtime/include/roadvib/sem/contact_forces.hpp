// The vehicle step's tyre-road contact forces as the ground step reads them (contact_forces.csv of
// truck_over_bump, see runtime/src/vehicle/vehicle_run.cpp). Frame: x along the road, y to the left, z up;
// forces are the vertical force of a tyre on the road, positive downward, F = static + dynamic.
//
// Two layouts, both after the time column t_s:
//   - per wheel j = 1..n (front to rear, within an axle from +y to -y): x_wheel{j}_m, y_wheel{j}_m (lateral
//     position in the vehicle frame, y = 0 the vehicle's centre line, + left; constant or varying in time),
//     F_static_wheel{j}_N, F_dynamic_wheel{j}_N, F_wheel{j}_N; other wheel columns (Fx_wheel{j}_N,
//     Fy_wheel{j}_N, contact_wheel{j}) are ignored;
//   - per axle i = 1..n (1 = front): x_axle{i}_m, F_static_axle{i}_N, F_dynamic_axle{i}_N, F_axle{i}_N (the sums
//     of the axle's wheels); Fx_axle{i}_N and contact_axle{i} are ignored.
// A file may have both (the vehicle step writes both): the ground step then loads the wheels and ignores the
// per-axle columns. A file with per-axle columns only (older files) is loaded as two wheels per axle at
// y = -+track/2 with half the axle's force each (wheels_from_axles).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace roadvib::sem {

/// One axle's history, sampled at AxleForces::t_s (both wheels of the axle together).
struct AxleForceHistory {
  std::vector<double> x_m;          ///< axle (contact point) position along the road, vehicle-step frame
  std::vector<double> F_static_N;   ///< static part (static equilibrium)
  std::vector<double> F_dynamic_N;  ///< dynamic part (total - static)
  std::vector<double> F_N;          ///< total force of the axle's tyres on the road, positive downward
};

struct AxleForces {
  std::string source;             ///< where the data came from (the file; for messages)
  std::vector<double> t_s;        ///< strictly increasing sample times, at least two
  std::vector<AxleForceHistory> axles;  ///< axles[0] is axle 1 (front)
  std::vector<int> row_lines;     ///< source line of each sample (0 when not from a file)
  std::size_t n_axles() const { return axles.size(); }
};

/// One wheel's history, sampled at WheelForces::t_s.
struct WheelForceHistory {
  std::vector<double> x_m;          ///< contact point along the road, vehicle-step frame
  std::vector<double> y_m;          ///< lateral position, vehicle frame (0: the centre line, + left)
  std::vector<double> F_static_N;   ///< static part
  std::vector<double> F_dynamic_N;  ///< dynamic part (total - static)
  std::vector<double> F_N;          ///< total force of the wheel's tyre on the road, positive downward
  /// A wheel made from a per-axle history (wheels_from_axles): its axle, 1 = front; 0: a wheel of the file's
  /// own per-wheel columns.
  std::size_t axle = 0;
};

struct WheelForces {
  std::string source;                    ///< where the data came from (the file; for messages)
  std::vector<double> t_s;               ///< strictly increasing sample times, at least two
  std::vector<WheelForceHistory> wheels;  ///< in the order they are loaded (see per_wheel)
  std::vector<int> row_lines;            ///< source line of each sample (0 when not from a file)
  /// true: wheels[j - 1] is the file's wheel j (per-wheel columns); false: made from per-axle histories,
  /// per axle i the wheel at -track/2, then the one at +track/2.
  bool per_wheel = false;
  double track_width_m = 0;  ///< !per_wheel: the track width the axles were split over
  std::size_t n_wheels() const { return wheels.size(); }
};

/// Reads the per-axle columns of a contact_forces.csv. The axles are detected from the column names (any
/// x_axle{i}_m, F_static_axle{i}_N, F_dynamic_axle{i}_N, F_axle{i}_N, Fx_axle{i}_N or contact_axle{i} makes
/// axle i expected, and then axles 1..max i must each have the four force columns). InputError naming the
/// file and
///   - the missing column (e.g. "x_axle2_m"), or "x_axle1_m" when there is no axle at all, or "t_s";
///   - "t_s" with the line when the times do not increase strictly, or there are fewer than two rows;
///   - the column with the line for a value that is not finite.
AxleForces read_contact_forces(const std::filesystem::path& file);

/// Reads the wheels of a contact_forces.csv. With per-wheel columns (any x_wheel{j}_m, y_wheel{j}_m,
/// F_static_wheel{j}_N, F_dynamic_wheel{j}_N, F_wheel{j}_N, Fx_wheel{j}_N, Fy_wheel{j}_N or contact_wheel{j}
/// makes wheel j expected, and then wheels 1..max j must each have x, y and the three force columns): those,
/// per_wheel = true, the per-axle columns unread. Otherwise the per-axle columns as read_contact_forces does,
/// made into wheels by wheels_from_axles(axles, track_width_m). InputErrors as read_contact_forces', naming
/// the wheel's column (e.g. "F_dynamic_wheel3_N") in a per-wheel file.
WheelForces read_wheel_forces(const std::filesystem::path& file, double track_width_m);

/// Two wheels per axle, at y = -track/2 and then y = +track/2 (the order in which the ground step loaded an
/// axle's wheels before per-wheel files), each with the axle's x and half its forces; per_wheel = false.
/// The track is not checked here (MovingTyreLoads does).
WheelForces wheels_from_axles(const AxleForces& axles, double track_width_m);

}  // namespace roadvib::sem
