// What the ground stage's two routes share (the moving-load run and the Green's functions): the checked
// options, the force file and its time window, the box around the load path and the receivers, the
// plausibility warnings, the resolution and damping report, the estimate (memory checked, time), and the
// run's files beside receivers.csv.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "ground_stage.hpp"
#include "roadvib/common/estimate.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/common/resources.hpp"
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
  GroundBorder border;                  ///< its absorbing layer and margins as resolved (ground_border)
  double damping_cutoff_hz = 0;         ///< 0: Kelvin-Voigt
  std::string wheels;                   ///< the loads line's wheels
  Stopwatch clock;                      ///< started when the stage began (the estimate's "setup so far")
  double rss_start_mb = 0;              ///< resident once the forces are read (the estimate's base)
  /// Plausibility of the forces and the receivers (plausibility.hpp), printed when found; in run.json.
  std::vector<std::string> warnings;
};

/// Checks the options (InputError naming each as the user wrote it), reads the force file and plans the box.
GroundSetup prepare_ground(const GroundCase& c);

struct ModelReport {
  std::vector<std::string> resolution, warnings;
  Estimate estimate;  ///< memory and time of what remains of the stage (run.json "estimate")
};

/// Prints the resolution and damping report of `model` with `steps`, and the estimate of `runs` runs of
/// `n_steps` steps (0: n_records) recording `n_records` samples of `n_receivers` receivers (the moving-load
/// run: one run, every step recorded): the memory (refused with the figures when it would not fit) and the
/// time (the kernel timed on this model; the time since `s` was prepared is its "setup so far"), with the
/// parts of `extra` added (what the route does besides stepping).
ModelReport report_model(const GroundCase& c, const GroundSetup& s, const sem::GroundModel& model,
                         const sem::GroundSteps& steps, std::size_t n_records, std::size_t n_receivers,
                         std::size_t runs = 1, std::size_t n_steps = 0, const Estimate& extra = {});

/// receivers.csv of a moving-load run recorded every step of dt: block means of output_dt / dt steps (rounded;
/// output_dt 0: every step; an incomplete last block dropped), the times shifted by t0 (the force file's time).
Table decimated_receivers(const ground::ReceiverRecorder& recorder, double dt_s, double output_dt_s, double t0_s);

/// The line every route prints before its run: the soil, road, patch and track are representative data.
void print_representative_data_notice();

/// resolution.txt, case.toml and run.json (the fields both routes write, then `extra`'s) into `dir`.
void write_run_files(OutputDir& dir, const GroundCase& c, const GroundSetup& s, const ModelReport& report,
                     const nlohmann::json& extra);

/// Soil layers -> materials (beta = eta / (2 pi f_eta), paper eq. 3).
std::vector<ground::Layer> soil_materials(const std::vector<LayerSpec>& layers, double f_eta);

}  // namespace roadvib::stages
