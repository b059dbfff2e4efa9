// The resolution report of a spectral-element box (see box_resolution.hpp).
#include "roadvib/sem/box_resolution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace roadvib::sem {

ground::ResolutionReport box_resolution(const ElasticBox& box, double fmax, double f_ref, double dt,
                                        const std::vector<std::uint8_t>* fine, int substeps) {
  const BoxGrid& g = box.grid();
  const int n = g.order;
  const double gll_min = (box.gll().x[1] - box.gll().x[0]) / 2;  // smallest GLL interval / element edge
  ground::ResolutionReport rep;
  rep.fmax_hz = fmax, rep.f_ref_hz = f_ref, rep.dt_s = dt, rep.substeps = fine ? substeps : 1;
  rep.elements = fmt::format("spectral elements of order {}, GLL points", n);
  rep.target_points_per_wavelength = 5, rep.target_on_largest = true;
  for (const auto& m : box.regions()) {
    ground::RegionResolution r;
    r.material = m, r.order = n, r.h_min_m = std::numeric_limits<double>::infinity();
    rep.regions.push_back(r);
  }
  std::vector<double> h_sum(rep.regions.size(), 0.0);
  std::size_t in_layer = 0;
  for (std::size_t e = 0; e < g.n_elements(); ++e) in_layer += !box.is_void(e) && box.in_absorbing_layer(e);
  if (in_layer > 0)
    rep.elements += fmt::format(" ({} elements of the {:g} m absorbing layer left out)", in_layer, box.absorbing_layer_m());
  for (std::size_t ez = 0; ez < g.nez(); ++ez)
    for (std::size_t ey = 0; ey < g.ney(); ++ey)
      for (std::size_t ex = 0; ex < g.nex(); ++ex) {
        const std::size_t e = g.element(ex, ey, ez);
        if (box.is_void(e) || box.in_absorbing_layer(e)) continue;
        const double h[3] = {g.x_m[ex + 1] - g.x_m[ex], g.y_m[ey + 1] - g.y_m[ey], g.z_m[ez + 1] - g.z_m[ez]};
        const double h_long = std::max({h[0], h[1], h[2]}), h_short = std::min({h[0], h[1], h[2]});
        const double dt_e = fine && (*fine)[e] ? dt / substeps : dt;  // the fine elements' substep
        std::vector<std::uint16_t> seen;
        for (int k = 0; k <= n; ++k) {
          const auto ri = box.level_region(e, k);
          if (std::find(seen.begin(), seen.end(), ri) != seen.end()) continue;
          seen.push_back(ri);
          auto& r = rep.regions[ri];
          ++r.n_elements;
          r.h_max_m = std::max(r.h_max_m, h_long);
          r.h_min_m = std::min(r.h_min_m, h_short);
          h_sum[ri] += h_long;
          r.courant = std::max(r.courant, r.material.cp_m_s() * dt_e / (gll_min * h_short));
        }
      }
  for (std::size_t i = 0; i < rep.regions.size(); ++i) {
    auto& r = rep.regions[i];
    if (r.n_elements == 0) {
      r.h_min_m = 0;
      continue;
    }
    r.h_mean_m = h_sum[i] / double(r.n_elements);
  }
  return rep;
}

}  // namespace roadvib::sem
