// The vehicle stage as a library call: its typed case (the vehicle case of runtime/vehicle plus the output
// folder and the roughness options), its schema (command line of truck_over_bump, its TOML case, the
// whole-run case's [vehicle] and [obstacle] sections and speed_km_h) and the run that writes its files.
#pragma once

#include <optional>
#include <string>

#include "roadvib/common/schema.hpp"
#include "roadvib/road/roughness.hpp"
#include "roadvib/vehicle/vehicle_case.hpp"

namespace roadvib::stages {

struct VehicleStageCase {
  vehicle::VehicleCase vehicle;
  std::string out = "results/truck_over_bump";
  std::string roughness_class;          // ISO 8608 class A..H ("": no roughness)
  std::optional<double> roughness_seed;  // default 1
  road::RoughnessSpec roughness;        // band 0.011 .. 2.83 cycle/m
  // Roughness tracks: "auto" (one for a planar model, two for a 3D one), "one" (the same under every wheel) or
  // "two" (left and right tracks with the isotropic coherence); road::roughness_tracks_from resolves it.
  std::string roughness_tracks = "auto";
};

/// Binds every key of the vehicle stage to `c`.
void vehicle_schema(Schema& s, VehicleStageCase& c);

/// Every check of `c` before the vehicle step runs (the model, its parameters, the speed, the obstacle and
/// its profile file, the roughness, the step sizes): the case applied to the model and checked, nothing run.
/// InputError naming the option ("--settle-s"; Schema::located names a case file's key). run_vehicle_stage
/// makes the same checks first; the pipeline calls it before its first stage.
void check_vehicle_case(const VehicleStageCase& c, const vehicle::ItemOrigin& origin = {});

/// Runs the vehicle step and writes contact_forces.csv, body_motion.csv, parameters.csv, modes.csv,
/// vehicle_summary.json, resolved_case.toml and contact_forces.png into c.out (staged: nothing is left
/// behind by a failure). `origin` names where model parameters were set ("parameters.NAME" -> "FILE:LINE").
void run_vehicle_stage(const VehicleStageCase& c, const vehicle::ItemOrigin& origin = {});

/// The model's parameters, one line each (name, default, unit, status, description): --list-params.
std::string model_parameter_list(const std::string& model);

}  // namespace roadvib::stages
