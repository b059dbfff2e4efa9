// Resolution check: elements and nodes per shear wavelength at f_max per region (see resolution.hpp).
#include "roadvib/hemisphere/resolution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "roadvib/mesh/element.hpp"

namespace roadvib::hemisphere {

std::vector<RegionResolution> resolution_check(const mesh::GroundMesh& mesh, const RegionMaterials& mats,
                                               double fmax_hz, double min_npw, double explicit_dt_s) {
  const auto mat = region_material_list(mesh, mats);
  std::vector<RegionResolution> out(mesh.region_names.size());
  std::vector<double> h_sum(out.size(), 0.0);
  for (auto& r : out) r.h_min_m = 1e300;
  for (const mesh::ElementBlock* b : mesh.blocks()) {
    const int order = (b->type == mesh::ElementType::tet10 || b->type == mesh::ElementType::wedge15) ? 2 : 1;
    for (std::size_t e = 0; e < b->size(); ++e) {
      double h = 0, h_short = 1e300;
      for (const auto& ed : mesh::local_edges(b->type)) {
        const auto &p = mesh.nodes[b->nodes(e)[ed[0]]], &q = mesh.nodes[b->nodes(e)[ed[1]]];
        const double l = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
        h = std::max(h, l);
        h_short = std::min(h_short, l);
      }
      auto& r = out[static_cast<std::size_t>(b->region[e])];
      r.h_min_m = std::min(r.h_min_m, h_short);
      ++r.n_elements;
      r.h_max_m = std::max(r.h_max_m, h);
      r.order = std::max(r.order, order);
      h_sum[static_cast<std::size_t>(b->region[e])] += h;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    auto& r = out[i];
    r.region = mesh.region_names[i];
    r.cs_m_s = mat[i]->cs_m_s();
    r.cp_m_s = mat[i]->cp_m_s();
    r.wavelength_m = r.cs_m_s / fmax_hz;
    if (r.n_elements == 0) {
      r.h_min_m = 0;
      continue;
    }
    if (explicit_dt_s > 0) r.courant = r.cp_m_s * explicit_dt_s / r.h_min_m;
    r.h_mean_m = h_sum[i] / static_cast<double>(r.n_elements);
    r.elements_per_wavelength = r.wavelength_m / r.h_mean_m;
    r.nodes_per_wavelength = r.order * r.elements_per_wavelength;
    r.nodes_per_wavelength_worst = r.order * r.wavelength_m / r.h_max_m;
    r.coarse = r.nodes_per_wavelength < min_npw;
  }
  return out;
}

std::vector<std::string> format_resolution(const std::vector<RegionResolution>& res, double fmax_hz, double min_npw) {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("resolution at f_max = {:g} Hz (shear wavelength lambda_S = Cs / f_max):", fmax_hz));
  lines.push_back(fmt::format("  {:<16} {:>9} {:>8} {:>10} {:>9} {:>8} {:>10} {:>10} {:>11}", "region", "elements",
                              "Cs_m_s", "lambda_m", "h_mean_m", "h_max_m", "el/lambda", "nodes/lam", "worst_n/lam"));
  for (const auto& r : res) {
    if (r.n_elements == 0) continue;
    lines.push_back(fmt::format("  {:<16} {:>9} {:>8.1f} {:>10.3f} {:>9.3f} {:>8.3f} {:>10.2f} {:>10.2f} {:>11.2f}", r.region,
                                r.n_elements, r.cs_m_s, r.wavelength_m, r.h_mean_m, r.h_max_m, r.elements_per_wavelength,
                                r.nodes_per_wavelength, r.nodes_per_wavelength_worst));
  }
  bool courant = false;
  for (const auto& r : res) courant = courant || r.courant > 0;
  if (courant) {
    lines.push_back("explicit step: Courant number Cp dt / h_min per region (h_min: shortest element edge):");
    lines.push_back(fmt::format("  {:<16} {:>8} {:>9} {:>8}", "region", "Cp_m_s", "h_min_m", "Courant"));
    for (const auto& r : res)
      if (r.n_elements > 0)
        lines.push_back(fmt::format("  {:<16} {:>8.1f} {:>9.3f} {:>8.3f}", r.region, r.cp_m_s, r.h_min_m, r.courant));
  }
  for (const auto& r : res)
    if (r.coarse)
      lines.push_back(fmt::format("WARNING: region {} has {:.1f} nodes per shear wavelength at {:g} Hz (below {:g}); "
                                  "expect phase errors of several per cent there (4-node tets: 7.6 % at 10)",
                                  r.region, r.nodes_per_wavelength, fmax_hz, min_npw));
  return lines;
}

}  // namespace roadvib::hemisphere
