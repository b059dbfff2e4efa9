// The hexahedral hemisphere: a rectilinear core and, over each of its outer faces, a block of elements along
// the rays from the centre to the sphere (hex_hemisphere.hpp). Each 27-node element takes its nodes from the
// blocks' analytic maps, so neighbouring elements share nodes exactly; coincident nodes are merged by position.
#include "roadvib/mesh/hex_hemisphere.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "roadvib/common/point_index.hpp"

namespace roadvib::mesh {

namespace {

using P3 = std::array<double, 3>;

/// Edges from a to b (a < b) at spacing no larger than h, through every break inside (a, b).
std::vector<double> edges(double a, double b, double h, std::vector<double> breaks) {
  std::vector<double> pts{a};
  std::sort(breaks.begin(), breaks.end());
  for (double x : breaks)
    if (x > a + 1e-9 * (b - a) && x < b - 1e-9 * (b - a)) pts.push_back(x);
  pts.push_back(b);
  std::vector<double> out{a};
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil((pts[i + 1] - pts[i]) / h - 1e-9)));
    for (std::size_t k = 1; k <= n; ++k) out.push_back(pts[i] + (pts[i + 1] - pts[i]) * double(k) / double(n));
  }
  return out;
}

/// Edges with their midpoints: 2 n + 1 values for n elements.
std::vector<double> with_midpoints(const std::vector<double>& e) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < e.size(); ++i) out.push_back(e[i]), out.push_back(0.5 * (e[i] + e[i + 1]));
  out.push_back(e.back());
  return out;
}

}  // namespace

HexHemisphereSpec resolved(const HexHemisphereSpec& in) {
  HexHemisphereSpec s = in;
  const auto fail = [](const std::string& what) { throw std::invalid_argument("hexahedral hemisphere: " + what); };
  if (!(s.radius_m > 0) || !std::isfinite(s.radius_m)) fail("the radius must be positive, got " + std::to_string(s.radius_m) + " m");
  if (s.core_m == 0) s.core_m = s.radius_m / 2.5;
  if (s.core_x_m == 0) s.core_x_m = s.core_m;
  if (s.core_depth_m == 0) s.core_depth_m = s.core_m;
  const double corner = std::sqrt(s.core_x_m * s.core_x_m + s.core_m * s.core_m + s.core_depth_m * s.core_depth_m);
  if (!(s.core_depth_m > 0) || s.core_depth_m < s.size_m)
    fail("the core's depth must be at least the element size, got " + std::to_string(s.core_depth_m) + " m");
  for (double z : s.z_breaks_m)
    if (z < -s.core_depth_m && s.core_depth_m < s.core_m)
      fail("a layer interface (z = " + std::to_string(z) + " m) lies below a core shallower than wide (" +
           std::to_string(s.core_depth_m) + " m deep): deepen the core");
  if (!(s.core_m > 0) || !(s.core_x_m > 0) || !(corner < 0.95 * s.radius_m))
    fail("the core's corner must lie inside the sphere: sqrt(b^2 + a^2 + c^2) < 0.95 R, got a = " + std::to_string(s.core_m) +
         " m, b = " + std::to_string(s.core_x_m) + " m for R = " + std::to_string(s.radius_m) + " m");
  if (!(s.size_m > 0) || s.size_m > s.core_m) fail("the element size must lie in (0, a], got " + std::to_string(s.size_m) + " m");
  if (s.radial_size_m == 0) s.radial_size_m = s.size_m;
  if (!(s.radial_size_m > 0)) fail("the radial element size must be positive");
  for (double z : s.z_breaks_m)
    if (!(z < 0) || !std::isfinite(z)) fail("layer interfaces must lie below the surface (z < 0), got " + std::to_string(z) + " m");
  if (!s.road_z_m.empty()) {
    if (s.quarter) fail("a road needs the whole hemisphere (the road and the wheels are not symmetric about x = 0 and y = 0)");
    if (s.road_z_m.front() != 0) fail("the road's element edges start at z = 0");
    for (std::size_t i = 1; i < s.road_z_m.size(); ++i)
      if (!(s.road_z_m[i] > s.road_z_m[i - 1])) fail("the road's element edges must increase");
    if (s.road_z_m.size() < 2) fail("the road needs at least one element through its thickness");
    if (!(s.road_width_m > 0) || !(s.road_length_m > 0)) fail("the road's width and length must be positive");
    if (0.5 * s.road_length_m > s.core_x_m * (1 + 1e-12))
      fail("the road (" + std::to_string(s.road_length_m) + " m long) must lie inside the core (half-length " +
           std::to_string(s.core_x_m) + " m)");
    if (std::abs(s.road_axis_y_m) + 0.5 * s.road_width_m > s.core_m * (1 + 1e-12))
      fail("the road's strip (axis " + std::to_string(s.road_axis_y_m) + " m, width " + std::to_string(s.road_width_m) +
           " m) must lie inside the core (half-width " + std::to_string(s.core_m) + " m)");
  }
  return s;
}

