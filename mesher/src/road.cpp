// The road: a structured block of hex8 on top of the soil surface (layers top to bottom, each with at
// least one element through its thickness, about road_size_m in plane), with grid lines through the
// requested road-top points. Its bottom nodes are tied to the soil surface faces below them: the weights
// are the soil face's shape functions at the node (its generated face kernel), so any field linear in x, y, z
// passes the tie exactly.
#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

#include "parts.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/mesh/element.hpp"
#include "roadvib/mesh/kernels.hpp"

namespace roadvib::mesh::detail {

namespace {

/// Grid coordinates from break points: each interval cut into ceil(length / h) equal cells.
std::vector<double> grid(std::vector<double> breaks, double h) {
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
               breaks.end());
  std::vector<double> g{breaks.front()};
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double len = breaks[k + 1] - breaks[k];
    const int n = std::max(1, static_cast<int>(std::ceil(len / h - 1e-9)));
    for (int i = 1; i < n; ++i) g.push_back(breaks[k] + len * i / n);
    g.push_back(breaks[k + 1]);
  }
  return g;
}

/// Reference coordinates (a, b) of (x, y) in the plan view of the triangle p0 p1 p2: the inverse of its
/// corner map p0 + a (p1 - p0) + b (p2 - p0) onto the kernels' reference triangle (tri3 and tri6).
std::array<double, 2> plan_coordinates(const Vec3& p0, const Vec3& p1, const Vec3& p2, double x, double y) {
  const double d = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
  return {((x - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (y - p0[1])) / d,
          ((p1[0] - p0[0]) * (y - p0[1]) - (x - p0[0]) * (p1[1] - p0[1])) / d};
}
constexpr double kInsideTol = 1e-10;  // in reference coordinates

}  // namespace

