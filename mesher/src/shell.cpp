// The shell: prisms extruded outward from the interior's boundary triangles on the inner sphere
// (radius R - t) to the outer sphere R, conforming with the interior by construction (no tie needed).
// Vertices above the deepest layer interface move horizontally (z kept, (x, y) scaled until |P| = R), the
// others radially, so every prism stays inside the soil layer of its triangle (whose edges never
// straddle an interface: the interface circles are protected features). The outer faces are the
// infinite-element ring, pole at the origin.
#include <cmath>
#include <fmt/format.h>
#include <unordered_map>

#include "parts.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/mesh/element.hpp"

namespace roadvib::mesh::detail {

namespace {
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
}  // namespace

void add_shell(GroundMesh& m) {
  const double R = m.spec.radius_m;
  const int n = m.spec.shell_layers;
  const bool quadratic = m.spec.order == 2;
  const bool layered = !m.spec.layer_depths_m.empty();
  const double z_deep = layered ? -m.spec.layer_depths_m.back() : 0.0;

  // Image of an inner-sphere point on the outer sphere.
  auto outer = [&](const Vec3& p) -> Vec3 {
    if (layered && p[2] >= z_deep) {
      const double s = std::sqrt((R * R - p[2] * p[2]) / (p[0] * p[0] + p[1] * p[1]));
      return {p[0] * s, p[1] * s, p[2]};
    }
    const double s = R / std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return {p[0] * s, p[1] * s, p[2] * s};
  };
  // Nodes along the extrusion line of an inner node: stations 1..2n (half steps), index 2k = layer k.
  std::unordered_map<std::size_t, std::vector<std::size_t>> line;
  auto station = [&](std::size_t v, int half_steps, bool needed_half) -> std::size_t {
    auto it = line.find(v);
    if (it == line.end()) {
      std::vector<std::size_t> ids(static_cast<std::size_t>(2 * n + 1), SIZE_MAX);
      ids[0] = v;
      const Vec3 p = m.nodes[v], q = outer(p);
      for (int h = 1; h <= 2 * n; ++h) {
        if (h % 2 == 1 && !needed_half) continue;
        const double t = static_cast<double>(h) / (2 * n);
        ids[static_cast<std::size_t>(h)] = m.nodes.size();
        m.nodes.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])});
      }
      it = line.emplace(v, std::move(ids)).first;
    }
    return it->second[static_cast<std::size_t>(half_steps)];
  };

  const auto& inner = m.face_sets["shell_interface"];
  ElementBlock& blk = quadratic ? m.wedge15 : m.wedge6;
  const ElementType wt = blk.type;
  auto& ring = m.ring;
  auto& free_surface = m.face_sets["free_surface"];
  const auto& lf = local_faces(wt);
  for (const FaceRef& f : inner) {
    const ElementBlock& tb = f.type == ElementType::tet10 ? m.tet10 : m.tet4;
    const int region = tb.region[f.element];
    // The face (a, b, c) faces outward; VTK's wedge wants (0,1,2) facing away from (3,4,5): (a, c, b).
    const std::size_t a = f.nodes[0], b = f.nodes[2], c = f.nodes[1];
    for (int k = 0; k < n; ++k) {
      const int lo = 2 * k, hi = 2 * k + 2;
      std::vector<std::size_t> w{station(a, lo, quadratic), station(b, lo, quadratic), station(c, lo, quadratic),
                                 station(a, hi, quadratic), station(b, hi, quadratic), station(c, hi, quadratic)};
      if (quadratic) {
        // Mid-edges of the wedge's edges 01 = (a, c), 12 = (c, b), 20 = (b, a) in the face's numbering.
        const std::size_t mab = f.nodes[5], mbc = f.nodes[4], mca = f.nodes[3];
        for (int h : {lo, hi})
          for (std::size_t md : {mab, mbc, mca}) w.push_back(station(md, h, false));
        for (std::size_t v : {a, b, c}) w.push_back(station(v, lo + 1, true));
      }
      const std::size_t e = blk.size();
      blk.connectivity.insert(blk.connectivity.end(), w.begin(), w.end());
      blk.region.push_back(region);
      blk.part.push_back(Part::shell);
      // Shell top: side faces on z = 0.
      for (int sf = 2; sf < 5; ++sf) {
        const LocalFace& L = lf[static_cast<std::size_t>(sf)];
        bool top = true;
        for (int j = 0; j < 4; ++j) top = top && m.nodes[w[static_cast<std::size_t>(L.node[static_cast<std::size_t>(j)])]][2] == 0.0;
        if (top) {
          FaceRef r{wt, e, sf, L.n, {}};
          for (int j = 0; j < L.n; ++j) r.nodes[static_cast<std::size_t>(j)] = w[static_cast<std::size_t>(L.node[static_cast<std::size_t>(j)])];
          free_surface.push_back(r);
        }
      }
      if (k == n - 1) {
        const LocalFace& L = lf[1];
        FaceRef r{wt, e, 1, L.n, {}};
        for (int j = 0; j < L.n; ++j) r.nodes[static_cast<std::size_t>(j)] = w[static_cast<std::size_t>(L.node[static_cast<std::size_t>(j)])];
        const Vec3 nn = cross(sub(m.nodes[r.nodes[1]], m.nodes[r.nodes[0]]), sub(m.nodes[r.nodes[2]], m.nodes[r.nodes[0]]));
        const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        if (!(len > 0)) throw SolverError(fmt::format("degenerate infinite-ring face {}", ring.faces.size()));
        ring.faces.push_back(r);
        ring.normal.push_back({nn[0] / len, nn[1] / len, nn[2] / len});
        ring.area_m2.push_back(0.5 * len);
      }
    }
  }
  ring.pole_m = {0.0, 0.0, 0.0};
  m.face_sets["infinite_ring"] = ring.faces;
}

}  // namespace roadvib::mesh::detail
