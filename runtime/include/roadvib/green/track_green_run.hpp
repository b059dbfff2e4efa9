// One Green's-function run of the spectral-element ground model: a band-limited unit impulse (green/pulse.hpp)
// on one tyre patch centred at (x = 0, track_y_m), the response recorded at the GLL nodes of the surface
// elements from x = 0 to x_max_m on each receiver's line y = -d (green/track_green.hpp). The model must have
// an element edge at x = 0 and reach at least x_max_m; its x range and faces are the caller's (the ground
// stage gives it the moving-load run's margins). With a twin track, a second patch at (x = 0, twin_track_y_m)
// takes the same impulse: the run gives a paired entry (green/track_green.hpp).
#pragma once

#include <limits>
#include <ostream>
#include <vector>

#include "roadvib/green/track_green.hpp"
#include "roadvib/sem/ground_model.hpp"
#include "roadvib/sem/ground_run.hpp"

namespace roadvib::green {

struct TrackGreenRun {
  double track_y_m = 0;
  double twin_track_y_m = std::numeric_limits<double>::quiet_NaN();  ///< NaN: one patch
  /// The load's centre along x (0 for Green's functions; elsewhere to measure, against the run at 0, how well
  /// the grid and the model's invariance along x hold: the series stay on the grid from the edge at x = 0).
  double load_x_m = 0;
  double patch_length_m = 0.20, patch_width_m = 0.25;
  std::vector<double> receiver_distance_m;  ///< receiver lines at y = -d
  double x_max_m = 0;      ///< record from x = 0 to at least here (rounded up to the next element edge)
  double duration_s = 0;   ///< series length after zero lag
  PulseSpec pulse;         ///< design_pulse(...)
  double output_dt_s = 1e-3;  ///< sampling: block means of round(output_dt / dt) steps
  double fmax_hz = 0;      ///< the model's resolution target (stored)
  /// Steps (plan_ground_steps), damping, progress and label; its receivers, duration, ramp and t_begin are
  /// set by the run.
  sem::GroundRunCase run;
};

/// Runs the impulse and returns the functions (key_text and key_hash left to the caller).
TrackGreen run_track_green(const sem::GroundModel& model, const TrackGreenRun& spec, std::ostream& log);

}  // namespace roadvib::green
