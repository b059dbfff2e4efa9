// Sizing field and protected features of the interior mesh: the surface circle and the layer-interface
// circles (so no boundary triangle straddles a layer: the shell then stays inside one layer), the road
// outline on z = 0, the receiver line cut at every receiver (each receiver a polyline end, hence a CGAL
// corner and a mesh vertex), and isolated corners for the other requested points.
// CGAL Mesh_3 traps: a closed polyline repeats its first point exactly (a near-coincident end point
// creates micro-tetrahedra); polylines may meet only at their end points.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "parts.hpp"

namespace roadvib::mesh::detail {

double size_field(const GroundMeshSpec& s, const Point& p) {
  double h = s.interior_size_m;
  for (const auto& b : s.refined_regions) {
    double d2 = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      const double e = std::max({b.min_m[j] - p[j], 0.0, p[j] - b.max_m[j]});
      d2 += e * e;
    }
    h = std::min(h, b.size_m + s.grading * std::sqrt(d2));
  }
  return h;
}

namespace {

/// Closed polyline of a horizontal circle; chord sag r (1 - cos(pi/n)) ~ r pi^2 / (2 n^2) kept below
/// 5e-4 m (snap.cpp moves the vertices onto the exact circle). Not finer: CGAL's Polyline::locate is a
/// linear scan, called for every feature query (it took ~10 % of the meshing time with 1e-5 m).
std::vector<Point> circle(double r, double z) {
  const double pi = std::numbers::pi;
  const int n = std::max(64, static_cast<int>(std::ceil(pi * std::sqrt(r / 1e-3))));
  std::vector<Point> l;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * pi * k / n;
    l.push_back({r * std::cos(a), r * std::sin(a), z});
  }
  l.push_back(l.front());  // exactly the first point
  return l;
}

bool same(const Point& a, const Point& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

}  // namespace

void feature_lines(const GroundMeshSpec& s, double ri, std::vector<std::vector<Point>>& lines,
                   std::vector<Point>& corners) {
  constexpr double tol = 1e-9;
  lines.push_back(circle(ri, 0.0));
  for (double d : s.layer_depths_m) lines.push_back(circle(std::sqrt(ri * ri - d * d), -d));

  const double hx = 0.5 * s.road_length_m, y0 = s.road_y_min_m(), y1 = s.road_y_max_m();
  auto in_footprint = [&](const Vec3& p) {
    return s.road && std::abs(p[0]) <= hx + tol && p[1] >= y0 - tol && p[1] <= y1 + tol;
  };
  // Requested soil points: those on the surface line x = 0, south of the road, form the receiver
  // line; the rest become isolated corners.
  const bool line_from_edge = s.road && y0 <= 0.0 && y1 >= 0.0;
  const double y_start = line_from_edge ? y0 : 0.0;
  std::vector<Point> line_pts, others;
  for (const auto& rp : s.points) {
    const Vec3& p = rp.position_m;
    if (p[2] > tol) continue;  // on the road top: a road node
    if (std::abs(p[2]) <= tol && std::abs(p[0]) <= tol && p[1] <= y_start + tol && !(in_footprint(p) && p[1] > y0 + tol))
      line_pts.push_back({0.0, p[1], 0.0});
    else
      others.push_back(p);
  }
  std::sort(line_pts.begin(), line_pts.end(), [](const Point& a, const Point& b) { return a[1] > b[1]; });
  line_pts.erase(std::unique(line_pts.begin(), line_pts.end(), same), line_pts.end());
  if (line_from_edge && !line_pts.empty() && line_pts.front()[1] < y0 - tol) line_pts.insert(line_pts.begin(), {0.0, y0, 0.0});
  for (std::size_t k = 0; k + 1 < line_pts.size(); ++k) lines.push_back({line_pts[k], line_pts[k + 1]});
  // A single point on the line (e.g. the load at the origin alone) makes no polyline: it is an isolated
  // corner (or a cut of the road outline) like the other requested points, not dropped.
  if (line_pts.size() == 1) others.push_back(line_pts.front());

  if (s.road) {
    // Outline sides, each an open polyline (the rectangle's corners are polyline ends), cut where the
    // receiver line or a requested surface point meets them.
    std::vector<Point> cuts;
    if (!line_pts.empty() && line_from_edge) cuts.push_back({0.0, y0, 0.0});
    for (const auto& p : others)
      if (std::abs(p[2]) <= tol && in_footprint(p) &&
          (std::abs(std::abs(p[0]) - hx) <= tol || std::abs(p[1] - y0) <= tol || std::abs(p[1] - y1) <= tol))
        cuts.push_back(p);
    const Point c[4] = {{-hx, y0, 0.0}, {hx, y0, 0.0}, {hx, y1, 0.0}, {-hx, y1, 0.0}};
    for (int k = 0; k < 4; ++k) {
      const Point a = c[k], b = c[(k + 1) % 4];
      std::vector<std::pair<double, Point>> pts{{0.0, a}, {1.0, b}};
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      for (const auto& q : cuts) {
        const double t = ((q[0] - a[0]) * (b[0] - a[0]) + (q[1] - a[1]) * (b[1] - a[1])) / (len * len);
        const double ex = a[0] + t * (b[0] - a[0]) - q[0], ey = a[1] + t * (b[1] - a[1]) - q[1];
        if (t > 1e-12 && t < 1 - 1e-12 && std::hypot(ex, ey) <= tol) pts.push_back({t, {q[0], q[1], 0.0}});
      }
      std::sort(pts.begin(), pts.end(), [](const auto& u, const auto& v) { return u.first < v.first; });
      for (std::size_t j = 0; j + 1 < pts.size(); ++j) lines.push_back({pts[j].second, pts[j + 1].second});
    }
  }
  // Isolated corners: requested soil points not already a polyline end.
  for (const auto& p : others) {
    bool is_end = false;
    for (const auto& l : lines)
      if (same(l.front(), p) || same(l.back(), p)) is_end = true;
    if (!is_end) corners.push_back(p);
  }
}

}  // namespace roadvib::mesh::detail
