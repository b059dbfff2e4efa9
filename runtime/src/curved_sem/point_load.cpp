// Lamb's problem on the hexahedral hemisphere: the mesh through the layer interfaces, curved spectral
// elements, the Ricker point force on the centre node, receivers along +y, leapfrog with a progress line.
#include "roadvib/curved_sem/point_load.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/common/progress.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/curved_sem/curved_stepper.hpp"
#include "roadvib/ground/ricker.hpp"
#include "roadvib/mesh/hex_hemisphere.hpp"

namespace roadvib::curved_sem {

namespace {

mesh::HexHemisphereSpec mesh_spec(const HexPointLoadCase& c) {
  mesh::HexHemisphereSpec s;
  s.radius_m = c.radius_m, s.core_m = c.core_m, s.size_m = c.size_m, s.radial_size_m = c.radial_size_m;
  s.quarter = c.quarter;
  s.z_breaks_m = ground::interface_z(c.layers);
  return s;
}

/// Stepping cost per GLL point and step before the model exists, s (two threads on this machine kind; the run
/// replaces it by the product timed on its model).
constexpr double kSecondsPerPointStep = 2.5e-8;

}  // namespace

HexPointLoadCase resolved(const HexPointLoadCase& in) {
  HexPointLoadCase c = in;
  require(!c.layers.empty(), "--layers", "at least one layer (the half-space)");
  require(std::isfinite(c.f0_hz) && c.f0_hz > 0, "--ricker-f0-hz", "must be positive");
  require(std::isfinite(c.force_N), "--force-n", "must be finite");
  require(c.order >= 1 && c.order <= 8, "--order", fmt::format("the spectral-element order must be 1..8, got {}", c.order));
  require(c.t0_s >= 0 && c.duration_s >= 0 && c.dt_s >= 0 && c.fmax_hz >= 0 && c.size_m >= 0 && c.radius_m >= 0 &&
              c.core_m >= 0 && c.radial_size_m >= 0,
          "options", "--t0-s, --duration-s, --dt-s, --fmax-hz, --size-m, --radius-m, --core-m, --radial-size-m must not be negative");
  require(c.points_per_wavelength > 0, "--points-per-wavelength", "must be positive");
  require(!c.receiver_distances_m.empty(), "--receivers-m", "at least one receiver");
  for (double r : c.receiver_distances_m) require(r > 0 && std::isfinite(r), "--receivers-m", "distances must be > 0");
  const double cs_min = ground::slowest_shear_speed(c.layers);
  if (c.t0_s == 0) c.t0_s = 1.5 / c.f0_hz;
  if (c.fmax_hz == 0) c.fmax_hz = 2.5 * c.f0_hz;
  if (c.size_m == 0) c.size_m = c.order * cs_min / c.fmax_hz / c.points_per_wavelength;
  const double rmax = *std::max_element(c.receiver_distances_m.begin(), c.receiver_distances_m.end());
  if (c.radius_m == 0) c.radius_m = 2 * rmax;
  require(rmax < c.radius_m, "--receivers-m",
          fmt::format("receiver at {:g} m lies outside the hemisphere of radius {:g} m", rmax, c.radius_m));
  if (c.duration_s == 0) c.duration_s = c.t0_s + rmax / (0.9 * cs_min) + 2 / c.f0_hz;
  try {
    const auto s = mesh::resolved(mesh_spec(c));
    c.core_m = s.core_m, c.radial_size_m = s.radial_size_m;
  } catch (const std::invalid_argument& e) {
    throw InputError("--size-m/--core-m/--radius-m", e.what());
  }
  return c;
}

Estimate estimate_hex_point_load(const HexPointLoadCase& c) {
  const double a = c.core_m, h = c.size_m, R = c.radius_m;
  const double across = std::ceil(a / h - 1e-9) * (c.quarter ? 1 : 2), down = std::ceil(a / h - 1e-9) + c.layers.size() - 1;
  const double radial = std::ceil((R - a) / c.radial_size_m - 1e-9);
  const double elements = across * across * down + radial * (2 * across * down + across * across) * (c.quarter ? 1 : 5.0 / 3);
  const double n = c.order + 1, points = elements * n * n * n, nodes = elements * c.order * c.order * c.order;
  Estimate e;
  e.add_memory("model", (points * (11 * 8 + 4) + nodes * (3 * 8 + 8) + elements * 27 * 4) / 1e6);
  e.add_memory("stepping", nodes * 3 * 8 * 6 / 1e6);
  // Steps: the stable step of the smallest GLL spacing at the P speed, about 0.6 h_min / (N^2 cp).
  double cp_max = 0;
  for (const auto& l : c.layers) cp_max = std::max(cp_max, l.material.cp_m_s());
  const double h_min = std::min(h, (R - a * std::sqrt(3.0)) / radial);
  const double dt = c.dt_s > 0 ? c.dt_s : 0.9 * 0.6 * h_min / (c.order * c.order * cp_max);
  e.add_memory("records", c.receiver_distances_m.size() * 9 * 8 * std::ceil(c.duration_s / dt) / 1e6);
  e.add_memory("base", 15);
  e.add_time("stepping", points * std::ceil(c.duration_s / dt) * kSecondsPerPointStep);
  e.basis = fmt::format("{:.0f} elements, {:.0f} ns per GLL point and step", elements, kSecondsPerPointStep * 1e9);
  return e;
}

HexPointLoadResult run_hex_point_load(const HexPointLoadCase& in, std::ostream& log) {
  const Stopwatch setup;
  HexPointLoadResult res;
  const HexPointLoadCase c = resolved(in);
  res.input = c;
  res.estimate = estimate_hex_point_load(c);
  require_memory(res.estimate, "--size-m", "a larger --size-m, a smaller --radius-m or a lower --fmax-hz");
  const auto mesh = mesh::build_hex_hemisphere(mesh_spec(c));
  std::vector<fem::Material> regions;
  for (const auto& l : c.layers) regions.push_back(l.material);
  const CurvedElastic model(mesh, c.order, regions, [&](const std::array<double, 3>& x) {
    return static_cast<std::uint16_t>(ground::layer_at(c.layers, x[2]));
  });
  res.n_elements = model.n_elements(), res.n_nodes = model.mesh().nodes.size(), res.n_dofs = model.n_dofs();
  res.min_edge_m = model.min_edge_m(), res.max_edge_m = model.max_edge_m();
  const double lambda_max = max_eigenvalue(model);
  const double dt_stable = stable_step_s(model, 1.05 * lambda_max);
  const double dt = c.dt_s > 0 ? c.dt_s : 0.9 * dt_stable;
  CurvedStepper stepper(model, dt, lambda_max);
  res.dt_s = dt, res.stable_dt_s = stepper.stable_dt();
  const auto n_steps = static_cast<std::size_t>(std::ceil(c.duration_s / dt - 1e-9)) + 1;
  {
    // The stepping time: three stiffness products timed on this model, times the steps.
    std::vector<double> z(model.n_dofs(), 0.0), f(model.n_dofs(), 0.0);
    const Stopwatch kernel;
    for (int k = 0; k < 3; ++k) model.subtract_internal_force(z.data(), nullptr, f.data());
    const double per_step = kernel.seconds() / 3;
    res.estimate.time_s.clear();
    res.estimate.add_time("setup", setup.seconds());
    res.estimate.add_time("stepping", per_step * double(n_steps));
    res.estimate.basis = fmt::format("{:.3g} ms per step, the stiffness product timed on this model", 1e3 * per_step);
  }
  std::vector<ground::Receiver> recs;
  for (double d : c.receiver_distances_m) recs.push_back(locate_receiver(mesh, model, fmt::format("r{:g}m", d), {0.0, d, 0.0}));
  res.recorder = ground::ReceiverRecorder(std::move(recs));
  // The load on the GLL node at the origin: the whole force, or its quarter.
  std::size_t origin = 0;
  const auto& nodes = model.mesh().nodes;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (std::hypot(nodes[i][0], nodes[i][1], nodes[i][2]) < std::hypot(nodes[origin][0], nodes[origin][1], nodes[origin][2]))
      origin = i;
  const double share = c.quarter ? 0.25 : 1.0;
  log << fmt::format("hexahedral hemisphere: order {}, {} curved elements (core {:g} m, {} along the rays), {} nodes, {} DOF{}; "
                     "R = {:g} m, h = {:.3g} m (edges {:.3g} to {:.3g} m); dt = {:.4g} s (stable {:.4g} s), {} steps\n",
                     c.order, res.n_elements, c.core_m, mesh.n_radial, res.n_nodes, res.n_dofs,
                     c.quarter ? " (one quarter, symmetry planes x = 0 and y = 0)" : "", c.radius_m, c.size_m,
                     res.min_edge_m, res.max_edge_m, dt, stepper.stable_dt(), n_steps);
  // Resolution at f_max: GLL intervals per shear wavelength of the largest element edge, outside the elements on
  // the sphere (which carry the outgoing waves to the dashpots), in the slowest layer.
  const double lambda_s = ground::slowest_shear_speed(c.layers) / c.fmax_hz;
  const double ppw = c.order * lambda_s / res.max_edge_m;
  log << fmt::format("resolution at f_max {:g} Hz: lambda_S {:.3g} m; element edges up to {:.3g} m (at the sphere), "
                     "{:.1f} GLL intervals per shear wavelength there, {:.1f} in the core (target 5)\n",
                     c.fmax_hz, lambda_s, res.max_edge_m, ppw, c.order * lambda_s / c.size_m);
  log << format_estimate(res.estimate) << "\n";
  res.setup_s = setup.seconds();
  const Stopwatch stepping;
  Progress progress("lamb: stepping", c.progress);
  std::vector<std::pair<std::size_t, double>> f{{3 * origin + 2, 0.0}};
  for (std::size_t s = 0; s < n_steps; ++s) {
    f[0].second = -share * ground::ricker(stepper.t(), c.f0_hz, c.t0_s, c.force_N);  // downward (-z)
    stepper.step(f);
    record_step(res.recorder, stepper);
    progress.update(double(s + 1) / double(n_steps));
  }
  progress.finish();
  res.n_steps = n_steps;
  res.stepping_s = stepping.seconds();
  res.peak_rss_mb = roadvib::peak_rss_mb();
  log << fmt::format("setup {:.2f} s, stepping {:.2f} s ({:.3g} ms per step, {:.3g} ns per GLL point and step), peak memory "
                     "{:.0f} MB\n",
                     res.setup_s, res.stepping_s, 1e3 * res.stepping_s / double(n_steps),
                     1e9 * res.stepping_s / double(n_steps) / double(res.n_elements * model.mesh().points_per_element()),
                     res.peak_rss_mb);
  return res;
}

}  // namespace roadvib::curved_sem
