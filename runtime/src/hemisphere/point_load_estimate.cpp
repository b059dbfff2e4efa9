// What the hemisphere's point-load run will take, from its sizes before anything is meshed (see
// point_load.hpp): the mesh from the size field (mesh/mesh_estimate.hpp), the system's unknowns, and per
// scheme the matrices, the Cholesky factor's fill (implicit) or the explicit scheme's vectors, with the time
// of each phase.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "roadvib/common/error.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/hemisphere/point_load.hpp"
#include "roadvib/mesh/mesh_estimate.hpp"

namespace roadvib::hemisphere {

namespace {

// Measured on this route's meshes (CHOLMOD's supernodal factor after its fill-reducing ordering, Eigen's
// sparse matrices): the factor's nonzeros as kFillScale * n^kFillExponent for n unknowns; bytes per factor
// nonzero (value and row index); bytes per unknown of the assembled system (K, C, M and the effective
// matrix; tet10 rows hold about twice the entries of tet4 rows) and of the explicit scheme (its matrices and
// vectors), the mesh included; the process's base. The mesher's own peak (CGAL's triangulation, released
// before the assembly) counts where it exceeds them.
constexpr double kFillScale = 5.48, kFillExponent = 1.445;
constexpr double kBytesPerFactorNonzero = 12;
constexpr double kImplicitBytesPerDof[2] = {2500, 3600};  // order 1, 2
constexpr double kExplicitBytesPerDof[2] = {1450, 1750};
constexpr double kBaseMb = 20;
// Rates of the same runs: assembly per unknown, s; the factorisation and an implicit step (two triangular
// solves and the products) as power laws of the factor's nonzeros through a reference run (a small factor
// fits the caches: its nonzeros cost less); per (order 1, order 2) x (lumped, consistent mass) an explicit
// step and its stable-step estimate per unknown (the consistent mass: conjugate gradients in every step and
// every Lanczos product), s, and the explicit step in units of h / c_p (element edge over the fastest
// compression speed), as the run chooses it from its stable-step estimate.
constexpr double kAssemblyPerDof = 12e-6;
constexpr double kReferenceFactorNonzeros = 149.2e6;
constexpr double kReferenceFactorS = 28.3, kFactorTimeExponent = 1.064;
constexpr double kReferenceImplicitStepS = 0.233, kImplicitStepExponent = 1.175;
constexpr double kExplicitStepPerDof[2][2] = {{61e-9, 216e-9}, {67e-9, 740e-9}};
constexpr double kStableStepPerDof[2][2] = {{1.9e-6, 18e-6}, {1.4e-6, 64e-6}};
constexpr double kExplicitStepCourant[2][2] = {{0.267, 0.140}, {0.0707, 0.0443}};

/// The run's resolved mesh spec (InputError from the mesher's checks, named as the options).
mesh::GroundMeshSpec mesh_spec(const PointLoadCase& c) { return mesh::resolved(point_load_mesh_spec(c)); }

}  // namespace

Estimate estimate_point_load(const PointLoadCase& c) {
  const mesh::MeshEstimate m = mesh::estimate_mesh(mesh_spec(c));
  const double n = 3 * m.nodes;
  const int o = c.order == 2 ? 1 : 0;
  const bool implicit = c.scheme == "implicit", consistent = c.explicit_mass == "consistent";
  double cp_max = 0;
  for (const auto& l : c.layers) cp_max = std::max(cp_max, l.material.cp_m_s());
  const int mass = consistent ? 1 : 0;
  const double dt = implicit || c.dt_s > 0 ? c.dt_s : kExplicitStepCourant[o][mass] * c.size_m / cp_max;
  const double steps = std::ceil(c.duration_s / dt);
  constexpr double MB = 1024.0 * 1024.0;
  Estimate e;
  e.add_time("meshing", m.resources.time_part_s("meshing"));
  e.add_time("assembly", kAssemblyPerDof * n);
  std::string basis = fmt::format("{}; {:.2g} unknowns", mesh::format_mesh_counts(m), n);
  if (implicit) {
    const double fill = kFillScale * std::pow(n, kFillExponent);
    e.add_memory("system", kImplicitBytesPerDof[o] * n / MB).add_memory("factor", kBytesPerFactorNonzero * fill / MB);
    const double scale = fill / kReferenceFactorNonzeros;
    e.add_time("factorisation", kReferenceFactorS * std::pow(scale, kFactorTimeExponent));
    e.add_time("stepping", steps * kReferenceImplicitStepS * std::pow(scale, kImplicitStepExponent));
    basis += fmt::format(", a Cholesky factor of about {:.2g} nonzeros", fill);
  } else {
    e.add_memory("system", kExplicitBytesPerDof[o] * n / MB);
    e.add_time("stable step", kStableStepPerDof[o][mass] * n);
    e.add_time("stepping", steps * kExplicitStepPerDof[o][mass] * n);
    basis += fmt::format(", {:.0f} explicit steps", steps);
  }
  e.add_memory("records", steps * (9.0 * double(c.receiver_distances_m.size()) + 1) * 8 / MB);
  const double mesher = m.resources.memory_part_mb("mesher"), run = e.total_mb();
  if (mesher > run) e.add_memory("meshing beyond", mesher - run);
  e.add_memory("base", kBaseMb);
  e.basis = basis;
  return e;
}

void require_point_load_fits(const PointLoadCase& c, const Estimate& e) {
  const double avail = available_memory_mb();
  if (!(avail > 0) || e.total_mb() <= kUsableMemoryFraction * avail) return;
  // The finest element edge that would fit (bisection on the estimate; the shell follows the size).
  const auto fits = [&](double h) {
    PointLoadCase k = c;
    k.size_m = h, k.shell_thickness_m = std::min(h, 0.1 * k.radius_m);
    try {
      return estimate_point_load(k).total_mb() <= kUsableMemoryFraction * avail;
    } catch (const InputError&) {
      return false;
    }
  };
  std::string coarser;
  double lo = c.size_m, hi = 0.25 * c.radius_m;
  if (fits(hi)) {
    for (int i = 0; i < 30 && hi - lo > 0.01 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fits(mid) ? hi : lo) = mid;
    }
    coarser = fmt::format("; {:.2g} m would fit", hi);
  }
  require_memory(e, "--size-m",
                 fmt::format("{}: a larger --size-m (now {:g} m{}), a smaller --radius-m (now {:g} m) or a lower "
                             "--fmax-hz{}",
                             e.basis, c.size_m, coarser, c.radius_m,
                             c.scheme == "implicit" ? ", or --scheme explicit (no factor)" : ""));
}

}  // namespace roadvib::hemisphere
