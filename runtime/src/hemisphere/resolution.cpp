// The resolution report of the hemisphere's mesh (see resolution.hpp).
#include "roadvib/hemisphere/resolution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "roadvib/mesh/element.hpp"

namespace roadvib::hemisphere {

ground::ResolutionReport resolution_check(const mesh::GroundMesh& mesh, const RegionMaterials& mats, double fmax_hz,
                                          double f_ref_hz, double min_npw, double explicit_dt_s) {
  const auto mat = region_material_list(mesh, mats);
  ground::ResolutionReport rep;
  rep.fmax_hz = fmax_hz, rep.f_ref_hz = f_ref_hz, rep.dt_s = explicit_dt_s;
  rep.target_points_per_wavelength = min_npw, rep.target_on_largest = false;
  rep.regions.resize(mesh.region_names.size());
  std::vector<double> h_sum(rep.regions.size(), 0.0);
  for (auto& r : rep.regions) r.h_min_m = 1e300;
  int order_max = 1;
  for (const mesh::ElementBlock* b : mesh.blocks()) {
    const int order = (b->type == mesh::ElementType::tet10 || b->type == mesh::ElementType::wedge15) ? 2 : 1;
    if (b->size() > 0) order_max = std::max(order_max, order);
    for (std::size_t e = 0; e < b->size(); ++e) {
      double h = 0, h_short = 1e300;
      for (const auto& ed : mesh::local_edges(b->type)) {
        const auto &p = mesh.nodes[b->nodes(e)[ed[0]]], &q = mesh.nodes[b->nodes(e)[ed[1]]];
        const double l = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
        h = std::max(h, l);
        h_short = std::min(h_short, l);
      }
      auto& r = rep.regions[static_cast<std::size_t>(b->region[e])];
      r.h_min_m = std::min(r.h_min_m, h_short);
      ++r.n_elements;
      r.h_max_m = std::max(r.h_max_m, h);
      r.order = std::max(r.order, order);
      h_sum[static_cast<std::size_t>(b->region[e])] += h;
    }
  }
  rep.elements = fmt::format("tetrahedra and prisms of order {}, nodes", order_max);
  for (std::size_t i = 0; i < rep.regions.size(); ++i) {
    auto& r = rep.regions[i];
    r.material = *mat[i];
    r.material.name = mesh.region_names[i];
    if (r.n_elements == 0) {
      r.h_min_m = 0;
      continue;
    }
    if (explicit_dt_s > 0) r.courant = r.material.cp_m_s() * explicit_dt_s / r.h_min_m;
    r.h_mean_m = h_sum[i] / static_cast<double>(r.n_elements);
  }
  return rep;
}

}  // namespace roadvib::hemisphere
