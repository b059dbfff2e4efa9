// Point-load mode of the ground step (the `lamb` example): a layered or homogeneous
// half-space on the mesher's hemisphere (no road) with its absorbing ring, a Ricker point force at the
// surface centre pointing down (-z), receivers on the surface along +y; implicit Newmark (consistent mass,
// the paper's scheme) or explicit central difference (diagonal mass: row sums for tet4 and wedge6, HRZ for
// tet10 and wedge15; stable step from the mesh and the damping, fem/central_difference.hpp).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "roadvib/common/estimate.hpp"
#include "roadvib/ground/layer.hpp"
#include "roadvib/hemisphere/assembly.hpp"
#include "roadvib/hemisphere/receivers.hpp"
#include "roadvib/hemisphere/resolution.hpp"

namespace roadvib::hemisphere {

struct PointLoadCase {
  std::vector<ground::Layer> layers;  ///< top first; the last is the half-space
  double f0_hz = 15.0;              ///< Ricker centre frequency
  double t0_s = 0;                  ///< Ricker delay; 0 -> 1.5 / f0
  double force_N = 1000.0;          ///< F0
  std::vector<double> receiver_distances_m{4, 8, 12, 16, 20, 24};
  double duration_s = 0;            ///< 0 -> t0 + r_max / (0.9 Cs_min) + 2 / f0
  std::string scheme = "implicit";  ///< "implicit" (Newmark average acceleration) or "explicit" (central difference)
  /// Mass of the explicit scheme: "auto" (consistent for order 2, lumped for order 1), "lumped" (row sums /
  /// HRZ diagonal) or "consistent" (conjugate-gradient mass solve each step). The HRZ diagonal of tet10 and
  /// wedge15 is exact for linear fields only: at a few nodes per wavelength it is far less accurate than the
  /// consistent mass (216-248 % against 28-38 % on test_lamb_scaled's case), hence "auto". "nodal" (order 2):
  /// the mesh enriched into the mass-lumped P2+ elements (hemisphere/p2plus_system.hpp), whose diagonal
  /// mass keeps the consistent mass's accuracy without a mass solve.
  std::string explicit_mass = "auto";
  double dt_s = 0;                  ///< 0 -> implicit: 1 / (25 f_max) (Newmark period error ~0.5 % at f_max:
                                    ///<      (omega dt)^2 / 12); explicit: 0.95 of the stable limit
  bool ring_dashpots = true;        ///< false: the ring's outer faces are left free (tests of the border)
  double fmax_hz = 0;               ///< 0 -> 2.5 f0
  double radius_m = 30.0;
  double size_m = 0;                ///< interior element edge; 0 -> lambda_S(f_max) / 5 (order 2) or / 10 (order 1)
  int order = 2;                    ///< 1: tet4 + wedge6, 2: tet10 + wedge15
  double shell_thickness_m = 0;     ///< 0 -> min(size, radius / 10)
  bool verbose = false;             ///< mesher stage lines
  bool progress = true;             ///< progress line while stepping
};

/// The defaults filled in and the inputs validated (InputError naming the option).
PointLoadCase resolved(const PointLoadCase& c);

/// Receiver name for a distance: 8 -> "r8m", 2.5 -> "r2.5m".
std::string receiver_name(double distance_m);

/// The mesher's input for a resolved case: no road, soil layers "layer_1", ... and "halfspace", the load
/// point at the origin and the receivers (with mirror images along -y) as requested nodes.
mesh::GroundMeshSpec point_load_mesh_spec(const PointLoadCase& resolved_case);
/// The material of every soil region of point_load_mesh_spec.
RegionMaterials point_load_materials(const PointLoadCase& resolved_case);

struct PointLoadResult {
  PointLoadCase input;              ///< resolved
  ground::ReceiverRecorder recorder;
  ground::ResolutionReport resolution;
  std::size_t n_nodes = 0, n_elements = 0;
  long n_dofs = 0, factor_nonzeros = 0;  ///< factor_nonzeros: implicit only
  std::string scheme;                   ///< "implicit" or "explicit"
  double dt_s = 0;                      ///< the step used [s]
  double dt_stable_s = 0;               ///< explicit: the stable limit of the scheme at that step [s]; implicit: 0
  int damping_products_per_step = 0;    ///< explicit: products with C per step (Chebyshev degree)
  bool consistent_mass = false;         ///< explicit: the consistent mass was used (explicit_mass resolved)
  double mass_iterations_per_step = 0;  ///< explicit, consistent mass: conjugate-gradient iterations per step
  /// mesh, assembly (with receivers and load), factorisation (implicit) or stable-step estimate (explicit),
  /// stepping [s]
  double mesh_s = 0, assembly_s = 0, factor_s = 0, stepping_s = 0;
  std::size_t n_steps = 0;
  Estimate estimate;        ///< made before meshing (estimate_point_load)
  double peak_rss_mb = 0;   ///< the process's peak resident size at the end
};

/// What run_point_load will take for a resolved case, before anything is meshed: the mesh from its sizes
/// (mesh/mesh_estimate.hpp), its unknowns and, per scheme, the matrices and the Cholesky factor's fill
/// (implicit) or the explicit scheme's arrays and steps; the memory and the time of every phase.
Estimate estimate_point_load(const PointLoadCase& resolved_case);
/// InputError("--size-m") when the estimate exceeds the memory available (roadvib::require_memory), with the
/// figures and the options that reduce them.
void require_point_load_fits(const PointLoadCase& resolved_case, const Estimate& e);

/// Meshes, assembles, steps and records. Log lines (resolution check, sizes, timings) go to `log`.
PointLoadResult run_point_load(const PointLoadCase& c, std::ostream& log);

}  // namespace roadvib::hemisphere
