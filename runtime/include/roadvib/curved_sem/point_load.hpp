// Lamb's problem on the hexahedral hemisphere (the `lamb` example's --mesh hemisphere --elements hexahedral):
// a layered or homogeneous half-space on curved spectral elements (mesh/hex_hemisphere.hpp) with dashpots on
// the sphere, a downward Ricker point force on the surface centre node (F / 4 on a quarter model), receivers on
// the surface along +y, explicit leapfrog.
#pragma once

#include <ostream>
#include <vector>

#include "roadvib/common/estimate.hpp"
#include "roadvib/ground/layer.hpp"
#include "roadvib/ground/receivers.hpp"

namespace roadvib::curved_sem {

struct HexPointLoadCase {
  std::vector<ground::Layer> layers;  ///< top first; the last is the half-space
  double f0_hz = 15.0, t0_s = 0, force_N = 1000.0;
  std::vector<double> receiver_distances_m{4, 8, 12, 16, 20, 24};
  double duration_s = 0;    ///< 0 -> t0 + r_max / (0.9 Cs_min) + 2 / f0
  double fmax_hz = 0;       ///< 0 -> 2.5 f0
  double dt_s = 0;          ///< 0 -> 0.9 of the stable step
  int order = 4;
  double size_m = 0;        ///< core element edge; 0 -> order lambda_S(f_max) / points_per_wavelength
  double points_per_wavelength = 6;
  /// Radius of the sphere; 0 -> 2 r_max (the dashpots' echo of the surface wave then reaches the farthest
  /// receiver after its arrivals' window: at 1.5 r_max it enters the window of Lamb's case at 24 m).
  double radius_m = 0;
  double core_m = 0;        ///< the core's half-width; 0 -> R / 2.5
  double radial_size_m = 0; ///< element length along the rays; 0 -> size_m
  bool quarter = true;
  bool progress = true;
};

/// Defaults filled in, inputs validated (InputError naming the option).
HexPointLoadCase resolved(const HexPointLoadCase& c);

struct HexPointLoadResult {
  HexPointLoadCase input;  ///< resolved
  ground::ReceiverRecorder recorder;
  std::size_t n_elements = 0, n_nodes = 0, n_dofs = 0, n_steps = 0;
  double dt_s = 0, stable_dt_s = 0, setup_s = 0, stepping_s = 0, peak_rss_mb = 0;
  double min_edge_m = 0, max_edge_m = 0;
  Estimate estimate;
};

/// The memory and time of a resolved case, before anything is built (the time from a per-point cost).
Estimate estimate_hex_point_load(const HexPointLoadCase& resolved_case);

/// Meshes, builds, steps and records; log lines go to `log`.
HexPointLoadResult run_hex_point_load(const HexPointLoadCase& c, std::ostream& log);

}  // namespace roadvib::curved_sem
