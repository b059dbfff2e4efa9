// Shared helpers of the moving-load tests: small one-layer spectral-element boxes, in-memory axle and wheel
// histories, and the surface coordinates of the nodal forces (to take their polynomial moments).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "roadvib/sem/contact_forces.hpp"
#include "roadvib/sem/elastic_box.hpp"

namespace roadvib::test {

/// A one-region box with the given element edges (z up to 0), all faces absorbing.
inline sem::ElasticBox make_box(int order, std::vector<double> x_m, std::vector<double> y_m,
                                std::vector<double> z_m = {-1.0, 0.0}) {
  sem::BoxGrid g;
  g.order = order;
  g.x_m = std::move(x_m);
  g.y_m = std::move(y_m);
  g.z_m = std::move(z_m);
  return sem::ElasticBox(g, {fem::Material::from_speeds("soil", 150, 300, 1900, 0, "soil")},
                         std::vector<std::uint16_t>(g.n_elements(), 0));
}

/// One axle per entry of x (positions per sample), F_static constant, F_dynamic given per sample.
inline sem::AxleForces make_forces(std::vector<double> t_s, const std::vector<std::vector<double>>& x_m,
                                   const std::vector<double>& F_static_N,
                                   const std::vector<std::vector<double>>& F_dynamic_N) {
  sem::AxleForces f;
  f.source = "test_forces.csv";
  f.t_s = std::move(t_s);
  for (std::size_t i = 0; i < x_m.size(); ++i) {
    sem::AxleForceHistory a;
    a.x_m = x_m[i];
    a.F_dynamic_N = F_dynamic_N[i];
    for (double d : a.F_dynamic_N) a.F_static_N.push_back(F_static_N[i]), a.F_N.push_back(F_static_N[i] + d);
    f.axles.push_back(std::move(a));
  }
  return f;
}

/// One wheel per entry of x (positions per sample) with its y per sample, F_static constant, F_dynamic
/// given per sample; per_wheel (the file's own wheels).
inline sem::WheelForces make_wheel_forces(std::vector<double> t_s, const std::vector<std::vector<double>>& x_m,
                                          const std::vector<std::vector<double>>& y_m,
                                          const std::vector<double>& F_static_N,
                                          const std::vector<std::vector<double>>& F_dynamic_N) {
  sem::WheelForces f;
  f.source = "test_wheel_forces.csv";
  f.t_s = std::move(t_s);
  f.per_wheel = true;
  for (std::size_t j = 0; j < x_m.size(); ++j) {
    sem::WheelForceHistory w;
    w.x_m = x_m[j];
    w.y_m = y_m[j];
    w.F_dynamic_N = F_dynamic_N[j];
    for (double d : w.F_dynamic_N) w.F_static_N.push_back(F_static_N[j]), w.F_N.push_back(F_static_N[j] + d);
    f.wheels.push_back(std::move(w));
  }
  return f;
}

/// A nodal force located on the surface: (x, y, f_z), checked to be a z component of a top node.
struct SurfaceForce {
  double x_m, y_m, fz_N;
  bool on_top_z;
};

inline std::vector<SurfaceForce> locate(const sem::ElasticBox& box, const std::vector<std::pair<std::size_t, double>>& f) {
  const auto& g = box.grid();
  const auto xn = sem::node_coordinates(g.x_m, box.gll()), yn = sem::node_coordinates(g.y_m, box.gll());
  std::vector<SurfaceForce> out;
  for (const auto& [dof, v] : f) {
    const std::size_t node = dof / 3, ix = node % g.nxn(), iy = (node / g.nxn()) % g.nyn(),
                      iz = node / (g.nxn() * g.nyn());
    out.push_back({xn[ix], yn[iy], v, dof % 3 == 2 && iz == g.nzn() - 1});
  }
  return out;
}

}  // namespace roadvib::test
