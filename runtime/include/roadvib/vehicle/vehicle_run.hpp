// A complete vehicle-step run: static equilibrium at t0, time integration, output at a fixed step of
// the contact force history of every wheel and every axle (static plus dynamic part) and of the body motions.
#pragma once

#include <string>
#include <vector>

#include "roadvib/common/csv.hpp"
#include "roadvib/common/estimate.hpp"
#include "roadvib/vehicle/analyses.hpp"
#include "roadvib/vehicle/integrator.hpp"
#include "roadvib/vehicle/wheel_layout.hpp"

namespace roadvib::vehicle {

struct RunOptions {
  double t0_s = 0;
  double duration_s = 3;
  double output_dt_s = 1e-3;  // must be a whole multiple of the integration step
  IntegratorOptions integrator;
  bool progress = true;
  /// Wheels and axles (wheel_layout); when it has no wheel, run_vehicle takes the model's layout with
  /// the default track width.
  WheelLayout wheels;
};

/// A tyre off the road from t_begin_s to t_end_s.
struct LiftOff {
  int axle;                 // 1-based
  std::vector<int> wheels;  // 1-based wheel numbers of the tyre (a planar tyre: its two wheels)
  double t_begin_s, t_end_s;
};

struct RunResult {
  // t_s; per axle i (the sums over its wheels): x_axle{i}_m (mean of its wheels), F_static_axle{i}_N,
  // F_dynamic_axle{i}_N, F_axle{i}_N; per axle Fx_axle{i}_N (horizontal force of the road on the wheels) and
  // contact_axle{i} (1 while every wheel of the axle touches the road, else 0); then per wheel j: x_wheel{j}_m,
  // y_wheel{j}_m, F_static_wheel{j}_N, F_dynamic_wheel{j}_N, F_wheel{j}_N, Fx_wheel{j}_N, contact_wheel{j}.
  Table contact;
  Table motion;    // t_s, each coordinate and its rate, and the imposed-coordinate reactions
  WheelLayout wheels;                     // the layout the run used
  std::vector<double> static_load_N;      // per axle, at static equilibrium
  std::vector<double> peak_dynamic_N;     // per axle, max |F_dynamic|
  std::vector<double> static_wheel_N;     // per wheel, at static equilibrium
  std::vector<double> peak_dynamic_wheel_N;  // per wheel, max |F_dynamic|
  std::vector<LiftOff> lift_offs;
  Eigen::VectorXd q_static;               // free coordinates at static equilibrium
  long steps = 0, newton_iterations = 0, jacobians = 0;
  double wall_s = 0;
};

/// What run_vehicle and the stage's outputs will take: the tables' memory from the output rows and columns,
/// the integration's time from the steps and the system's own evaluation timed here (residual and
/// Jacobians at rest at t0), the outputs' time from the values written. Before the run allocates.
Estimate estimate_vehicle_run(VehicleSystem& sys, const RunOptions& opt);

/// Runs the system from static equilibrium at t0 (flat road under the wheels assumed there).
RunResult run_vehicle(VehicleSystem& sys, const RunOptions& opt);

/// Name of the rate column of a coordinate: "z_body_m" -> "z_body_dot_m_s".
std::string rate_column(std::string_view coordinate, std::string_view unit);

}  // namespace roadvib::vehicle
