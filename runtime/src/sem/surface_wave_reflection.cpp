// Surface-wave reflection of the absorbing border, measured on a plane-strain slab (see the header).
#include "roadvib/sem/surface_wave_reflection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "roadvib/ground/ricker.hpp"
#include "roadvib/sem/box_receivers.hpp"
#include "roadvib/sem/explicit_stepper.hpp"

namespace roadvib::sem {

namespace {

struct SlabRecord {
  std::vector<double> vx, vz;
  std::size_t elements = 0;
};

/// One slab: x from 0 (symmetry plane at the line load) to x_end, z from -depth to 0; the absorbing layer
/// (if any) inside x = x_end and z = -depth; grid lines at x_in and z = -z_in so that the region around the
/// source and the receiver is gridded alike in every slab.
SlabRecord run_slab(const SurfaceWaveReflectionCase& c, double x_in, double z_in, double x_end, double depth,
                    const AbsorbingLayer& layer, double receiver_x, double dt, std::size_t steps) {
  const double layer_m = layer.thickness_m;
  BoxGrid g;
  g.order = c.order;
  const double h = c.size_m, grow = layer_m > 0 ? c.growth : 1.0;
  g.x_m = partition(0, x_end, h, {x_in}, 0, layer_m, grow);
  g.y_m = {0, h};
  std::vector<double> zb = ground::interface_z(c.layers);
  zb.push_back(-z_in);
  g.z_m = partition(-depth, 0, h, zb, layer_m, 0, grow);
  g.faces[x_min] = g.faces[y_min] = g.faces[y_max] = Face::symmetry;
  std::vector<fem::Material> regions;
  for (const auto& l : c.layers) regions.push_back(l.material);
  std::vector<std::uint16_t> region(g.n_elements());
  for (std::size_t ez = 0; ez < g.nez(); ++ez) {
    const auto r = static_cast<std::uint16_t>(ground::layer_at(c.layers, 0.5 * (g.z_m[ez] + g.z_m[ez + 1])));
    for (std::size_t ex = 0; ex < g.nex(); ++ex) region[g.element(ex, 0, ez)] = r;
  }
  ElasticBox box(g, regions, region);
  if (layer_m > 0) box.add_absorbing_layer(layer);
  ExplicitStepper st(box, dt);
  ground::ReceiverRecorder rec({locate_receiver(box, "r", {receiver_x, 0.5 * h, 0.0})});
  // The line load: the surface nodes at x = 0 across the slab, weighted by the GLL weights (a uniform load
  // per unit length in y).
  std::vector<std::pair<std::size_t, double>> f;
  const auto& w = box.gll().w;
  for (int j = 0; j <= c.order; ++j) f.emplace_back(ElasticBox::dof(g.node(0, std::size_t(j), g.nzn() - 1), 2), 0.5 * w[j]);
  std::vector<std::pair<std::size_t, double>> load = f;
  const double t0 = 1.5 / c.f0_hz;
  for (std::size_t s = 0; s < steps; ++s) {
    const double F = -ground::ricker(st.t(), c.f0_hz, t0, 1000.0);  // downward, N per m of the slab's depth
    for (std::size_t k = 0; k < f.size(); ++k) load[k].second = f[k].second * F;
    st.step(load);
    record_step(rec, st);
  }
  SlabRecord out;
  out.vx = rec.series(0, 3), out.vz = rec.series(0, 5), out.elements = g.n_elements();
  return out;
}

}  // namespace

std::vector<SurfaceWaveReflection> measure_surface_wave_reflection(const SurfaceWaveReflectionCase& c,
                                                                   const std::vector<AbsorbingLayer>& borders) {
  if (c.layers.empty() || !(c.size_m > 0) || !(c.f0_hz > 0) || borders.empty())
    throw std::invalid_argument("measure_surface_wave_reflection: layers, size, f0 and a border needed");
  double cs_min = std::numeric_limits<double>::infinity(), cs_max = 0, depth_layers = 0;
  for (std::size_t i = 0; i < c.layers.size(); ++i) {
    cs_min = std::min(cs_min, c.layers[i].material.cs_m_s()), cs_max = std::max(cs_max, c.layers[i].material.cs_m_s());
    if (i + 1 < c.layers.size()) depth_layers += c.layers[i].thickness_m;
  }
  double L_max = 0;
  for (const auto& b : borders) L_max = std::max(L_max, b.thickness_m);
  const double lambda = cs_min / c.f0_hz, t0 = 1.5 / c.f0_hz;
  // Receiver two wavelengths out, one more to the border's inner edge; the record lasts until the surface
  // wave (at 0.85 cs_min at the slowest) has gone to the far border and back past the receiver.
  const double receiver_x = 2 * lambda;
  const double x_in = std::ceil((3 * lambda) / c.size_m) * c.size_m;
  const double z_in = std::max(x_in, std::ceil((depth_layers + c.size_m) / c.size_m) * c.size_m);
  const double record = t0 + (2 * (x_in + L_max) - receiver_x) / (0.85 * cs_min) + 1.5 / c.f0_hz;
  // The clean slab: no shear or surface wave that leaves the inner region comes back within the record.
  const double far = 0.5 * cs_max * record + x_in + c.size_m;
  // One step for every slab: that of the stiffest material on the finest grid (a safe bound everywhere).
  double dt = 0;
  {
    BoxGrid g;
    g.order = c.order;
    g.x_m = partition(0, 4 * c.size_m, c.size_m), g.y_m = {0, c.size_m}, g.z_m = partition(-4 * c.size_m, 0, c.size_m);
    std::size_t stiff = 0;
    for (std::size_t i = 0; i < c.layers.size(); ++i)
      if (c.layers[i].material.cp_m_s() > c.layers[stiff].material.cp_m_s()) stiff = i;
    const ElasticBox box(g, {c.layers[stiff].material}, std::vector<std::uint16_t>(g.n_elements(), 0));
    dt = 0.9 * stable_step_s(box, 1.05 * max_eigenvalue(box));
  }
  const auto steps = static_cast<std::size_t>(std::ceil(record / dt));
  const auto clean = run_slab(c, x_in, z_in, far, far, AbsorbingLayer{}, receiver_x, dt, steps);
  std::vector<SurfaceWaveReflection> out;
  for (const auto& b : borders) {
    const double L = b.thickness_m, pad = std::max(L, c.size_m);
    const auto small = run_slab(c, x_in, z_in, x_in + pad, z_in + pad, b, receiver_x, dt, steps);
    double num = 0, den = 0;
    for (std::size_t i = 0; i < clean.vz.size(); ++i) {
      num += std::pow(small.vz[i] - clean.vz[i], 2) + std::pow(small.vx[i] - clean.vx[i], 2);
      den += clean.vz[i] * clean.vz[i] + clean.vx[i] * clean.vx[i];
    }
    SurfaceWaveReflection r;
    r.returned_energy_fraction = num / den;
    r.receiver_x_m = receiver_x, r.border_x_m = x_in + L, r.record_s = record;
    r.elements = small.elements, r.clean_elements = clean.elements;
    out.push_back(r);
  }
  return out;
}

}  // namespace roadvib::sem
