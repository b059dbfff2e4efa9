// Lamb's problem on the spectral-element box: grid through the layer interfaces, quarter symmetry, Ricker
// point force on the surface centre node (or a Gaussian pressure around it), receivers along +y, leapfrog
// stepping with a progress line.
#include "roadvib/sem/point_load_box.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <optional>

#include "roadvib/common/error.hpp"
#include "roadvib/common/progress.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/ground/ricker.hpp"
#include "roadvib/sem/box_memory.hpp"
#include "roadvib/sem/box_receivers.hpp"
#include "roadvib/sem/box_resolution.hpp"
#include "roadvib/sem/box_snapshots.hpp"
#include "roadvib/sem/box_time.hpp"

namespace roadvib::sem {

PointLoadBoxCase resolved(const PointLoadBoxCase& in) {
  PointLoadBoxCase c = in;
  require(!c.layers.empty(), "--layers", "at least one layer (the half-space)");
  require(std::isfinite(c.f0_hz) && c.f0_hz > 0, "--ricker-f0-hz", "must be positive");
  require(std::isfinite(c.force_N), "--force-n", "must be finite");
  require(c.order >= 1 && c.order <= 8, "--order", fmt::format("the spectral-element order must be 1..8, got {}", c.order));
  require(c.t0_s >= 0 && c.duration_s >= 0 && c.dt_s >= 0 && c.fmax_hz >= 0 && c.size_m >= 0 && c.extent_m >= 0 && c.depth_m >= 0,
          "options", "--t0-s, --duration-s, --dt-s, --fmax-hz, --size-m, --extent-m, --depth-m must not be negative");
  require(c.snapshot_every >= 0, "--snapshot-every", "must not be negative");
  require(c.snapshot_part == "surface" || c.snapshot_part == "volume", "--snapshot-part", "must be surface or volume");
  require(std::isfinite(c.absorbing_layer_m), "--absorbing-layer-m", "must be finite");
  require(c.absorbing_growth >= 1 && c.absorbing_growth <= 10, "--absorbing-growth", "must lie in [1, 10]");
  require(c.absorbing_amplitude > 0 && c.absorbing_amplitude < 1, "--absorbing-amplitude", "must lie in (0, 1)");
  (void)parse_absorbing_kind(c.absorbing_kind);  // InputError for another word
  require(std::isfinite(c.pml_alpha_per_s) && c.pml_alpha_per_s >= 0, "--pml-alpha-per-s", "must be >= 0 (0: pi f0)");
  require(std::isfinite(c.pml_kappa_max) && c.pml_kappa_max >= 1, "--pml-kappa", "must be >= 1 (1: no real stretch)");
  if (c.pml_alpha_per_s == 0) c.pml_alpha_per_s = std::numbers::pi * c.f0_hz;  // Komatitsch and Martin 2007
  require(c.points_per_wavelength > 0, "--points-per-wavelength", "must be positive");
  require(std::isfinite(c.source_radius_m) && c.source_radius_m >= 0, "--source-radius-m",
          fmt::format("must be >= 0 (0: a point force), got {:g}", c.source_radius_m));
  require(!c.receiver_distances_m.empty(), "--receivers-m", "at least one receiver");
  for (std::size_t i = 0; i + 1 < c.layers.size(); ++i)
    require(c.layers[i].thickness_m > 0 && std::isfinite(c.layers[i].thickness_m),
            fmt::format("--layers layer {}", i + 1), fmt::format("thickness must be positive, got {:g} m", c.layers[i].thickness_m));
  const double cs_min = ground::slowest_shear_speed(c.layers);
  if (c.t0_s == 0) c.t0_s = 1.5 / c.f0_hz;
  if (c.fmax_hz == 0) c.fmax_hz = 2.5 * c.f0_hz;
  if (c.size_m == 0) c.size_m = c.order * cs_min / c.fmax_hz / c.points_per_wavelength;
  const double rmax = *std::max_element(c.receiver_distances_m.begin(), c.receiver_distances_m.end());
  for (double r : c.receiver_distances_m) require(r >= 0 && std::isfinite(r), "--receivers-m", "distances must be >= 0");
  const double layer_auto = kAutoLayerWavelengths * cs_min / c.fmax_hz;
  if (c.extent_m == 0) {
    if (c.absorbing_layer_m < 0) c.absorbing_layer_m = layer_auto;
    c.extent_m = std::max(rmax + c.absorbing_layer_m, 4 * c.size_m);
  } else if (c.absorbing_layer_m < 0) {
    c.absorbing_layer_m = std::clamp(c.extent_m - rmax, 0.0, layer_auto);
  }
  if (c.depth_m == 0) c.depth_m = c.extent_m;
  require(c.absorbing_layer_m < c.extent_m, "--absorbing-layer-m",
          fmt::format("{:g} m is not less than the box half-width {:g} m", c.absorbing_layer_m, c.extent_m));
  require(rmax <= c.extent_m, "--receivers-m",
          fmt::format("receiver at {:g} m lies outside the model (box half-width {:g} m)", rmax, c.extent_m));
  if (c.duration_s == 0) c.duration_s = c.t0_s + rmax / (0.9 * cs_min) + 2 / c.f0_hz;
  require(5 * c.source_radius_m < c.extent_m - c.absorbing_layer_m, "--source-radius-m",
          fmt::format("the load spread over 5 x {:g} m must lie inside the box, clear of its absorbing layer (up to "
                      "{:g} m from the centre)",
                      c.source_radius_m, c.extent_m - c.absorbing_layer_m));
  return c;
}

AbsorbingLayer absorbing_layer(const PointLoadBoxCase& c) {
  return {c.absorbing_layer_m, c.absorbing_amplitude, 2,
          parse_absorbing_kind(c.absorbing_kind), c.pml_alpha_per_s,
          c.pml_kappa_max};
}

PointLoadBoxResult run_point_load_box(const PointLoadBoxCase& in, std::ostream& log, OutputDir* dir) {
  const Stopwatch setup;
  PointLoadBoxResult res;
  const PointLoadBoxCase c = resolved(in);
  res.input = c;
  // Grid: x, y from 0 (quarter) or -L to L; z from -L to 0 through the layer interfaces.
  BoxGrid g;
  g.order = c.order;
  const double L = c.extent_m;
  const double al = c.absorbing_layer_m, ag = c.absorbing_growth;
  g.x_m = partition(c.quarter ? 0.0 : -L, L, c.size_m, {}, c.quarter ? 0.0 : al, al, ag);
  g.y_m = partition(c.quarter ? 0.0 : -L, L, c.size_m, {}, c.quarter ? 0.0 : al, al, ag);
  g.z_m = partition(-c.depth_m, 0.0, c.size_m, ground::interface_z(c.layers), al, 0.0, ag);
  // The model and the stepper's state before anything of the size of the model is allocated (the records
  // join the estimate once the step is known, below).
  require_memory(estimate_box_memory(g.n_nodes(), 0, 0, false, false), "--size-m",
                 "a larger --size-m (or fewer --points-per-wavelength), a smaller --extent-m or a lower --fmax-hz");
  if (c.quarter) g.faces[x_min] = g.faces[y_min] = Face::symmetry;
  std::vector<fem::Material> regions;
  for (const auto& l : c.layers) regions.push_back(l.material);
  std::vector<std::uint16_t> region(g.n_elements());
  for (std::size_t ez = 0; ez < g.nez(); ++ez) {
    const auto r = static_cast<std::uint16_t>(ground::layer_at(c.layers, 0.5 * (g.z_m[ez] + g.z_m[ez + 1])));
    for (std::size_t ey = 0; ey < g.ney(); ++ey)
      for (std::size_t ex = 0; ex < g.nex(); ++ex) region[g.element(ex, ey, ez)] = r;
  }
  ElasticBox box(g, regions, region);
  if (c.absorbing_layer_m > 0) box.add_absorbing_layer(absorbing_layer(c));
  res.n_elements = g.n_elements(), res.n_nodes = g.n_nodes(), res.n_dofs = box.n_dofs();
  const double lambda_max = max_eigenvalue(box);
  const double dt_stable = stable_step_s(box, 1.05 * lambda_max);
  const double dt = c.dt_s > 0 ? c.dt_s : 0.9 * dt_stable;
  // Memory before the stepper allocates: refused, with the figures, when it would not fit.
  res.memory_estimate = estimate_box_memory(g.n_nodes(), static_cast<std::size_t>(std::ceil(c.duration_s / std::max(dt, 1e-12))) + 1,
                                            c.receiver_distances_m.size(), false, false,
                                            box.pml() ? box.pml()->n_memory_values() : 0);
  require_memory(res.memory_estimate, "--size-m",
                 "a larger --size-m (or fewer --points-per-wavelength), a smaller --extent-m or a lower --fmax-hz");
  // Time: the kernel timed on this model (before the stepper allocates), times the steps.
  const auto n_steps = static_cast<std::size_t>(std::ceil(c.duration_s / dt - 1e-9)) + 1;
  const BoxStepCost cost = time_box_step(box);
  res.estimate = to_estimate(res.memory_estimate);
  res.estimate.add_time("setup so far", setup.seconds());
  add_box_time(res.estimate, cost, n_steps);
  ExplicitStepper stepper(box, dt, lambda_max);  // InputError("--dt-s") above the limit
  res.dt_s = dt, res.stable_dt_s = stepper.stable_dt();
  res.resolution = box_resolution(box, c.fmax_hz, c.f0_hz, dt);
  res.warnings = ground::resolution_warnings(res.resolution);
  // A receiver inside the absorbing layer records a damped field (the automatic box puts the farthest at the
  // layer's inner edge).
  for (double d : c.receiver_distances_m)
    if (c.absorbing_layer_m > 0 && d > L - c.absorbing_layer_m + 1e-9 * L)
      res.warnings.push_back(fmt::format("receiver r{:g}m lies {:.3g} m inside the absorbing layer (from {:g} m to the box's "
                                         "face at {:g} m): its record is damped away; give a larger --extent-m or a "
                                         "thinner --absorbing-layer-m",
                                         d, d - (L - c.absorbing_layer_m), L - c.absorbing_layer_m, L));
  for (const auto& l : ground::format_resolution(res.resolution)) log << l << "\n";
  std::vector<ground::Receiver> recs;
  for (double d : c.receiver_distances_m) recs.push_back(locate_receiver(box, fmt::format("r{:g}m", d), {0.0, d, 0.0}));
  res.recorder = ground::ReceiverRecorder(std::move(recs));
  // The load on the node at the origin (a GLL node of the grid): the whole force, or its quarter.
  const auto node_at = [&](const std::vector<double>& edges) {
    const auto xs = node_coordinates(edges, box.gll());
    std::size_t best = 0;
    for (std::size_t i = 0; i < xs.size(); ++i)
      if (std::abs(xs[i]) < std::abs(xs[best])) best = i;
    require(std::abs(xs[best]) < 1e-9 * L, "--size-m", "the grid has no node at the load point (x = y = 0)");
    return best;
  };
  const double share = c.quarter ? 0.25 : 1.0;
  // The load: (dof, share of F) pairs; for a point force the node at the origin, for a Gaussian pressure every
  // surface node within 5 a with its weight p(x) Wx Wy / F (Wx, Wy: the 1D GLL weights summed over the
  // elements that share the node), whose sum over the modelled part is its share of F to within exp(-25).
  std::vector<std::pair<std::size_t, double>> load;
  if (c.source_radius_m == 0) {
    load.emplace_back(ElasticBox::dof(g.node(node_at(g.x_m), node_at(g.y_m), g.nzn() - 1), 2), share);
  } else {
    const auto nodal_weights = [&](const std::vector<double>& edges) {
      std::vector<double> w((edges.size() - 1) * std::size_t(c.order) + 1, 0.0);
      for (std::size_t e = 0; e + 1 < edges.size(); ++e)
        for (int k = 0; k <= c.order; ++k)
          w[e * std::size_t(c.order) + std::size_t(k)] += 0.5 * (edges[e + 1] - edges[e]) * box.gll().w[std::size_t(k)];
      return w;
    };
    const auto xs = node_coordinates(g.x_m, box.gll()), ys = node_coordinates(g.y_m, box.gll());
    const auto wx = nodal_weights(g.x_m), wy = nodal_weights(g.y_m);
    const double a = c.source_radius_m;
    for (std::size_t iy = 0; iy < ys.size(); ++iy)
      for (std::size_t ix = 0; ix < xs.size(); ++ix) {
        const double r2 = xs[ix] * xs[ix] + ys[iy] * ys[iy];
        if (r2 > 25 * a * a) continue;
        load.emplace_back(ElasticBox::dof(g.node(ix, iy, g.nzn() - 1), 2),
                          wx[ix] * wy[iy] * std::exp(-r2 / (a * a)) / (std::numbers::pi * a * a));
      }
  }
  log << fmt::format("spectral-element box: order {}, {} elements ({} x {} x {}), {} nodes, {} DOF{}; h = {:.3g} m, box "
                     "{:g} m, {:g} m deep, absorbing layer {:g} m (elements growing to {:g} h); dt = {:.4g} s (stable {:.4g} s), {} steps\n",
                     c.order, res.n_elements, g.nex(), g.ney(), g.nez(), res.n_nodes, res.n_dofs,
                     c.quarter ? " (one quarter, symmetry planes x = 0 and y = 0)" : "", c.size_m, L, c.depth_m,
                     c.absorbing_layer_m, c.absorbing_layer_m > 0 ? c.absorbing_growth : 1.0, dt,
                     stepper.stable_dt(), n_steps);
  log << format_estimate(res.estimate) << "\n";
  for (const auto& w : res.warnings) log << "warning: " << w << "\n";
  res.setup_s = setup.seconds();
  const Stopwatch stepping;
  std::optional<BoxSnapshots> snaps;
  if (dir && c.snapshot_every > 0)
    snaps.emplace(box, *dir, c.snapshot_part == "surface" ? BoxSnapshots::Part::surface : BoxSnapshots::Part::volume,
                  c.snapshot_every, c.snapshot_part);
  Progress progress("lamb: stepping", c.progress);
  std::vector<std::pair<std::size_t, double>> f = load;
  for (std::size_t s = 0; s < n_steps; ++s) {
    const double F = ground::ricker(stepper.t(), c.f0_hz, c.t0_s, c.force_N);
    for (std::size_t i = 0; i < load.size(); ++i) f[i].second = -load[i].second * F;  // downward (-z)
    stepper.step(f);
    record_step(res.recorder, stepper);
    if (snaps) snaps->record(stepper);
    progress.update(double(s + 1) / double(n_steps));
  }
  progress.finish();
  if (snaps) snaps->finish(), log << fmt::format("{} snapshots ({}) in snapshots/, collection {}.pvd\n", snaps->count(), c.snapshot_part, c.snapshot_part);
  res.n_steps = n_steps;
  res.stepping_s = stepping.seconds();
  res.peak_rss_mb = roadvib::peak_rss_mb();
  log << fmt::format("setup {:.2f} s, stepping {:.2f} s ({:.3g} ms per step, {:.3g} us per element and step), peak memory "
                     "{:.0f} MB\n",
                     res.setup_s, res.stepping_s, 1e3 * res.stepping_s / double(n_steps),
                     1e6 * res.stepping_s / double(n_steps) / double(res.n_elements), res.peak_rss_mb);
  return res;
}

}  // namespace roadvib::sem
