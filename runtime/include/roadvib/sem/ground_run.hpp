// The ground step for moving tyre loads: the layered soil and road on the spectral-element box,
// the vehicle step's contact forces as moving pressures, explicit leapfrog, receivers and snapshots.
//
// The sustained weight without drift: with pure dashpots a static load drives the model at
// a constant velocity ~ P / (rho c A). Here, with the total force, (a) the absorbing faces get the springs of
// the viscous-spring boundary (ElasticBox::set_boundary_springs: K = alpha G / R per unit area, Liu et al.
// 2006; the caller sets them on the model), so a standing load settles to a static
// deflection, and (b) the loads are switched on smoothly (raised cosine
// over ramp_s) while the truck is still on the flat road, so that the switch-on transient has decayed before
// the obstacle. With the dynamic part only there is no sustained load at all.
#pragma once

#include <array>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "roadvib/common/output_dir.hpp"
#include "roadvib/sem/box_receivers.hpp"
#include "roadvib/sem/ground_model.hpp"
#include "roadvib/sem/moving_load.hpp"
#include "roadvib/sem/run_checkpoint.hpp"

namespace roadvib::sem {

/// The time steps of a ground run: dt, and the substeps of the road's elements under local time stepping
/// (ExplicitStepper, Diaz and Grote 2009): the asphalt's stable step is ~20 times the soil's smaller.
struct GroundSteps {
  double dt_s = 0, stable_dt_s = 0, lambda_max = 0;
  double damping_tau_s = 0;                ///< band-limited damping's low-pass (0: Kelvin-Voigt, ExplicitStepper)
  int substeps = 1;
  std::vector<std::uint8_t> fine_element;  ///< empty: no local time stepping
};

/// dt (0.9 of the stable step unless dt_s > 0) and, with a road and local_time_stepping, the substeps;
/// damping_cutoff_hz > 0: band-limited damping above that frequency (ExplicitStepper's header).
GroundSteps plan_ground_steps(const GroundModel& model, double dt_s = 0, bool local_time_stepping = true,
                              double damping_cutoff_hz = 0);

struct GroundRunCase {
  double t_begin_s = 0;        ///< start of the ground run, in the force file's time
  double duration_s = 0;
  double ramp_s = 0.5;         ///< raised-cosine switch-on of the loads (0: none)
  double dt_s = 0;             ///< 0: 0.9 of the stable step
  bool local_time_stepping = true;  ///< substeps for the road's elements (when the model has a road)
  double damping_cutoff_hz = 0;     ///< > 0: band-limited damping (beta K on the velocity low-passed there)
  GroundSteps steps;           ///< planned steps (plan_ground_steps); dt_s == 0 here: planned in the run
  std::vector<std::pair<std::string, std::array<double, 3>>> receivers;
  int snapshot_every = 0;      ///< surface VTU every N steps (0: none)
  /// Record block means of this many steps (at the block's mean time; an incomplete last block is dropped),
  /// as receivers.csv's output_dt does: 1 records every step. Large receiver sets stay small in memory.
  int record_block = 1;
  bool progress = true;
  std::string label = "ground_response";
  /// Checkpoints (run_checkpoint.hpp): every checkpoint.every_s of wall-clock time, when interrupted (SIGINT,
  /// SIGTERM: the state after the last whole step), and at the end (the records only, so that a job that
  /// runs this run again resumes it at once); remove_checkpoint() once its results are safe. With resume,
  /// the run continues from the file when it holds this run (its key), and starts from the beginning when
  /// there is none; a file of another run is an InputError naming the first difference.
  CheckpointPolicy checkpoint;
};

/// Removes a run's checkpoint file and the snapshots it kept (after the run's results are committed).
void remove_checkpoint(const CheckpointPolicy& policy);

struct GroundRunResult {
  ground::ReceiverRecorder recorder;
  std::size_t n_elements = 0, n_void = 0, n_layered = 0, n_nodes = 0, n_dofs = 0, n_steps = 0;
  double dt_s = 0, stable_dt_s = 0, setup_s = 0, stepping_s = 0, peak_rss_mb = 0;
  int substeps = 1;
  std::size_t resumed_step = 0;  ///< the step a checkpoint resumed from (0: from the start)
  std::size_t checkpoints = 0;   ///< checkpoints written (the final one included)
  std::size_t halo_updates = 0;  ///< split over processes: ghost-plane exchanges (0 on one process)
  double halo_s = 0;             ///< and their seconds on the slowest rank
};

/// Steps the model under `loads` (whose forces are read at t_begin + t). Times in the recorder run from 0
/// (add t_begin for the force file's time). Snapshots go to `dir` when given.
GroundRunResult run_ground(const GroundModel& model, const MovingTyreLoads& loads, const GroundRunCase& c,
                           std::ostream& log, OutputDir* dir = nullptr);

/// A generic loaded run: `load(t, out)` appends nodal forces at time t (run time, from 0).
GroundRunResult run_ground_loaded(const GroundModel& model,
                                  const std::function<void(double, std::vector<std::pair<std::size_t, double>>&)>& load,
                                  const GroundRunCase& c, std::ostream& log, OutputDir* dir = nullptr);

}  // namespace roadvib::sem
