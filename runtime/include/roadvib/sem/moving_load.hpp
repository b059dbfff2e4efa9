// Moving tyre loads on the spectral-element box: each wheel's force history of the vehicle step becomes a
// uniform pressure over its contact patch (length along x, width along y) on the free surface z = 0, centred
// at the wheel's own x and y (box y = y_path_m + the wheel's lateral position). A per-axle history is two
// wheels a track width apart, half the axle force each (paper section 3; patch size and track width: the
// validation case's representative truck data). Forces and wheel positions are interpolated linearly in time
// between the file's samples.
//
// Consistent nodal forces: f_ab = -p \int_{patch ∩ element} l_a(xi(x)) l_b(eta(y)) dx dy on the element's top
// face (z component, downward), the GLL Lagrange basis l of order N. The integrand is a product of two 1D
// polynomials of degree N, so a Gauss-Legendre rule of ceil((N + 1) / 2) points per direction over the
// overlap rectangle is exact (Hughes, The Finite Element Method, 2000, section 3.8) and patches that
// straddle element edges are loaded exactly: every polynomial moment up to degree N per direction of the
// nodal forces equals that of the pressure.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "roadvib/sem/contact_forces.hpp"
#include "roadvib/sem/elastic_box.hpp"

namespace roadvib::sem {

/// Which part of the contact force loads the ground: F (static + dynamic, as in the paper) or
/// F_dynamic only (no sustained weight, hence no drift of a box with dashpot borders).
enum class LoadPart { total, dynamic };

/// "total" or "dynamic"; InputError("--load") otherwise.
LoadPart parse_load_part(const std::string& s);
const char* to_string(LoadPart p);

struct MovingLoadOptions {
  double patch_length_m = 0.20;  ///< per wheel, along x (validation case)
  double patch_width_m = 0.25;   ///< per wheel, along y
  /// Wheel centre to wheel centre of per-axle histories (the AxleForces constructor only: wheels at
  /// y_path_m -+ track / 2); a WheelForces' wheels carry their own y.
  double track_width_m = 2.0;
  double y_path_m = 0;           ///< the vehicle's centre line (truck axis), y in the box
  double x_shift_m = 0;          ///< box x = file x + x_shift_m (the box's x origin is the obstacle)
  LoadPart load = LoadPart::total;
  /// The road strip (the patches must lie on it); infinite = the box's own y range.
  double y_road_min_m = -std::numeric_limits<double>::infinity();
  double y_road_max_m = std::numeric_limits<double>::infinity();
};

/// One wheel's loaded patch at some time, box coordinates.
struct WheelPatch {
  std::size_t wheel = 0;    ///< 0-based index into MovingTyreLoads::forces().wheels
  double x_m = 0, y_m = 0;  ///< centre of the patch
  double force_N = 0;       ///< downward force of this wheel (its chosen part)
};

/// Appends the consistent nodal forces of one downward force F_N spread uniformly over the rectangle
/// [x0, x1] x [y0, y1] of the box's top surface z = 0 (which must lie inside the box: InputError "contact
/// patch" otherwise). On one process's slab of a box, the whole box's DOFs.
void add_patch_forces(const ElasticBox& box, double x0_m, double x1_m, double y0_m, double y1_m, double F_N,
                      std::vector<std::pair<std::size_t, double>>& out);

/// The consistent nodal loads, along one axis of elements `edges` of order gll.order, of a unit force spread
/// evenly over [a, b] (clipped to the elements): (node index e N + k, weight) per element overlapped, by the
/// rule add_patch_forces uses (a node shared by two elements appears once per element); the weights sum to 1.
std::vector<std::pair<std::size_t, double>> axis_load_weights(const std::vector<double>& edges, const Gll& gll,
                                                              double a, double b);

/// add_patch_forces with the patch's x extent shrunk to the surface nodes at x node index ix: force F_N spread
/// over [y0, y1] (its consistent nodal loads across y) on that line of nodes, downward.
void add_node_line_forces(const ElasticBox& box, std::size_t ix, double y0_m, double y1_m, double F_N,
                          std::vector<std::pair<std::size_t, double>>& out);

class MovingTyreLoads {
 public:
  /// Checks the options and the y position of every wheel whose y is constant in time against the road
  /// strip and the box (InputError "contact patch", "track width", "road strip", "y_path_m", "x_shift_m";
  /// a wheel of a per-wheel file: "--forces y_wheel{j}_m", naming the wheel). Keeps the box's grid (the whole
  /// box's when `box` is one process's slab: the nodal forces are then the whole box's DOFs).
  MovingTyreLoads(const ElasticBox& box, WheelForces forces, MovingLoadOptions options = {});
  /// Per-axle histories: the wheels of wheels_from_axles(forces, options.track_width_m).
  MovingTyreLoads(const ElasticBox& box, const AxleForces& forces, MovingLoadOptions options = {});

  /// Checks a run over [t_begin, t_end] (the times of the file): InputError("--forces") when the file does
  /// not cover it (naming the covered and the needed range); when a patch leaves the box in x during it,
  /// InputError("--forces x_wheel{j}_m") naming the wheel, where and when ("--forces x_axle{i}_m" for a
  /// wheel made from axle i); when a patch leaves the road strip or the box in y, as the constructor.
  void validate(double t_begin_s, double t_end_s) const;

  /// The wheel patches at time t, one per wheel in the order of forces().wheels (linear interpolation of
  /// x, y and force in time).
  std::vector<WheelPatch> patches(double t_s) const;

  /// Appends the consistent nodal forces (dof, N) of all patches at time t: z components, negative
  /// (downward); a node shared by elements may appear more than once (ExplicitStepper::step sums them).
  /// The patches go in a canonical order (x descending, then y ascending), so that the same wheels numbered
  /// differently give bitwise the same forces.
  /// Throws like validate(t, t) when t is outside the file or a patch is outside the box or the road.
  void nodal_forces(double t_s, std::vector<std::pair<std::size_t, double>>& out) const;

  /// Appends the consistent nodal forces of one downward force F_N spread uniformly over the rectangle
  /// [x0, x1] x [y0, y1] of the surface (which must lie inside the box).
  void add_patch(double x0_m, double x1_m, double y0_m, double y1_m, double F_N,
                 std::vector<std::pair<std::size_t, double>>& out) const;

  const MovingLoadOptions& options() const { return opt_; }
  const WheelForces& forces() const { return forces_; }
  /// How messages name wheel `wheel` (0-based): "wheel 3", or "axle 2's wheel at y_path_m + track/2".
  std::string wheel_name(std::size_t wheel) const;

 private:
  /// Index k and weight s with t = (1 - s) t_k + s t_{k+1}; InputError("--forces") outside the file.
  std::pair<std::size_t, double> bracket(double t_s) const;
  /// InputError naming the wheel's x column when its patch centred at box x lies outside the box.
  void check_x(std::size_t wheel, double x_box_m, double t_s) const;
  /// InputError naming the wheel (its y column; "contact patch" for a wheel of an axle) when its patch
  /// centred at box y leaves the road strip or the box; `t_s` < 0: y is constant (no time in the message).
  void check_y(std::size_t wheel, double y_box_m, double t_s) const;

  BoxGrid grid_;  // the whole box's (also when the box is one process's slab)
  Gll gll_;
  WheelForces forces_;
  MovingLoadOptions opt_;
  std::vector<double> gl_x_, gl_w_;  // Gauss-Legendre rule on [-1, 1] exact to degree >= N
};

}  // namespace roadvib::sem
