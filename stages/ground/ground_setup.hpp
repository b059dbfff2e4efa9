// What the ground stage's two routes share (the moving-load run and the Green's functions): the checked
// options, the force file and its time window, the box around the load path and the receivers, the
// resolution and damping report, the memory check, and the run's files beside receivers.csv.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "ground_stage.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/sem/contact_forces.hpp"
#include "roadvib/sem/ground_model.hpp"
#include "roadvib/sem/ground_run.hpp"
#include "roadvib/sem/moving_load.hpp"

namespace roadvib::stages {

struct GroundSetup {
  sem::LoadPart load_part = sem::LoadPart::total;
  sem::WheelForces forces;
  std::vector<double> distances_m;      ///< receivers, m from the centre line (receiver at y = -d)
  double t0_s = 0, duration_s = 0;      ///< run window, force file's time
  double x_lo_m = 0, x_hi_m = 0;        ///< the wheels' x range over the run (box frame)
  std::vector<std::pair<double, double>> wheel_y_m;  ///< each wheel's y range over the run
  sem::GroundModelSpec model;           ///< the moving-load run's box
  double damping_cutoff_hz = 0;         ///< 0: Kelvin-Voigt
  std::string wheels;                   ///< the loads line's wheels
};

/// Checks the options (InputError naming each as the user wrote it), reads the force file and plans the box.
GroundSetup prepare_ground(const GroundCase& c);

struct ModelReport {
  std::vector<std::string> resolution, warnings;
};

/// Prints the resolution and damping report of `model` with `steps`, checks the memory of a run of
/// `n_steps` steps with `n_receivers` receivers (refused with the figures when it would not fit).
ModelReport report_model(const GroundCase& c, const sem::GroundModel& model, const sem::GroundSteps& steps,
                         std::size_t n_steps, std::size_t n_receivers);

/// resolution.txt, case.toml and run.json (the fields both routes write, then `extra`'s) into `dir`.
void write_run_files(OutputDir& dir, const GroundCase& c, const GroundSetup& s, const ModelReport& report,
                     const nlohmann::json& extra);

/// Soil layers -> materials (beta = eta / (2 pi f_eta), paper eq. 3).
std::vector<ground::Layer> soil_materials(const std::vector<LayerSpec>& layers, double f_eta);

}  // namespace roadvib::stages
