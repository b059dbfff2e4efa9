// Element volumes and Jacobian ratios (through the generated kernels), dihedral angles and per-region
// statistics of a GroundMesh.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "roadvib/mesh/element.hpp"
#include "roadvib/mesh/kernels.hpp"
#include "roadvib/mesh/mesh_quality.hpp"

namespace roadvib::mesh {

namespace {

constexpr int kMaxVolumePoints = 32;  // points of the largest volume rule (wedge15: 21)

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

/// Dihedral angle [rad] along edge (a, b) between the planes (a, b, c) and (a, b, d).
double dihedral(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 e = sub(b, a);
  const Vec3 n1 = cross(e, sub(c, a)), n2 = cross(e, sub(d, a));
  const double cs = dot(n1, n2) / (norm(n1) * norm(n2));
  return std::acos(std::clamp(cs, -1.0, 1.0));
}

/// Corner neighbours (three corners joined by an edge) of each corner of a wedge or hex.
const std::vector<std::array<int, 4>>& corner_stars(ElementType t) {
  static const std::vector<std::array<int, 4>> wedge{{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                                     {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
  static const std::vector<std::array<int, 4>> hex{{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                                   {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
  return t == ElementType::hex8 ? hex : wedge;
}

}  // namespace

double element_volume(const GroundMesh& m, const ElementBlock& b, std::size_t e) {
  double X[3 * kMaxElementNodes];
  kernel_coordinates(m, b.type, b.nodes(e), X);
  return kernel_of(b.type).volume(X);
}

double element_jacobian_ratio(const GroundMesh& m, const ElementBlock& b, std::size_t e) {
  const fem::ElementKernel& k = kernel_of(b.type);
  double X[3 * kMaxElementNodes], det[kMaxVolumePoints];
  if (k.mass_rule.n_points > kMaxVolumePoints) throw std::logic_error("element_jacobian_ratio: too many points");
  kernel_coordinates(m, b.type, b.nodes(e), X);
  k.jacobian_determinants(X, det);
  double mn = 1e300, mx = 0;
  for (int q = 0; q < k.mass_rule.n_points; ++q) {
    mn = std::min(mn, det[q]);
    mx = std::max(mx, std::abs(det[q]));
  }
  return mx > 0 ? mn / mx : 0.0;
}

double element_min_dihedral_deg(const GroundMesh& m, const ElementBlock& b, std::size_t e) {
  const std::size_t* v = b.nodes(e);
  auto P = [&](int i) -> const Vec3& { return m.nodes[v[i]]; };
  double mn = std::numbers::pi;
  if (b.type == ElementType::tet4 || b.type == ElementType::tet10) {
    const int ed[6][4] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 3, 0, 2}, {2, 3, 0, 1}};
    for (const auto& k : ed) mn = std::min(mn, dihedral(P(k[0]), P(k[1]), P(k[2]), P(k[3])));
  } else {
    for (const auto& s : corner_stars(b.type)) {
      mn = std::min(mn, dihedral(P(s[0]), P(s[1]), P(s[2]), P(s[3])));
      mn = std::min(mn, dihedral(P(s[0]), P(s[2]), P(s[3]), P(s[1])));
      mn = std::min(mn, dihedral(P(s[0]), P(s[3]), P(s[1]), P(s[2])));
    }
  }
  return mn * 180.0 / std::numbers::pi;
}

std::vector<double> region_edges_m(const GroundMesh& m, int region) {
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (const auto* b : m.blocks())
    for (std::size_t e = 0; e < b->size(); ++e) {
      if (b->region[e] != region) continue;
      const std::size_t* v = b->nodes(e);
      for (const auto& ed : local_edges(b->type)) edges.emplace_back(std::min(v[ed[0]], v[ed[1]]), std::max(v[ed[0]], v[ed[1]]));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<double> len;
  len.reserve(edges.size());
  for (const auto& [a, c] : edges) len.push_back(norm(sub(m.nodes[a], m.nodes[c])));
  return len;
}

double face_area_m2(const GroundMesh& m, const FaceRef& f) {
  const bool quad = f.n_nodes == 4 || f.n_nodes == 8;
  const Vec3& a = m.nodes[f.nodes[0]];
  double area = 0.5 * norm(cross(sub(m.nodes[f.nodes[1]], a), sub(m.nodes[f.nodes[2]], a)));
  if (quad) area += 0.5 * norm(cross(sub(m.nodes[f.nodes[2]], a), sub(m.nodes[f.nodes[3]], a)));
  return area;
}

MeshStats mesh_stats(const GroundMesh& m) {
  MeshStats s;
  s.min_dihedral_deg = s.min_dihedral_shell_deg = s.min_dihedral_road_deg = 180;
  s.min_volume_m3 = 1e300;
  std::vector<double> vol(m.region_names.size(), 0.0);
  double total = 0;
  for (const auto* b : m.blocks())
    for (std::size_t e = 0; e < b->size(); ++e) {
      const double v = element_volume(m, *b, e);
      vol[static_cast<std::size_t>(b->region[e])] += v;
      total += v;
      s.min_volume_m3 = std::min(s.min_volume_m3, v);
      const double a = element_min_dihedral_deg(m, *b, e);
      double& target = b->part[e] == Part::interior ? s.min_dihedral_deg
                       : b->part[e] == Part::shell  ? s.min_dihedral_shell_deg
                                                    : s.min_dihedral_road_deg;
      target = std::min(target, a);
    }
  for (std::size_t r = 0; r < vol.size(); ++r) {
    s.volume_m3[m.region_names[r]] = vol[r];
    auto len = region_edges_m(m, static_cast<int>(r));
    if (len.empty()) continue;
    std::nth_element(len.begin(), len.begin() + static_cast<long>(len.size() / 2), len.end());
    s.median_edge_m[m.region_names[r]] = len[len.size() / 2];
    s.max_edge_m[m.region_names[r]] = *std::max_element(len.begin(), len.end());
  }
  s.volume_m3["total"] = total;
  for (const auto& box : m.spec.refined_regions) {
    auto inside = [&](const Vec3& p) {
      for (std::size_t k = 0; k < 3; ++k)
        if (p[k] < box.min_m[k] - 1e-12 || p[k] > box.max_m[k] + 1e-12) return false;
      return true;
    };
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    for (const ElementBlock* b : {&m.tet4, &m.tet10})
      for (std::size_t e = 0; e < b->size(); ++e)
        for (const auto& ed : local_edges(b->type)) {
          const std::size_t u = b->nodes(e)[ed[0]], v = b->nodes(e)[ed[1]];
          if (inside(m.nodes[u]) && inside(m.nodes[v])) edges.emplace_back(std::min(u, v), std::max(u, v));
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::size_t ok = 0;
    for (const auto& [u, v] : edges) ok += norm(sub(m.nodes[u], m.nodes[v])) <= 1.2 * box.size_m;
    s.refined_edge_fraction[box.name] = edges.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(edges.size());
  }
  for (const char* set : {"free_surface", "soil_under_road"}) {
    auto it = m.face_sets.find(set);
    if (it == m.face_sets.end()) continue;
    for (const auto& f : it->second)
      if (f.type != ElementType::hex8) s.free_surface_area_m2 += face_area_m2(m, f);
  }
  return s;
}

}  // namespace roadvib::mesh
