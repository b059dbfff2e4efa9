// The vehicle step as a user describes it (model parameters, tyre model, obstacle, speed, time
// stepping) and its validation; shared by truck_over_bump, the benchmarks, the tests and the pipeline.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "roadvib/road/profile_spec.hpp"
#include "roadvib/road/road_tracks.hpp"
#include "roadvib/tyre/tyre_model.hpp"
#include "roadvib/vehicle/vehicle_run.hpp"

namespace roadvib::vehicle {

struct VehicleCase {
  std::string model = "truck_2d";
  std::map<std::string, double> parameters;  // overrides of model parameters by name
  std::string tyre = "disc";                  // point | disc | cam
  double speed_kmh = 30.0;                    // constant forward speed (seed: validation case)
  std::optional<double> x0_m;                 // front axle at t = 0 (default: the model's x0_m)
  road::ProfileSpec road;                     // obstacle (default: the validation plateau)
  std::optional<double> duration_s;           // default: until the last axle is settle_s past the obstacle
  double settle_s = 1.0;
  double dt_s = 1e-4;                         // integration step
  double output_dt_s = 5e-4;                  // output step of the contact forces (2 kHz)
  double rho_inf = 1.0;                       // generalized-alpha: 1 = trapezoidal (no numerical damping)
  double contact_length_m = 0.20;             // tyre contact patch length (representative), cam model
  double cam_exponent = 1.8;                  // c_e of the elliptical cam (Schmeitz)
  std::optional<double> cam_ls_m;             // tandem cam spacing (default 0.8 x contact length)
  std::optional<double> track_width_m;        // planar models: wheel centre to wheel centre (default 2 m)
  bool progress = true;
};

/// Where the case's items came from, for error messages: item -> "file:line" (optional).
using ItemOrigin = std::map<std::string, std::string>;

/// A ready-to-run vehicle step.
struct PreparedVehicle {
  road::Road road;  // the road as described (obstacles, their lateral extent, roughness tracks)
  std::vector<std::shared_ptr<const road::Profile>> tyre_profiles;  // the road under each tyre
  std::unique_ptr<VehicleSystem> system;
  RunOptions run;
  std::vector<std::string> representative;  // names of parameters left at representative defaults
  std::vector<std::string> warnings;
};

/// Applies the case to `model` (parameters, speed, x0), validates everything (unknown parameter,
/// negative mass or stiffness, speed <= 0, bad obstacle, step sizes) and builds the system.
/// Throws InputError naming the item. `model` must outlive the result.
PreparedVehicle prepare_vehicle(MultibodyModel& model, const VehicleCase& c, const ItemOrigin& origin = {});

}  // namespace roadvib::vehicle