HexHemisphere build_hex_hemisphere(const HexHemisphereSpec& in) {
  HexHemisphere m;
  m.spec = resolved(in);
  const auto& s = m.spec;
  const double a = s.core_m, b = s.core_x_m, cd = s.core_depth_m, R = s.radius_m;
  std::vector<double> zb;
  for (double z : s.z_breaks_m)
    if (z > -cd) zb.push_back(z);
  std::vector<double> xb = s.x_breaks_m, yb = s.y_breaks_m;
  if (m.has_road()) {
    xb.push_back(-0.5 * s.road_length_m), xb.push_back(0.5 * s.road_length_m);
    yb.push_back(m.road_y_min_m()), yb.push_back(m.road_y_max_m());
  }
  m.core_x_m = edges(s.quarter ? 0.0 : -b, b, s.size_m, xb);
  m.core_y_m = edges(s.quarter ? 0.0 : -a, a, s.size_m, yb);
  m.core_z_m = edges(-cd, 0.0, s.size_m, zb);
  m.n_radial = static_cast<std::size_t>(std::max(1.0, std::ceil((R - a) / s.radial_size_m - 1e-9)));
  PointIndex index(1e-9 * R);
  // One structured block: node (i, j, k) of the block's (2 n + 1)^3 lattice at map(u[i], v[j], w[k]); keep(ei,
  // ej, ek) selects its elements (all by default).
  const auto add_block = [&](std::uint8_t block, const std::vector<double>& u, const std::vector<double>& v,
                             const std::vector<double>& w, auto&& map, bool radial, auto&& keep) {
    const std::size_t nu = (u.size() - 1) / 2, nv = (v.size() - 1) / 2, nw = (w.size() - 1) / 2;
    for (std::size_t ek = 0; ek < nw; ++ek)
      for (std::size_t ej = 0; ej < nv; ++ej)
        for (std::size_t ei = 0; ei < nu; ++ei) {
          if (!keep(ei, ej, ek)) continue;
          Hex27 h{};
          for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
              for (int i = 0; i < 3; ++i)
                h[std::size_t(i + 3 * j + 9 * k)] = index.insert(map(u[2 * ei + std::size_t(i)], v[2 * ej + std::size_t(j)],
                                                                     w[2 * ek + std::size_t(k)]));
          m.elements.push_back(h);
          m.block.push_back(block);
          m.on_sphere.push_back(radial && ek + 1 == nw ? 1 : 0);
        }
  };
  const auto all = [](std::size_t, std::size_t, std::size_t) { return true; };
  const auto cx = with_midpoints(m.core_x_m), cy = with_midpoints(m.core_y_m), cz = with_midpoints(m.core_z_m);
  const std::size_t nx = m.core_x_m.size() - 1, ny = m.core_y_m.size() - 1, nz = m.core_z_m.size() - 1;
  const auto identity = [](double x, double y, double z) { return P3{x, y, z}; };
  m.top_element.assign(nx * ny, 0);
  m.top_z_m.assign(nx * ny, 0.0);
  add_block(0, cx, cy, cz, identity, false, all);
  for (std::size_t iy = 0; iy < ny; ++iy)
    for (std::size_t ix = 0; ix < nx; ++ix) m.top_element[ix + nx * iy] = std::uint32_t(ix + nx * (iy + ny * (nz - 1)));
  std::vector<double> t;
  for (std::size_t k = 0; k <= m.n_radial; ++k) t.push_back(double(k) / double(m.n_radial));
  const auto ct = with_midpoints(t);
  // The point at parameter t from p on the core's surface to its image s on the sphere: p + t (s - p). Without
  // layers s is the radial projection R p / |p|. With layers, s keeps p's horizontal direction and takes the
  // height z g(z): g = 1 down to the deepest interface d inside the core (so the rays there are horizontal and
  // every interface stays an element face in the side blocks), then blends linearly in z to the radial
  // projection's R / |p| at the core's bottom, where the bottom block's radial rays take over.
  const double d = zb.empty() ? 0.0 : -*std::min_element(zb.begin(), zb.end());
  const auto ray = [R, cd, d](const P3& p, double tt) {
    const double r = std::hypot(p[0], p[1], p[2]);
    P3 sp{R * p[0] / r, R * p[1] / r, R * p[2] / r};
    if (d > 0 && p[2] > -cd * (1 - 1e-12)) {
      const double w = p[2] >= -d ? 0.0 : (-d - p[2]) / (cd - d);
      const double z = p[2] * ((1 - w) + w * R / r);
      const double rh = std::hypot(p[0], p[1]), sh = std::sqrt(R * R - z * z);
      sp = {sh * p[0] / rh, sh * p[1] / rh, z};
    }
    return P3{p[0] + tt * (sp[0] - p[0]), p[1] + tt * (sp[1] - p[1]), p[2] + tt * (sp[2] - p[2])};
  };
  add_block(1, cy, cz, ct, [&](double y, double z, double tt) { return ray({b, y, z}, tt); }, true, all);
  add_block(2, cx, cz, ct, [&](double x, double z, double tt) { return ray({x, a, z}, tt); }, true, all);
  add_block(3, cx, cy, ct, [&](double x, double y, double tt) { return ray({x, y, -cd}, tt); }, true, all);
  if (!s.quarter) {
    add_block(4, cy, cz, ct, [&](double y, double z, double tt) { return ray({-b, y, z}, tt); }, true, all);
    add_block(5, cx, cz, ct, [&](double x, double z, double tt) { return ray({x, -a, z}, tt); }, true, all);
  }
  if (m.has_road()) {
    // The road's bricks over the core's top cells inside the strip, sharing the soil's nodes at z = 0.
    const auto on_road = [&](std::size_t ix, std::size_t iy) {
      const double xc = 0.5 * (m.core_x_m[ix] + m.core_x_m[ix + 1]), yc = 0.5 * (m.core_y_m[iy] + m.core_y_m[iy + 1]);
      return std::abs(xc) < 0.5 * s.road_length_m && yc > m.road_y_min_m() && yc < m.road_y_max_m();
    };
    const auto rz = with_midpoints(s.road_z_m);
    const std::size_t nr = s.road_z_m.size() - 1;
    add_block(6, cx, cy, rz, identity, false, [&](std::size_t ix, std::size_t iy, std::size_t) { return on_road(ix, iy); });
    // Elements were added for every kept (ix, iy) in order, nr of them per cell through the thickness (k outer).
    std::size_t e = m.elements.size() - 1;
    for (std::size_t k = nr; k-- > 0;)
      for (std::size_t iy = ny; iy-- > 0;)
        for (std::size_t ix = nx; ix-- > 0;) {
          if (!on_road(ix, iy)) continue;
          if (k + 1 == nr) m.top_element[ix + nx * iy] = std::uint32_t(e), m.top_z_m[ix + nx * iy] = s.road_z_m.back();
          --e;
        }
  }
  m.nodes = index.points();
  return m;
}

