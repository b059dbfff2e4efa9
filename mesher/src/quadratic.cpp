// Order 2: the interior's tet4 become tet10 (VTK order) with one node at the middle of each edge (where the
// tet4 map puts the tet10's reference node, both from the generated kernels); the mid-edge nodes of edges on
// the inner sphere are moved onto the sphere (isoparametric boundary, Zienkiewicz & Taylor vol. 1, ch. 6),
// keeping z on the layer circles so no layer is crossed.
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "parts.hpp"
#include "roadvib/mesh/element.hpp"
#include "roadvib/mesh/kernels.hpp"

namespace roadvib::mesh::detail {

namespace {

/// Corner weights of the tet10 mid-edge node on local edge k: the tet4 shape functions at the tet10's
/// reference node 4 + k (tetrahedra: kernel node order = mesh node order, kernels.hpp).
std::array<std::array<double, 4>, 6> mid_edge_weights() {
  const fem::ElementKernel &lin = kernel_of(ElementType::tet4), &quad = kernel_of(ElementType::tet10);
  std::array<std::array<double, 4>, 6> w{};
  for (int k = 0; k < 6; ++k) lin.shape_values(quad.nodes_xi + 3 * (4 + k), w[static_cast<std::size_t>(k)].data());
  return w;
}

/// sum_c w_c P_c over the corners with w_c != 0, in corner order (for weights 1/2, 1/2 exactly (P_a + P_b) / 2).
Vec3 weighted_point(const GroundMesh& m, const std::size_t* corners, const std::array<double, 4>& w) {
  Vec3 p{0, 0, 0};
  bool first = true;
  for (std::size_t c = 0; c < 4; ++c) {
    if (w[c] == 0.0) continue;
    for (std::size_t i = 0; i < 3; ++i) p[i] = first ? w[c] * m.nodes[corners[c]][i] : p[i] + w[c] * m.nodes[corners[c]][i];
    first = false;
  }
  return p;
}

}  // namespace

void make_quadratic_interior(GroundMesh& m) {
  const double ri = m.inner_radius_m;
  std::unordered_set<std::uint64_t> sphere_edges;
  for (const auto& f : m.face_sets["shell_interface"])
    for (int k = 0; k < 3; ++k) sphere_edges.insert(edge_key(f.nodes[static_cast<std::size_t>(k)], f.nodes[static_cast<std::size_t>((k + 1) % 3)]));
  auto is_plane = [&](double z) {
    if (z == 0.0) return true;
    for (double d : m.spec.layer_depths_m)
      if (z == -d) return true;
    return false;
  };

  const ElementBlock& lin = m.tet4;
  ElementBlock quad{ElementType::tet10, {}, lin.region, lin.part};
  quad.connectivity.reserve(10 * lin.size());
  std::unordered_map<std::uint64_t, std::size_t> mid;
  mid.reserve(7 * lin.size());
  const auto& edges = local_edges(ElementType::tet10);
  const auto weights = mid_edge_weights();
  for (std::size_t e = 0; e < lin.size(); ++e) {
    const std::size_t* v = lin.nodes(e);
    quad.connectivity.insert(quad.connectivity.end(), v, v + 4);
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const std::size_t a = v[edges[k][0]], b = v[edges[k][1]];
      auto [it, fresh] = mid.try_emplace(edge_key(a, b), m.nodes.size());
      if (fresh) {
        const Vec3 pa = m.nodes[a], pb = m.nodes[b];
        Vec3 p = weighted_point(m, v, weights[k]);
        if (sphere_edges.count(edge_key(a, b))) {
          if (pa[2] == pb[2] && is_plane(pa[2])) {
            const double rh = std::hypot(p[0], p[1]), rc = std::sqrt(ri * ri - p[2] * p[2]);
            p[0] *= rc / rh;
            p[1] *= rc / rh;
          } else {
            const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            for (auto& c : p) c *= ri / n;
          }
        }
        m.nodes.push_back(p);
      }
      quad.connectivity.push_back(it->second);
    }
  }
  m.tet10 = std::move(quad);
  m.tet4 = ElementBlock{ElementType::tet4, {}, {}, {}};
  // Face sets now refer to the tet10 faces (6 nodes: corners, then mid-edges).
  const auto& lf = local_faces(ElementType::tet10);
  for (auto& [name, faces] : m.face_sets)
    for (auto& f : faces) {
      if (f.type != ElementType::tet4) continue;
      f.type = ElementType::tet10;
      f.n_nodes = 6;
      for (int k = 0; k < 6; ++k)
        f.nodes[static_cast<std::size_t>(k)] = m.tet10.nodes(f.element)[lf[static_cast<std::size_t>(f.local_face)].node[static_cast<std::size_t>(k)]];
    }
}

}  // namespace roadvib::mesh::detail
