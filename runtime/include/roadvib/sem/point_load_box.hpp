// Point-load mode on the spectral-element box (the `lamb` example's default method): a layered or
// homogeneous half-space truncated to a box with absorbing faces, a downward Ricker point force at the
// surface centre, receivers on the surface along +y; explicit leapfrog. By default only one quarter is
// modelled (the load and the layers are symmetric about x = 0 and y = 0; symmetry planes carry u_x = 0 and
// u_y = 0) and the force on the corner node is F/4.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "roadvib/common/output_dir.hpp"
#include "roadvib/ground/layer.hpp"
#include "roadvib/ground/resolution.hpp"
#include "roadvib/sem/box_receivers.hpp"

namespace roadvib::sem {

struct PointLoadBoxCase {
  std::vector<ground::Layer> layers;  ///< top first; the last is the half-space
  double f0_hz = 15.0, t0_s = 0, force_N = 1000.0;
  std::vector<double> receiver_distances_m{4, 8, 12, 16, 20, 24};
  double duration_s = 0;     ///< 0 -> t0 + r_max / (0.9 Cs_min) + 2 / f0
  double fmax_hz = 0;        ///< 0 -> 2.5 f0
  double dt_s = 0;           ///< 0 -> 0.9 of the stable step
  int order = 4;             ///< polynomial order of the spectral elements
  double size_m = 0;         ///< element edge; 0 -> order lambda_S(f_max) / points_per_wavelength
  double points_per_wavelength = 6;  ///< GLL intervals per shear wavelength at f_max (default size)
  double extent_m = 0;       ///< half-width and depth of the box; 0 -> 1.5 r_max (at least 4 element sizes)
  bool quarter = true;       ///< model one quarter (symmetry planes x = 0, y = 0)
  bool progress = true;
  int snapshot_every = 0;              ///< VTU snapshot every N steps (0: none)
  std::string snapshot_part = "surface";  ///< surface | volume
};

/// Defaults filled in, inputs validated (InputError naming the option).
PointLoadBoxCase resolved(const PointLoadBoxCase& c);

struct PointLoadBoxResult {
  PointLoadBoxCase input;  ///< resolved
  ground::ReceiverRecorder recorder;
  std::size_t n_elements = 0, n_nodes = 0, n_dofs = 0, n_steps = 0;
  double dt_s = 0, stable_dt_s = 0, setup_s = 0, stepping_s = 0;
  double peak_rss_mb = 0;
  ground::ResolutionReport resolution;
  std::vector<std::string> warnings;    ///< those of the resolution report
};

/// Builds the box, steps and records; log lines go to `log`; snapshots (if asked for) into `dir`.
PointLoadBoxResult run_point_load_box(const PointLoadBoxCase& c, std::ostream& log, OutputDir* dir = nullptr);

}  // namespace roadvib::sem
