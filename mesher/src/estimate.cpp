// Element and node counts, memory and time of a mesh from its resolved inputs (see mesh_estimate.hpp).
#include "roadvib/mesh/mesh_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "parts.hpp"

namespace roadvib::mesh {

namespace {

// Measured ratios of this mesher's meshes (CGAL Mesh_3 with interior_cgal.cpp's criteria, the default
// cell_size_factor and facet_size_factor): tetrahedra per unit of the integral of 1 / h^3 over the interior,
// triangles of the inner sphere per unit of the integral of 1 / h^2 over it (one prism per triangle and shell
// layer), vertices per tetrahedron and per sphere triangle (the interior's boundary and the shell's outer
// face), edges per tetrahedron (tet10's mid-edge nodes; wedge15 adds two per prism).
constexpr double kTetsPerUnit = 19.3;
constexpr double kTrianglesPerUnit = 4.2;
constexpr double kVerticesPerTet = 0.157;
constexpr double kVerticesPerTriangle = 0.906;
constexpr double kEdgesPerTet = 1.25;
// The mesher's memory per tetrahedron (CGAL's triangulation and complex while it meshes, the GroundMesh
// after) and the process's base, MB; the meshing time per tetrahedron, from the same runs.
constexpr double kBytesPerTet = 470;
constexpr double kBaseMb = 10;
constexpr double kSecondsPerTet = 2.5e-5;

/// The integral of 1 / h^3 over the interior (|p| < ri, z < 0) by an adaptive octree: a cell is split while
/// the size field varies by more than 30 % over it (down to kMaxDepth levels) or it straddles the sphere
/// (down to kBoundaryDepth); a cell is then counted with its share of sample points inside and their mean
/// of 1 / h^3.
class InteriorIntegral {
 public:
  InteriorIntegral(const GroundMeshSpec& s, double ri) : s_(s), ri_(ri) {}

  double operator()() {
    const int n = 16;
    const double d = 2 * ri_ / n;
    double sum = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n / 2; ++k) sum += cell({-ri_ + i * d, -ri_ + j * d, -ri_ + k * d}, d, 0);
    return sum;
  }

 private:
  double cell(const detail::Point& lo, double d, int depth) {
    // The cell's corners and centre.
    double inv_h3 = 0, h_min = 1e300, h_max = 0;
    int inside = 0;
    for (int c = 0; c < 9; ++c) {
      const detail::Point p = c < 8 ? detail::Point{lo[0] + (c & 1) * d, lo[1] + ((c >> 1) & 1) * d, lo[2] + ((c >> 2) & 1) * d}
                                    : detail::Point{lo[0] + 0.5 * d, lo[1] + 0.5 * d, lo[2] + 0.5 * d};
      if (p[2] > 0 || std::hypot(p[0], p[1], p[2]) > ri_) continue;
      const double h = detail::size_field(s_, p);
      ++inside, inv_h3 += 1 / (h * h * h), h_min = std::min(h_min, h), h_max = std::max(h_max, h);
    }
    // A cell wholly outside: its nearest point to the centre lies beyond the sphere (or above z = 0).
    if (inside == 0) {
      const double cx = std::clamp(0.0, lo[0], lo[0] + d), cy = std::clamp(0.0, lo[1], lo[1] + d),
                   cz = std::clamp(0.0, lo[2], lo[2] + d);
      if (lo[2] >= 0 || std::hypot(cx, cy, cz) >= ri_) return 0;
    }
    const bool straddles = inside > 0 && inside < 9;
    if ((depth < kBoundaryDepth && (inside == 0 || straddles)) || (depth < kMaxDepth && h_max > 1.3 * h_min)) {
      double sum = 0;
      const double e = 0.5 * d;
      for (int c = 0; c < 8; ++c)
        sum += cell({lo[0] + (c & 1) * e, lo[1] + ((c >> 1) & 1) * e, lo[2] + ((c >> 2) & 1) * e}, e, depth + 1);
      return sum;
    }
    return inside == 0 ? 0 : d * d * d * (double(inside) / 9) * inv_h3 / double(inside);
  }