void add_road(GroundMesh& m) {
  const GroundMeshSpec& s = m.spec;
  const double zt = s.road_thickness_m(), hx = 0.5 * s.road_length_m;
  std::vector<double> bx{-hx, hx}, by{s.road_y_min_m(), s.road_y_max_m()};
  for (const auto& p : s.points)
    if (p.position_m[2] > 1e-9) {  // road-top point (validated by resolved())
      bx.push_back(p.position_m[0]);
      by.push_back(p.position_m[1]);
    }
  const std::vector<double> gx = grid(bx, s.road_size_m), gy = grid(by, s.road_size_m);
  std::vector<double> gz{0.0};  // bottom (soil surface) to top
  std::vector<int> layer_of_cell;
  double z = 0;
  for (int L = static_cast<int>(s.road_layer_thickness_m.size()) - 1; L >= 0; --L) {
    const double t = s.road_layer_thickness_m[static_cast<std::size_t>(L)];
    const int nz = std::max(1, static_cast<int>(std::ceil(t / s.road_layer_max_size_m - 1e-9)));
    for (int i = 1; i <= nz; ++i) {
      gz.push_back(i == nz ? z + t : z + t * i / nz);
      layer_of_cell.push_back(L);
    }
    z += t;
  }
  gz.back() = zt;
  const std::size_t nx = gx.size(), ny = gy.size(), nz = gz.size();
  const std::size_t base = m.nodes.size();
  auto id = [&](std::size_t i, std::size_t j, std::size_t k) { return base + (k * ny + j) * nx + i; };
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) m.nodes.push_back({gx[i], gy[j], gz[k]});

  ElementBlock& h = m.hex8;
  auto& top = m.face_sets["road_top"];
  auto& bottom = m.face_sets["road_bottom"];
  auto& free_surface = m.face_sets["free_surface"];
  const auto& lf = local_faces(ElementType::hex8);
  for (std::size_t k = 0; k + 1 < nz; ++k)
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = 0; i + 1 < nx; ++i) {
        const std::array<std::size_t, 8> v{id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
                                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        const std::size_t e = h.size();
        h.connectivity.insert(h.connectivity.end(), v.begin(), v.end());
        h.region.push_back(m.n_soil_regions + layer_of_cell[k]);
        h.part.push_back(Part::road);
        auto face = [&](int f) {
          FaceRef r{ElementType::hex8, e, f, 4, {}};
          for (int q = 0; q < 4; ++q) r.nodes[static_cast<std::size_t>(q)] = v[static_cast<std::size_t>(lf[static_cast<std::size_t>(f)].node[static_cast<std::size_t>(q)])];
          return r;
        };
        if (k == 0) bottom.push_back(face(0));
        if (k + 2 == nz) top.push_back(face(1));
        if (j == 0) free_surface.push_back(face(2));
        if (i + 2 == nx) free_surface.push_back(face(3));
        if (j + 2 == ny) free_surface.push_back(face(4));
        if (i == 0) free_surface.push_back(face(5));
      }

  // Ties: each bottom node to the soil surface face containing it (a uniform bucket grid in plan).
  const auto& soil = m.face_sets["soil_under_road"];
  const double cell = 1.0, x0 = -hx - 1, y0 = s.road_y_min_m() - 1;
  const std::size_t cx = static_cast<std::size_t>(std::ceil((2 * hx + 2) / cell)),
                    cy = static_cast<std::size_t>(std::ceil((s.road_width_m + 2) / cell));
  std::vector<std::vector<std::size_t>> bucket(cx * cy);
  for (std::size_t f = 0; f < soil.size(); ++f) {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int q = 0; q < 3; ++q)
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::min(lo[d], m.nodes[soil[f].nodes[static_cast<std::size_t>(q)]][static_cast<std::size_t>(d)]);
        hi[d] = std::max(hi[d], m.nodes[soil[f].nodes[static_cast<std::size_t>(q)]][static_cast<std::size_t>(d)]);
      }
    const auto i0 = static_cast<std::size_t>(std::max(0.0, std::floor((lo[0] - x0) / cell)));
    const auto i1 = std::min(cx - 1, static_cast<std::size_t>(std::floor((hi[0] - x0) / cell)));
    const auto j0 = static_cast<std::size_t>(std::max(0.0, std::floor((lo[1] - y0) / cell)));
    const auto j1 = std::min(cy - 1, static_cast<std::size_t>(std::floor((hi[1] - y0) / cell)));
    for (std::size_t j = j0; j <= j1; ++j)
      for (std::size_t i = i0; i <= i1; ++i) bucket[j * cx + i].push_back(f);
  }
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t node = id(i, j, 0);
      const double x = gx[i], y = gy[j];
      const auto bi = static_cast<std::size_t>((x - x0) / cell), bj = static_cast<std::size_t>((y - y0) / cell);
      bool found = false;
      for (std::size_t f : bucket[bj * cx + bi]) {
        const FaceRef& F = soil[f];
        const fem::ElementKernel& k = face_kernel_of(F.n_nodes);
        const auto xi = plan_coordinates(m.nodes[F.nodes[0]], m.nodes[F.nodes[1]], m.nodes[F.nodes[2]], x, y);
        if (!k.contains(xi.data(), kInsideTol)) continue;
        TieConstraint t{node, F, F.n_nodes, {}, {}};
        double N[6];
        k.shape_values(xi.data(), N);
        for (int q = 0; q < F.n_nodes; ++q) {
          t.soil_node[static_cast<std::size_t>(q)] = F.nodes[static_cast<std::size_t>(q)];
          t.weight[static_cast<std::size_t>(q)] = N[q];
        }
        m.ties.push_back(t);
        found = true;
        break;
      }
      if (!found) throw SolverError(fmt::format("road-bottom node at ({}, {}) has no soil surface face below it", x, y));
    }
}

void add_requested_nodes(GroundMesh& m) {
  for (const auto& p : m.spec.points) {
    const bool road_top = p.position_m[2] > 1e-9;
    std::size_t best = SIZE_MAX;
    double best_d = 1e-6;  // requested points are mesh vertices exactly (to round-off)
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      const Vec3& q = m.nodes[i];
      const double d = std::hypot(q[0] - p.position_m[0], q[1] - p.position_m[1], q[2] - p.position_m[2]);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    if (best == SIZE_MAX)
      throw SolverError(fmt::format("requested point '{}' ({}, {}, {}) is not a mesh node ({})", p.name, p.position_m[0],
                                    p.position_m[1], p.position_m[2], road_top ? "road top" : "soil"));
    m.node_sets[p.name] = {best};
  }
}

}  // namespace roadvib::mesh::detail
