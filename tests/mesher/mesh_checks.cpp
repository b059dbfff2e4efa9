// Independent checks of a GroundMesh (see mesh_checks.hpp): topology by sorting faces, geometry by
// direct evaluation, solid angles, the linear patch test through the generated kernels' shape functions.
#include "mesh_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "roadvib/mesh/element.hpp"
#include "roadvib/mesh/kernels.hpp"

namespace roadvib::mesh::check {

namespace {
using Key = std::vector<std::size_t>;
Key corner_key(const FaceRef& f) {
  const int nc = f.n_nodes == 6 ? 3 : f.n_nodes == 8 ? 4 : f.n_nodes;
  Key k(f.nodes.begin(), f.nodes.begin() + nc);
  std::sort(k.begin(), k.end());
  return k;
}
double norm(const Vec3& p) { return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); }
}  // namespace

std::vector<std::string> face_topology(const GroundMesh& m) {
  std::vector<std::string> problems;
  std::map<Key, int> count;
  for (const auto* b : m.blocks())
    for (std::size_t e = 0; e < b->size(); ++e)
      for (const auto& lf : local_faces(b->type)) {
        const int nc = lf.n == 6 ? 3 : lf.n == 8 ? 4 : lf.n;
        Key k;
        for (int j = 0; j < nc; ++j) k.push_back(b->nodes(e)[lf.node[static_cast<std::size_t>(j)]]);
        std::sort(k.begin(), k.end());
        ++count[k];
      }
  std::map<Key, int> in_sets;
  for (const char* name : {"free_surface", "road_top", "infinite_ring", "road_bottom", "soil_under_road"}) {
    auto it = m.face_sets.find(name);
    if (it == m.face_sets.end()) continue;
    for (const auto& f : it->second) ++in_sets[corner_key(f)];
  }
  std::size_t shared_by_more = 0, boundary_not_in_set = 0;
  for (const auto& [k, c] : count) {
    if (c > 2) ++shared_by_more;
    if (c == 1 && !in_sets.count(k)) ++boundary_not_in_set;
  }
  std::size_t set_face_not_boundary = 0, listed_twice = 0;
  for (const auto& [k, c] : in_sets) {
    if (c > 1) ++listed_twice;
    auto it = count.find(k);
    if (it == count.end() || it->second != 1) ++set_face_not_boundary;
  }
  if (shared_by_more) problems.push_back(std::to_string(shared_by_more) + " faces shared by more than two elements");
  if (boundary_not_in_set) problems.push_back(std::to_string(boundary_not_in_set) + " boundary faces in no face set");
  if (set_face_not_boundary) problems.push_back(std::to_string(set_face_not_boundary) + " face-set faces not on the boundary");
  if (listed_twice) problems.push_back(std::to_string(listed_twice) + " faces listed twice in the face sets");
  return problems;
}

std::vector<std::string> face_geometry(const GroundMesh& m) {
  std::vector<std::string> problems;
  const auto& s = m.spec;
  const double zt = s.road ? s.road_thickness_m() : 0.0, hx = 0.5 * s.road_length_m;
  auto all = [&](const FaceRef& f, auto pred) {
    for (int j = 0; j < f.n_nodes; ++j)
      if (!pred(m.nodes[f.nodes[static_cast<std::size_t>(j)]])) return false;
    return true;
  };
  auto on_z = [](double z) { return [z](const Vec3& p) { return std::abs(p[2] - z) < 1e-12; }; };
  auto bad = [&](const char* set, const auto& pred) {
    auto it = m.face_sets.find(set);
    if (it == m.face_sets.end()) return;
    std::size_t n = 0;
    for (const auto& f : it->second)
      if (!pred(f)) ++n;
    if (n) problems.push_back(std::to_string(n) + " faces of " + set + " off their surface");
  };
  bad("road_top", [&](const FaceRef& f) { return f.type == ElementType::hex8 && all(f, on_z(zt)); });
  bad("road_bottom", [&](const FaceRef& f) { return f.type == ElementType::hex8 && all(f, on_z(0.0)); });
  bad("soil_under_road", [&](const FaceRef& f) { return f.type != ElementType::hex8 && all(f, on_z(0.0)); });
  bad("infinite_ring", [&](const FaceRef& f) {
    return all(f, [&](const Vec3& p) { return std::abs(norm(p) - s.radius_m) < 1e-9 * s.radius_m && p[2] <= 0; });
  });
  bad("free_surface", [&](const FaceRef& f) {
    if (f.type != ElementType::hex8) return all(f, on_z(0.0));
    return all(f, [&](const Vec3& p) { return std::abs(p[1] - s.road_y_min_m()) < 1e-12; }) ||
           all(f, [&](const Vec3& p) { return std::abs(p[1] - s.road_y_max_m()) < 1e-12; }) ||
           all(f, [&](const Vec3& p) { return std::abs(std::abs(p[0]) - hx) < 1e-12; });
  });
  return problems;
}