  static constexpr int kMaxDepth = 6, kBoundaryDepth = 3;
  const GroundMeshSpec& s_;
  double ri_;
};

/// The integral of 1 / h^2 over the inner hemisphere's curved surface (midpoint rule in the polar angle
/// from the pole below and the azimuth).
double sphere_integral(const GroundMeshSpec& s, double ri) {
  const int nt = 90, np = 180;
  const double pi = std::numbers::pi, dt = 0.5 * pi / nt, dp = 2 * pi / np;
  double sum = 0;
  for (int i = 0; i < nt; ++i) {
    const double t = (i + 0.5) * dt;  // from the bottom pole (z = -ri) to the rim (z = 0)
    for (int j = 0; j < np; ++j) {
      const double p = (j + 0.5) * dp;
      const detail::Point x{ri * std::sin(t) * std::cos(p), ri * std::sin(t) * std::sin(p), -ri * std::cos(t)};
      const double h = detail::size_field(s, x);
      sum += ri * ri * std::sin(t) * dt * dp / (h * h);
    }
  }
  return sum;
}

std::string count(double n) { return n < 1e5 ? fmt::format("{:.0f}", n) : fmt::format("{:.2g}", n); }

}  // namespace

MeshEstimate estimate_mesh(const GroundMeshSpec& s) {
  MeshEstimate e;
  const double ri = s.radius_m - s.shell_thickness_m;
  e.tetrahedra = kTetsPerUnit * InteriorIntegral(s, ri)();
  const double triangles = kTrianglesPerUnit * sphere_integral(s, ri);
  e.prisms = triangles * s.shell_layers;
  // The shell repeats the sphere's vertices at every further layer's outer face (half a vertex per triangle).
  e.nodes = kVerticesPerTet * e.tetrahedra + kVerticesPerTriangle * triangles + 0.5 * triangles * (s.shell_layers - 1);
  if (s.order == 2) e.nodes += kEdgesPerTet * e.tetrahedra + 2 * e.prisms;
  if (s.road) {
    double nz = 0;
    for (double t : s.road_layer_thickness_m) nz += std::max(1.0, std::ceil(t / s.road_layer_max_size_m - 1e-9));
    const double nx = std::ceil(s.road_length_m / s.road_size_m) + 1, ny = std::ceil(s.road_width_m / s.road_size_m) + 1;
    e.hexahedra = nx * ny * nz;
    e.nodes += (nx + 1) * (ny + 1) * (nz + 1);
  }
  constexpr double MB = 1024.0 * 1024.0;
  e.resources.add_memory("mesher", kBytesPerTet * e.tetrahedra / MB).add_memory("base", kBaseMb);
  e.resources.add_time("meshing", kSecondsPerTet * e.tetrahedra);
  e.resources.basis = "from the size field: " + format_mesh_counts(e);
  return e;
}

std::string format_mesh_counts(const MeshEstimate& e) {
  return fmt::format("about {} elements ({} tetrahedra, {} prisms, {} hexahedra), {} nodes", count(e.elements()),
                     count(e.tetrahedra), count(e.prisms), count(e.hexahedra), count(e.nodes));
}

std::string finest_size_option(const GroundMeshSpec& s) {
  GroundMeshSpec plain = s;
  plain.refined_regions.clear();
  const double ri = s.radius_m - s.shell_thickness_m;
  const double all = InteriorIntegral(s, ri)(), background = InteriorIntegral(plain, ri)();
  if (all <= 2 * background) return "--interior-size-m";
  // The smallest refined box decides: a default one (road zone, receiver line) is --refined-size-m's.
  const auto finest = std::min_element(s.refined_regions.begin(), s.refined_regions.end(),
                                       [](const SizedBox& a, const SizedBox& b) { return a.size_m < b.size_m; });
  return finest->name == "road_zone" || finest->name == "receiver_line" ? "--refined-size-m" : "mesh.refined";
}

std::string coarser_mesh_advice(const GroundMeshSpec& s) {
  std::string refined;
  for (const auto& b : s.refined_regions)
    if (b.name == "road_zone" || b.name == "receiver_line") refined = fmt::format(" or --refined-size-m (now {:g} m)", b.size_m);
  return fmt::format("a larger --interior-size-m (now {:g} m){}, a larger --grading (now {:g}), or a smaller --radius-m "
                     "(now {:g} m)",
                     s.interior_size_m, refined, s.grading, s.radius_m);
}

void require_mesh_fits(const MeshEstimate& e, const std::string& option, const std::string& reduce) {
  require_memory(e.resources, option, fmt::format("{} would be meshed; {}", format_mesh_counts(e), reduce));
}

}  // namespace roadvib::mesh
