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
  if (!(s.radius_m > 0) || !std::isfinite(s.radius_m))
    throw std::invalid_argument("hexahedral hemisphere: the radius must be positive, got " + std::to_string(s.radius_m) + " m");
  if (s.core_m == 0) s.core_m = s.radius_m / 2.5;
  if (!(s.core_m > 0) || !(s.core_m * std::sqrt(3.0) < 0.95 * s.radius_m))
    throw std::invalid_argument("hexahedral hemisphere: the core's half-width a must satisfy 0 < a sqrt(3) < 0.95 R, got a = " +
                                std::to_string(s.core_m) + " m for R = " + std::to_string(s.radius_m) + " m");
  if (!(s.size_m > 0) || s.size_m > s.core_m)
    throw std::invalid_argument("hexahedral hemisphere: the element size must lie in (0, a], got " + std::to_string(s.size_m) + " m");
  if (s.radial_size_m == 0) s.radial_size_m = s.size_m;
  if (!(s.radial_size_m > 0))
    throw std::invalid_argument("hexahedral hemisphere: the radial element size must be positive");
  for (double z : s.z_breaks_m)
    if (!(z < 0) || !std::isfinite(z))
      throw std::invalid_argument("hexahedral hemisphere: layer interfaces must lie below the surface (z < 0), got " +
                                  std::to_string(z) + " m");
  return s;
}

HexHemisphere build_hex_hemisphere(const HexHemisphereSpec& in) {
  HexHemisphere m;
  m.spec = resolved(in);
  const auto& s = m.spec;
  const double a = s.core_m, R = s.radius_m;
  std::vector<double> zb;
  for (double z : s.z_breaks_m)
    if (z > -a) zb.push_back(z);
  m.core_x_m = edges(s.quarter ? 0.0 : -a, a, s.size_m, {});
  m.core_z_m = edges(-a, 0.0, s.size_m, zb);
  m.n_radial = static_cast<std::size_t>(std::max(1.0, std::ceil((R - a) / s.radial_size_m - 1e-9)));
  PointIndex index(1e-9 * R);
  // One structured block: node (i, j, k) of the block's (2 n + 1)^3 lattice at map(u[i], v[j], w[k]).
  const auto add_block = [&](std::uint8_t block, const std::vector<double>& u, const std::vector<double>& v,
                             const std::vector<double>& w, auto&& map, bool radial) {
    const std::size_t nu = (u.size() - 1) / 2, nv = (v.size() - 1) / 2, nw = (w.size() - 1) / 2;
    for (std::size_t ek = 0; ek < nw; ++ek)
      for (std::size_t ej = 0; ej < nv; ++ej)
        for (std::size_t ei = 0; ei < nu; ++ei) {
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
  const auto cx = with_midpoints(m.core_x_m), cz = with_midpoints(m.core_z_m);
  add_block(0, cx, cx, cz, [](double x, double y, double z) { return P3{x, y, z}; }, false);
  std::vector<double> t;
  for (std::size_t k = 0; k <= m.n_radial; ++k) t.push_back(double(k) / double(m.n_radial));
  const auto ct = with_midpoints(t);
  // The point at parameter t from p on the core's surface to its image s on the sphere: p + t (s - p). Without
  // layers s is the radial projection R p / |p|. With layers, s keeps p's horizontal direction and takes the
  // height z g(z): g = 1 down to the deepest interface d inside the core (so the rays there are horizontal and
  // every interface stays an element face in the side blocks), then blends linearly in z to the radial
  // projection's R / |p| at the core's bottom, where the bottom block's radial rays take over.
  const double d = zb.empty() ? 0.0 : -*std::min_element(zb.begin(), zb.end());
  const auto ray = [R, a, d](const P3& p, double tt) {
    const double r = std::hypot(p[0], p[1], p[2]);
    P3 sp{R * p[0] / r, R * p[1] / r, R * p[2] / r};
    if (d > 0 && p[2] > -a * (1 - 1e-12)) {
      const double w = p[2] >= -d ? 0.0 : (-d - p[2]) / (a - d);
      const double z = p[2] * ((1 - w) + w * R / r);
      const double rh = std::hypot(p[0], p[1]), sh = std::sqrt(R * R - z * z);
      sp = {sh * p[0] / rh, sh * p[1] / rh, z};
    }
    return P3{p[0] + tt * (sp[0] - p[0]), p[1] + tt * (sp[1] - p[1]), p[2] + tt * (sp[2] - p[2])};
  };
  add_block(1, cx, cz, ct, [&](double y, double z, double tt) { return ray({a, y, z}, tt); }, true);
  add_block(2, cx, cz, ct, [&](double x, double z, double tt) { return ray({x, a, z}, tt); }, true);
  add_block(3, cx, cx, ct, [&](double x, double y, double tt) { return ray({x, y, -a}, tt); }, true);
  if (!s.quarter) {
    add_block(4, cx, cz, ct, [&](double y, double z, double tt) { return ray({-a, y, z}, tt); }, true);
    add_block(5, cx, cz, ct, [&](double x, double z, double tt) { return ray({x, -a, z}, tt); }, true);
  }
  m.nodes = index.points();
  return m;
}

}  // namespace roadvib::mesh