HexHemisphereSpec hex_spec_from(const GroundMeshSpec& g, double radius_m, double size_m, double road_min_element_m) {
  HexHemisphereSpec s;
  s.radius_m = radius_m > 0 ? radius_m : 2 * g.receiver_max_distance_m;
  s.size_m = size_m;
  s.quarter = false;
  for (double d : g.layer_depths_m) s.z_breaks_m.push_back(-d);
  double a = s.radius_m / 2.5;
  if (g.road) {
    s.road_width_m = g.road_width_m, s.road_axis_y_m = g.road_axis_y_m, s.road_length_m = g.road_length_m;
    a = std::max(a, std::abs(g.road_axis_y_m) + 0.5 * g.road_width_m + size_m);
    // Element edges through the road from its top down, each element at least road_min_element_m thick.
    std::vector<double> depths{0};
    double acc = 0;
    for (std::size_t i = 0; i < g.road_layer_thickness_m.size(); ++i) {
      acc += g.road_layer_thickness_m[i];
      if (acc - depths.back() >= road_min_element_m - 1e-12 || i + 1 == g.road_layer_thickness_m.size()) depths.push_back(acc);
    }
    for (auto it = depths.rbegin(); it != depths.rend(); ++it) s.road_z_m.push_back(acc - *it);
    s.y_breaks_m = {0.0};  // the truck's axis
  }
  s.core_m = a;
  // The core's ends along x at the road's ends when those are within half an element of a: no sliver elements.
  const double half_road = g.road ? 0.5 * g.road_length_m : 0.0;
  s.core_x_m = half_road > a - 0.5 * size_m ? half_road : a;
  return s;
}

}  // namespace roadvib::mesh