double ring_solid_angle(const GroundMesh& m) {
  double omega = 0;
  for (const auto& f : m.ring.faces) {
    Vec3 r[3];
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[j][static_cast<std::size_t>(k)] = m.nodes[f.nodes[static_cast<std::size_t>(j)]][static_cast<std::size_t>(k)] - m.ring.pole_m[static_cast<std::size_t>(k)];
    const double l[3] = {norm(r[0]), norm(r[1]), norm(r[2])};
    auto dot = [](const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    const double triple = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                          r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
    const double den = l[0] * l[1] * l[2] + dot(r[0], r[1]) * l[2] + dot(r[0], r[2]) * l[1] + dot(r[1], r[2]) * l[0];
    omega += 2 * std::atan2(triple, den);
  }
  return omega;
}

std::size_t elements_outside_their_layer(const GroundMesh& m) {
  const auto& s = m.spec;
  std::vector<std::pair<double, double>> range;  // z range [lo, hi] per region
  double top = 0;
  for (std::size_t k = 0; k <= s.layer_depths_m.size(); ++k) {
    const double bottom = k < s.layer_depths_m.size() ? -s.layer_depths_m[k] : -1e300;
    range.emplace_back(bottom, top);
    top = bottom;
  }
  if (s.road) {
    double z = s.road_thickness_m();
    for (double t : s.road_layer_thickness_m) {
      range.emplace_back(z - t, z);
      z -= t;
    }
  }
  std::size_t bad = 0;
  for (const auto* b : m.blocks())
    for (std::size_t e = 0; e < b->size(); ++e) {
      const auto [lo, hi] = range[static_cast<std::size_t>(b->region[e])];
      for (int i = 0; i < nodes_per_element(b->type); ++i) {
        const double z = m.nodes[b->nodes(e)[i]][2];
        if (z < lo - 1e-12 || z > hi + 1e-12) {
          ++bad;
          break;
        }
      }
    }
  return bad;
}

double fraction_of_edges_within(const GroundMesh& m, const SizedBox& box, double factor, std::size_t& n_edges) {
  auto inside = [&](const Vec3& p) {
    for (std::size_t k = 0; k < 3; ++k)
      if (p[k] < box.min_m[k] - 1e-12 || p[k] > box.max_m[k] + 1e-12) return false;
    return true;
  };
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for (const ElementBlock* b : {&m.tet4, &m.tet10})
    for (std::size_t e = 0; e < b->size(); ++e)
      for (const auto& ed : local_edges(b->type)) {
        const std::size_t u = b->nodes(e)[ed[0]], v = b->nodes(e)[ed[1]];
        if (inside(m.nodes[u]) && inside(m.nodes[v])) edges.insert({std::min(u, v), std::max(u, v)});
      }
  std::size_t ok = 0;
  for (const auto& [u, v] : edges) {
    const Vec3 &a = m.nodes[u], &c = m.nodes[v];
    if (std::hypot(a[0] - c[0], a[1] - c[1], a[2] - c[2]) <= factor * box.size_m) ++ok;
  }
  n_edges = edges.size();
  return edges.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(edges.size());
}

double linear_field_error(const GroundMesh& m) {
  // u(x) = a + B x, one component is enough to test a linear patch (each component is independent).
  const double a = 0.7, B[3] = {0.31, -1.7, 2.3};
  auto exact = [&](const Vec3& p) { return a + B[0] * p[0] + B[1] * p[1] + B[2] * p[2]; };
  std::vector<double> u(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) u[i] = exact(m.nodes[i]);
  double scale = 0;
  for (double v : u) scale = std::max(scale, std::abs(v));
  double err = 0;
  for (const auto& t : m.ties) {  // road-bottom values from the soil only
    double v = 0;
    for (int j = 0; j < t.n; ++j) v += t.weight[static_cast<std::size_t>(j)] * u[t.soil_node[static_cast<std::size_t>(j)]];
    err = std::max(err, std::abs(v - u[t.node]) / scale);
    u[t.node] = v;
  }
  for (const auto* b : m.blocks()) {
    // Shape values at the points of the kernel's mass rule, in the kernel's node order.
    const fem::ElementKernel& k = kernel_of(b->type);
    const std::size_t n = static_cast<std::size_t>(k.n_nodes);
    std::vector<double> N(n * static_cast<std::size_t>(k.mass_rule.n_points));
    for (int q = 0; q < k.mass_rule.n_points; ++q) k.shape_values(k.mass_rule.xi + 3 * q, N.data() + n * static_cast<std::size_t>(q));
    std::size_t nodes[kMaxElementNodes];
    for (std::size_t e = 0; e < b->size(); ++e) {
      kernel_nodes(b->type, b->nodes(e), nodes);
      for (std::size_t q = 0; q < static_cast<std::size_t>(k.mass_rule.n_points); ++q) {
        Vec3 x{0, 0, 0};
        double uh = 0;
        for (std::size_t j = 0; j < n; ++j) {
          const double Nj = N[n * q + j];
          for (std::size_t i = 0; i < 3; ++i) x[i] += Nj * m.nodes[nodes[j]][i];
          uh += Nj * u[nodes[j]];
        }
        err = std::max(err, std::abs(uh - exact(x)) / scale);
      }
    }
  }
  return err;
}

std::size_t nonconforming_interface_faces(const GroundMesh& m) {
  std::set<Key> wedge_inner;
  for (const ElementBlock* b : {&m.wedge6, &m.wedge15})
    for (std::size_t e = 0; e < b->size(); ++e) {
      const auto& lf = local_faces(b->type)[0];
      Key k;
      for (int j = 0; j < lf.n; ++j) k.push_back(b->nodes(e)[lf.node[static_cast<std::size_t>(j)]]);
      std::sort(k.begin(), k.end());
      wedge_inner.insert(k);
    }
  std::size_t bad = 0;
  for (const auto& f : m.face_sets.at("shell_interface")) {
    Key k(f.nodes.begin(), f.nodes.begin() + f.n_nodes);
    std::sort(k.begin(), k.end());
    if (!wedge_inner.count(k)) ++bad;
  }
  return bad;
}

}  // namespace roadvib::mesh::check
