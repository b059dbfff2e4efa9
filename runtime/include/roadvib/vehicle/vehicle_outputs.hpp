// Writes the results of a vehicle step into an output directory: contact_forces.csv (the ground
// step's input), body_motion.csv, parameters.csv, modes.csv, vehicle_summary.json and contact_forces.png.
#pragma once

#include <string>
#include <vector>

#include "roadvib/common/output_dir.hpp"
#include "roadvib/vehicle/vehicle_case.hpp"

namespace roadvib::vehicle {

struct VehicleReport {
  const MultibodyModel& model;
  const VehicleCase& vcase;
  const PreparedVehicle& prepared;
  const RunResult& result;
  const Linearisation& lin;
  const Estimate* estimate = nullptr;  ///< made before the run (vehicle_summary.json "estimate")
};

/// Writes every file into `out` (staged: nothing is final until out.commit()).
void write_vehicle_outputs(OutputDir& out, const VehicleReport& r);

/// Factor of the static wheel load beyond which a wheel's peak dynamic force is called implausible.
inline constexpr double kImplausibleDynamicFactor = 1.5;

/// The run's warnings: the preparation's (tyre model limits), then the plausibility of the result: a wheel
/// that leaves the road (the force is zero there: the tyre cannot pull), a dynamic force beyond
/// kImplausibleDynamicFactor times the wheel's static load. In vehicle_summary.json ("warnings"), the text
/// summary and, through the pipeline, summary.json.
std::vector<std::string> vehicle_warnings(const VehicleReport& r);

/// A short human-readable summary (static loads, peak dynamic forces, modes, lift-off, data status).
std::string vehicle_summary_text(const VehicleReport& r);

}  // namespace roadvib::vehicle
