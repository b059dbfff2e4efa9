// Builds the layered soil + road strip on the spectral-element box (see the header).
#include "roadvib/sem/ground_model.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/sem/box_memory.hpp"

namespace roadvib::sem {

double GroundModel::surface_z_m(double y) const {
  return (road_top_z_m > 0 && y >= road_y_min_m - 1e-9 && y <= road_y_max_m + 1e-9) ? road_top_z_m : 0.0;
}

GroundModel build_ground_model(const GroundModelSpec& s, const HaloFactory& make_halo) {
  require(!s.soil.empty(), "soil", "at least the half-space");
  require(s.order >= 1 && s.order <= 8, "order", "must be 1..8");
  require(s.fmax_hz > 0 && s.points_per_wavelength > 0, "fmax_hz", "f_max and points per wavelength must be positive");
  require(s.x_max_m > s.x_min_m && s.y_max_m > s.y_min_m && s.depth_m > 0, "box", "extents must be positive");
  double soil_depth = 0;
  for (std::size_t i = 0; i + 1 < s.soil.size(); ++i) {
    require(s.soil[i].thickness_m > 0, fmt::format("soil layer {}", i + 1), "thickness must be positive");
    soil_depth += s.soil[i].thickness_m;
  }
  require(soil_depth < s.depth_m, "depth_m",
          fmt::format("the box ({:g} m deep) must reach below the last layer interface ({:g} m)", s.depth_m, soil_depth));
  double road_t = 0;
  for (const auto& l : s.road) {
    require(l.thickness_m > 0, "road layer " + l.material.name, "thickness must be positive");
    road_t += l.thickness_m;
  }
  const double ry0 = s.road_axis_y_m - 0.5 * s.road_width_m, ry1 = s.road_axis_y_m + 0.5 * s.road_width_m;
  if (!s.road.empty())
    require(s.road_width_m > 0 && ry0 > s.y_min_m && ry1 < s.y_max_m, "road_width_m",
            fmt::format("the road strip y {:g}..{:g} m must lie inside the box y {:g}..{:g} m", ry0, ry1, s.y_min_m, s.y_max_m));
  const int n = s.order;
  auto h_of = [&](const fem::Material& m) { return n * m.cs_m_s() / s.fmax_hz / s.points_per_wavelength; };
  const double hxy = s.size_m > 0 ? s.size_m : h_of(s.soil[0].material);

  BoxGrid g;
  g.order = n;
  std::vector<double> xb = s.x_breaks_m, yb = s.y_breaks_m;
  if (!s.road.empty()) yb.push_back(ry0), yb.push_back(ry1);
  const double al = s.absorbing_layer_m, ag = s.absorbing_growth;
  require(al >= 0 && 2 * al < s.x_max_m - s.x_min_m && 2 * al < s.y_max_m - s.y_min_m && al < s.depth_m,
          "absorbing_layer_m", fmt::format("the absorbing layer ({:g} m) must be thinner than half the box", al));
  require(ag >= 1 && s.absorbing_amplitude > 0 && s.absorbing_amplitude < 1, "absorbing_layer_m",
          "the layer's growth must be >= 1 and its amplitude in (0, 1)");
  double x_lo = s.x_min_m, x_hi = s.x_max_m;
  if (std::isfinite(s.x_lattice_origin_m)) {
    // The lattice: whole elements of size hxy from the origin out to the absorbing layers' inner faces, at
    // least one on either side.
    const double o = s.x_lattice_origin_m, a = x_lo + al, b = x_hi - al, tol = 1e-9 * (b - a);
    require(o >= a - tol && o <= b + tol, "x_lattice_origin_m",
            fmt::format("{:g} m must lie inside the box's inner x range {:g}..{:g} m", o, a, b));
    x_lo = o - std::max(1.0, std::ceil((o - a) / hxy - 1e-9)) * hxy - al;
    x_hi = o + std::max(1.0, std::ceil((b - o) / hxy - 1e-9)) * hxy + al;
    xb = {o};
  }
  g.x_m = partition(x_lo, x_hi, hxy, xb, al, al, ag);
  g.y_m = partition(s.y_min_m, s.y_max_m, hxy, yb, al, al, ag);
  // z: soil layers bottom-up, each with its own element size, then the road's element groups.
  std::vector<double> z{-s.depth_m};
  std::vector<double> tops;  // layer tops, bottom-up
  {
    double top = 0;
    std::vector<std::pair<double, double>> segs;  // (bottom, top) top-down
    for (std::size_t i = 0; i < s.soil.size(); ++i) {
      const double bottom = i + 1 < s.soil.size() ? top - s.soil[i].thickness_m : -s.depth_m;
      segs.emplace_back(bottom, top);
      top = bottom;
    }
    for (std::size_t k = segs.size(); k-- > 0;) {
      const auto [b, t] = segs[k];
      const double h = s.size_m > 0 ? s.size_m : h_of(s.soil[k].material);
      // The half-space's elements grow through the absorbing layer at the bottom (the part of it there).
      const double lo = k + 1 == segs.size() ? std::min(al, t - b) : 0.0;
      const auto part = partition(b, t, h, {}, lo, 0.0, lo > 0 ? ag : 1.0);
      z.insert(z.end(), part.begin() + 1, part.end());
    }
  }
  std::vector<std::pair<double, double>> road_elems;  // (bottom, top) of the road's element slabs
  if (!s.road.empty()) {
    double top = road_t, acc = 0;
    std::vector<double> cuts{road_t};
    for (std::size_t i = 0; i < s.road.size(); ++i) {
      acc += s.road[i].thickness_m;
      if (acc >= s.road_min_element_m - 1e-12 || i + 1 == s.road.size()) {
        cuts.push_back(top - acc);
        top -= acc, acc = 0;
      }
    }
    if (cuts.back() > 1e-12) cuts.back() = 0;  // the last group ends on the soil
    for (std::size_t k = cuts.size() - 1; k-- > 0;) {
      road_elems.emplace_back(cuts[k + 1], cuts[k]);
      z.push_back(cuts[k]);
    }
  }
  g.z_m = z;
  // This process's slab of the box when it is split over processes (slab_partition.hpp).
  std::shared_ptr<const Halo> halo;
  try {
    if (make_halo) halo = make_halo(g);
  } catch (const std::invalid_argument& e) {
    throw InputError("mpirun -np", fmt::format("{}: the box has {} element columns along x, and each rank needs one of "
                                               "its own besides its ghost column: use fewer ranks",
                                               e.what(), g.nex()));
  }
  if (halo)
    require(absorbing_layer_fits_slabs(g, halo->layout(), al), "mpirun -np",
            fmt::format("{} ranks cut the box (x {:g}..{:g} m) into slabs thinner than its absorbing layer ({:g} m) at "
                        "the ends: use fewer ranks",
                        halo->layout().ranks, s.x_min_m, s.x_max_m, al));
  const BoxGrid local = halo ? slab_grid(g, halo->layout()) : g;
  // The model and the stepper's state, before the model is allocated (box_memory.hpp).
  // Named by the option that set the element size: --size-m where the user gave it.
  require_memory(estimate_box_memory(local.n_nodes(), 0, 0, false, false), s.size_m > 0 ? "--size-m" : "--fmax-hz",
                 "a lower --fmax-hz, fewer --points-per-wavelength, a larger --size-m or smaller margins");
  // The x, y faces and the bottom absorb (default faces).

  std::vector<fem::Material> regions;
  for (const auto& l : s.soil) regions.push_back(l.material);
  const auto road0 = static_cast<std::uint16_t>(regions.size());
  for (const auto& l : s.road) regions.push_back(l.material);
  auto soil_region = [&](double zc) {
    double top = 0;
    for (std::size_t i = 0; i + 1 < s.soil.size(); ++i) {
      if (zc > top - s.soil[i].thickness_m) return std::uint16_t(i);
      top -= s.soil[i].thickness_m;
    }
    return std::uint16_t(s.soil.size() - 1);
  };
  auto road_region = [&](double zc) {  // zc in (0, road_t)
    double top = road_t;
    for (std::size_t i = 0; i < s.road.size(); ++i) {
      if (zc > top - s.road[i].thickness_m) return std::uint16_t(road0 + i);
      top -= s.road[i].thickness_m;
    }
    return std::uint16_t(road0 + s.road.size() - 1);
  };
  const Gll gll = make_gll(n);
  std::vector<std::uint16_t> region(g.n_elements());
  std::vector<ElasticBox::LayeredElement> layered;
  std::vector<std::uint8_t> road_element(g.n_elements(), 0);
  for (std::size_t ez = 0; ez < g.nez(); ++ez) {
    const double z0 = g.z_m[ez], z1 = g.z_m[ez + 1], zc = 0.5 * (z0 + z1);
    for (std::size_t ey = 0; ey < g.ney(); ++ey) {
      const double yc = 0.5 * (g.y_m[ey] + g.y_m[ey + 1]);
      const bool on_road = yc > ry0 && yc < ry1;
      for (std::size_t ex = 0; ex < g.nex(); ++ex) {
        const std::size_t e = g.element(ex, ey, ez);
        if (zc < 0) {
          region[e] = soil_region(zc);
        } else if (!on_road || s.road.empty()) {
          region[e] = ElasticBox::kVoid;
        } else {
          // Material of each GLL level by its height, nudged into the element on its faces.
          std::vector<std::uint16_t> lv(std::size_t(n + 1));
          for (int k = 0; k <= n; ++k) {
            const double zk = z0 + 0.5 * (gll.x[std::size_t(k)] + 1) * (z1 - z0);
            lv[std::size_t(k)] = road_region(std::clamp(zk, z0 + 1e-9, z1 - 1e-9));
          }
          region[e] = lv.back();
          road_element[e] = 1;
          if (std::any_of(lv.begin(), lv.end(), [&](auto r) { return r != lv[0]; })) layered.push_back({e, lv});
        }
      }
    }
  }
  if (halo) {  // the slab's share of the element data
    std::vector<ElasticBox::LayeredElement> mine;
    for (auto& l : layered)
      if (std::size_t e = 0; slab_element(g, halo->layout(), l.element, e)) mine.push_back({e, std::move(l.level_region)});
    region = slab_elements(g, halo->layout(), region), road_element = slab_elements(g, halo->layout(), road_element);
    layered = std::move(mine);
  }
  GroundModel gm{ElasticBox(local, regions, region, layered), road_t, ry0, ry1, std::move(road_element)};
  gm.box.set_halo(halo);
  if (al > 0) {
    // A perfectly matched layer's d0 from the soil's fastest P wave, not the road's (PmlSettings::speed_m_s).
    double soil_cp = 0;
    for (const auto& l : s.soil) soil_cp = std::max(soil_cp, l.material.cp_m_s());
    gm.box.add_absorbing_layer({al, s.absorbing_amplitude, 2, s.absorbing_kind,
                                s.pml_alpha_per_s > 0 ? s.pml_alpha_per_s : kPmlAlphaPerFmax * s.fmax_hz, s.pml_kappa_max,
                                soil_cp});
  }
  return gm;
}

}  // namespace roadvib::sem
