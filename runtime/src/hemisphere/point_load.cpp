// Point-load mode (see point_load.hpp): mesher -> assembly -> Newmark or central difference -> receivers.
#include "roadvib/hemisphere/point_load.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "roadvib/common/error.hpp"
#include "roadvib/common/progress.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/fem/central_difference.hpp"
#include "roadvib/fem/newmark.hpp"
#include "roadvib/ground/ricker.hpp"
#include "roadvib/hemisphere/p2plus_system.hpp"

namespace roadvib::hemisphere {

std::string receiver_name(double d) { return fmt::format("r{:g}m", d); }

PointLoadCase resolved(const PointLoadCase& in) {
  PointLoadCase c = in;
  require(!c.layers.empty(), "--layers", "at least the half-space is needed");
  for (std::size_t i = 0; i + 1 < c.layers.size(); ++i)
    require(std::isfinite(c.layers[i].thickness_m) && c.layers[i].thickness_m > 0, fmt::format("--layers layer {}", i + 1),
            fmt::format("thickness must be positive, got {:g} m", c.layers[i].thickness_m));
  require(std::isfinite(c.f0_hz) && c.f0_hz > 0, "--ricker-f0-hz", "must be positive");
  require(std::isfinite(c.force_N), "--force-n", "must be finite");
  require(c.order == 1 || c.order == 2, "--order", "must be 1 or 2");
  require(c.scheme == "implicit" || c.scheme == "explicit", "--scheme",
          fmt::format("must be implicit or explicit, got '{}'", c.scheme));
  require(c.explicit_mass == "auto" || c.explicit_mass == "lumped" || c.explicit_mass == "consistent" ||
              c.explicit_mass == "nodal",
          "--explicit-mass", fmt::format("must be auto, lumped, consistent or nodal, got '{}'", c.explicit_mass));
  if (c.explicit_mass == "nodal")
    require(c.order == 2 && c.scheme == "explicit", "--explicit-mass",
            "nodal (the mass-lumped P2+ elements) needs --order 2 and --scheme explicit");
  if (c.explicit_mass == "auto") c.explicit_mass = c.order == 2 ? "consistent" : "lumped";
  require(std::isfinite(c.radius_m) && c.radius_m > 0, "--radius-m", "must be positive");
  require(c.t0_s >= 0 && c.duration_s >= 0 && c.dt_s >= 0 && c.fmax_hz >= 0 && c.size_m >= 0 && c.shell_thickness_m >= 0,
          "options", "--t0-s, --duration-s, --dt-s, --fmax-hz, --size-m must not be negative");
  require(!c.receiver_distances_m.empty(), "--receivers-m", "at least one receiver");
  double cs_min = 1e300;
  for (const auto& l : c.layers) cs_min = std::min(cs_min, l.material.cs_m_s());
  if (c.t0_s == 0) c.t0_s = 1.5 / c.f0_hz;
  if (c.fmax_hz == 0) c.fmax_hz = 2.5 * c.f0_hz;
  if (c.dt_s == 0 && c.scheme == "implicit") c.dt_s = 1.0 / (25.0 * c.fmax_hz);  // explicit: from the mesh, later
  if (c.size_m == 0) c.size_m = cs_min / c.fmax_hz / (c.order == 2 ? 5.0 : 10.0);
  if (c.shell_thickness_m == 0) c.shell_thickness_m = std::min(c.size_m, 0.1 * c.radius_m);
  const double r_max = *std::max_element(c.receiver_distances_m.begin(), c.receiver_distances_m.end());
  if (c.duration_s == 0) c.duration_s = c.t0_s + r_max / (0.9 * cs_min) + 2.0 / c.f0_hz;
  for (double d : c.receiver_distances_m)
    require(d >= 0 && d < c.radius_m - c.shell_thickness_m, "--receivers-m",
            fmt::format("receiver at {:g} m must lie inside the interior (radius {:g} m)", d, c.radius_m - c.shell_thickness_m));
  return c;
}

mesh::GroundMeshSpec point_load_mesh_spec(const PointLoadCase& c) {
  mesh::GroundMeshSpec spec;
  spec.radius_m = c.radius_m;
  spec.layer_depths_m.clear();
  spec.soil_layer_names.clear();
  double depth = 0;
  for (std::size_t i = 0; i < c.layers.size(); ++i) {
    const bool last = i + 1 == c.layers.size();
    if (!last) {
      depth += c.layers[i].thickness_m;
      spec.layer_depths_m.push_back(depth);
    }
    spec.soil_layer_names.push_back(last ? "halfspace" : fmt::format("layer_{}", i + 1));
  }
  spec.interior_size_m = c.size_m;
  spec.default_refined_regions = false;
  spec.refined_regions.clear();
  spec.shell_thickness_m = c.shell_thickness_m;
  spec.order = c.order;
  spec.road = false;
  spec.default_points = false;
  // The mesher makes requested surface points on x = 0, y <= 0 a polyline (the receiver line) and keeps
  // the load point only as an end of it: mirror images of the receivers at -y form that line (and keep the
  // mesh symmetric about the load); the receivers along +y are isolated requested vertices.
  spec.points = {{"load", {0, 0, 0}}};
  for (double d : c.receiver_distances_m)
    if (d > 0) {
      spec.points.push_back({receiver_name(d), {0, d, 0}});
      spec.points.push_back({"mirror_" + receiver_name(d), {0, -d, 0}});
    }
  return spec;
}

RegionMaterials point_load_materials(const PointLoadCase& c) {
  const mesh::GroundMeshSpec spec = point_load_mesh_spec(c);
  RegionMaterials mats;
  for (std::size_t i = 0; i < c.layers.size(); ++i) {
    const std::string& name = spec.soil_layer_names[i];
    mats[name] = c.layers[i].material;
    mats[name].name = name;
  }
  return mats;
}

namespace {

/// Implicit Newmark with the consistent mass (the paper's scheme): the effective matrix factorised once.
void step_implicit(const GroundSystem& sys, const Eigen::VectorXd& f_unit, const PointLoadCase& c, std::size_t n_steps,
                   PointLoadResult& res, std::ostream& log) {
  Stopwatch t;
  fem::NewmarkAverageAcceleration nm(sys.K, sys.C, sys.M, c.dt_s);
  res.factor_s = t.seconds();
  res.factor_nonzeros = nm.solver().stats().factor_nonzeros;
  log << fmt::format("system: {} unknowns, factor {} nonzeros, assembly {:.1f} s, factorisation {:.1f} s\n", res.n_dofs,
                     res.factor_nonzeros, res.assembly_s, res.factor_s);
  log << fmt::format("stepping: implicit Newmark, dt = {:g} s, {} steps to {:g} s\n", c.dt_s, n_steps,
                     static_cast<double>(n_steps) * c.dt_s);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(res.n_dofs);
  nm.initialise(zero, zero, ground::ricker(0, c.f0_hz, c.t0_s, c.force_N) * f_unit);
  res.recorder.record(0, nm.u().data(), nm.v().data(), nm.a().data());
  Progress progress("lamb: stepping", c.progress);
  t.restart();
  Eigen::VectorXd f(res.n_dofs);
  for (std::size_t n = 1; n <= n_steps; ++n) {
    const double tn = static_cast<double>(n) * c.dt_s;
    f = ground::ricker(tn, c.f0_hz, c.t0_s, c.force_N) * f_unit;
    nm.step(f);
    res.recorder.record(tn, nm.u().data(), nm.v().data(), nm.a().data());
    progress.update(static_cast<double>(n) / static_cast<double>(n_steps));
  }
  progress.finish();
  res.stepping_s = t.seconds();
}

fem::CentralDifferenceOptions explicit_options(const GroundSystem& sys, const PointLoadCase& c) {
  fem::CentralDifferenceOptions o;
  if (c.explicit_mass == "consistent") o.consistent_mass = &sys.M;
  return o;
}

/// The stable limits as CentralDifference computes them with explicit_options (deterministic Lanczos).
fem::StableStep explicit_stable_step(const GroundSystem& sys, const PointLoadCase& c) {
  if (c.explicit_mass != "consistent") return fem::compute_stable_step(sys.K, sys.C, sys.M_lumped);
  fem::ConsistentMassSolver ms(sys.M, sys.M_lumped, explicit_options(sys, c).mass_solve_tol);
  return fem::compute_stable_step(sys.K, sys.C, ms);
}

/// Explicit central difference. Diagonal mass: C (beta K and the ring dashpots, consistent) is treated by
/// the Chebyshev-implicit filter, which keeps ~0.9 of the undamped step (central_difference.hpp). Consistent
/// mass (order 2 by default): M a = r by conjugate gradients preconditioned by the HRZ diagonal, C lagged.
/// The state at t_n (u, centred v, a) is known after the step from t_n; it is recorded then.
void step_explicit(const GroundSystem& sys, const Eigen::VectorXd& f_unit, const PointLoadCase& c, std::size_t n_steps,
                   const fem::StableStep& stable, PointLoadResult& res) {
  fem::CentralDifferenceOptions o = explicit_options(sys, c);
  o.stable_step = stable;
  fem::CentralDifference cd(sys.K, sys.C, sys.M_lumped, Eigen::VectorXd(), c.dt_s, o);
  res.consistent_mass = cd.consistent_mass();
  const long mass_iterations_setup = cd.mass_solve_iterations();  // those of the stable-step Lanczos
  res.dt_stable_s = cd.dt_limit_s();
  res.damping_products_per_step = cd.damping_products_per_step();
  Progress progress("lamb: stepping", c.progress);
  const Stopwatch t;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(res.n_dofs);
  cd.initialise(zero, zero, ground::ricker(0, c.f0_hz, c.t0_s, c.force_N) * f_unit);
  Eigen::VectorXd f(res.n_dofs);
  for (std::size_t n = 0; n <= n_steps; ++n) {
    const double tn = static_cast<double>(n) * c.dt_s;
    f = ground::ricker(tn, c.f0_hz, c.t0_s, c.force_N) * f_unit;
    cd.step(f);
    res.recorder.record(tn, cd.u_prev().data(), cd.v_prev().data(), cd.a_prev().data());
    progress.update(static_cast<double>(n) / static_cast<double>(n_steps));
  }
  progress.finish();
  res.stepping_s = t.seconds();
  res.mass_iterations_per_step = static_cast<double>(cd.mass_solve_iterations() - mass_iterations_setup) /
                                 static_cast<double>(n_steps + 2);
}

}  // namespace

PointLoadResult run_point_load(const PointLoadCase& in, std::ostream& log) {
  PointLoadResult res;
  PointLoadCase c = resolved(in);
  const bool expl = c.scheme == "explicit";
  res.scheme = c.scheme;

  // What the run will take, before anything is meshed: refused when it would not fit.
  res.estimate = estimate_point_load(c);
  log << format_estimate(res.estimate) << "\n";
  log.flush();
  require_point_load_fits(c, res.estimate);
  const mesh::GroundMeshSpec spec = point_load_mesh_spec(c);
  const RegionMaterials mats = point_load_materials(c);
  Stopwatch t;
  const mesh::GroundMesh mesh = mesh::build_ground_mesh(spec, c.verbose);
  res.mesh_s = t.seconds();
  res.n_nodes = mesh.nodes.size();
  res.n_elements = mesh.n_elements();
  log << fmt::format("mesh: {} nodes, {} elements (order {}), radius {:g} m, size {:g} m, {:.1f} s\n", res.n_nodes,
                     res.n_elements, c.order, c.radius_m, c.size_m, res.mesh_s);

  t.restart();
  const bool p2plus = c.explicit_mass == "nodal";
  const GroundSystem sys = [&] {
    if (!p2plus) return assemble_ground_system(mesh, mats, {c.ring_dashpots, expl});
    P2PlusSystem p = assemble_p2plus_system(mesh, mats, c.ring_dashpots);
    log << fmt::format("elements: mass-lumped P2+ (tet15, wedge21): {} nodes added to the mesh's {}, {} elements\n",
                       p.n_added_nodes, p.n_mesh_nodes, p.n_elements);
    return std::move(p.system);
  }();
  std::vector<ReceiverSpec> rs;
  for (double d : c.receiver_distances_m) rs.push_back({receiver_name(d), {0, d, 0}});
  res.recorder = ground::ReceiverRecorder(locate_receivers(mesh, sys.dofs, rs));
  const Eigen::VectorXd f_unit = point_force(sys.dofs, mesh.node_sets.at("load").at(0), {0, 0, -1});
  res.assembly_s = t.seconds();
  res.n_dofs = sys.dofs.n_dofs();

  fem::StableStep stable;
  if (expl) {
    // The stable step of the scheme as CentralDifference will use it (same Lanczos estimate, deterministic).
    // Diagonal mass: with the Chebyshev damping filter at most 1 - sqrt((1 - eps)/(1 + eps)) ~ 10 % below
    // 2 / omega_max; consistent mass: the lagged limit with C.
    t.restart();
    stable = explicit_stable_step(sys, c);
    const fem::StableStep& st = stable;
    double limit = st.dt_lagged_s;
    if (c.explicit_mass != "consistent") {
      const double eps = fem::CentralDifferenceOptions{}.chebyshev_eps;
      limit = st.dt_undamped_s * std::sqrt((1 - eps) / (1 + eps));
    }
    if (c.dt_s == 0) c.dt_s = 0.95 * limit;
    res.factor_s = t.seconds();
    log << fmt::format("system: {} unknowns, assembly {:.1f} s, stable step {:.3g} s (omega_max {:.4g} rad/s, {:.1f} s)\n",
                       res.n_dofs, res.assembly_s, limit, st.omega_max_rad_s, res.factor_s);
  }
  res.input = c;
  res.dt_s = c.dt_s;
  res.resolution = resolution_check(mesh, mats, c.fmax_hz, c.f0_hz, 10.0, expl ? c.dt_s : 0.0);
  for (const auto& line : ground::format_resolution(res.resolution)) log << line << '\n';
  for (const auto& w : ground::resolution_warnings(res.resolution)) log << "warning: " << w << '\n';

  const auto n_steps = static_cast<std::size_t>(std::ceil(c.duration_s / c.dt_s - 1e-9));
  res.n_steps = n_steps;
  if (expl) {
    log << fmt::format("stepping: explicit central difference, {} mass, dt = {:g} s, {} steps to {:g} s\n",
                       c.explicit_mass, c.dt_s, n_steps, static_cast<double>(n_steps) * c.dt_s);
    step_explicit(sys, f_unit, c, n_steps, stable, res);  // InputError("--dt-s") above the stable limit
    log << fmt::format("stepping: stable limit {:.4g} s (dt / limit = {:.3f}), {} products with C per step\n",
                       res.dt_stable_s, c.dt_s / res.dt_stable_s, res.damping_products_per_step);
    if (res.consistent_mass)
      log << fmt::format("stepping: {:.1f} conjugate-gradient iterations per mass solve\n", res.mass_iterations_per_step);
  } else {
    step_implicit(sys, f_unit, c, n_steps, res, log);
  }
  res.peak_rss_mb = peak_rss_mb();
  log << fmt::format("stepping: {:.1f} s ({:.4f} s per step), peak memory {:.0f} MB\n", res.stepping_s,
                     res.stepping_s / static_cast<double>(std::max<std::size_t>(n_steps, 1)), res.peak_rss_mb);
  return res;
}

}  // namespace roadvib::hemisphere
