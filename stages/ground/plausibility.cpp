// The ground stage's plausibility warnings (see the header).
#include "plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace roadvib::stages {

namespace {

/// "wheel 3" of a per-wheel file, "axle 2 (wheel 3)" of a per-axle one.
std::string wheel_name(const sem::WheelForces& f, std::size_t j) {
  if (f.per_wheel) return fmt::format("wheel {}", j + 1);
  return fmt::format("axle {} (its wheel {})", f.wheels[j].axle, j + 1);
}

}  // namespace

std::vector<std::string> force_warnings(const sem::WheelForces& f, double t0, double t1,
                                        const std::vector<ground::Layer>& soil) {
  std::vector<std::string> w;
  double fastest = 0, t_fastest = 0;
  std::size_t j_fastest = 0;
  for (std::size_t j = 0; j < f.n_wheels(); ++j) {
    const auto& h = f.wheels[j];
    double ratio = 0, largest = 0, lowest = std::numeric_limits<double>::infinity();
    double t_ratio = 0, t_largest = 0, t_lowest = 0, static_at = 0;
    for (std::size_t i = 0; i < f.t_s.size(); ++i) {
      if (f.t_s[i] < t0 - 1e-9 || f.t_s[i] > t1 + 1e-9) continue;
      const double st = std::abs(h.F_static_N[i]), dyn = std::abs(h.F_dynamic_N[i]);
      if (st > 0 && dyn / st > ratio) ratio = dyn / st, t_ratio = f.t_s[i], static_at = st;
      const double big = std::max({std::abs(h.F_N[i]), dyn, st});
      if (big > largest) largest = big, t_largest = f.t_s[i];
      if (h.F_N[i] < lowest) lowest = h.F_N[i], t_lowest = f.t_s[i];
      if (i + 1 < f.t_s.size() && f.t_s[i + 1] <= t1 + 1e-9) {
        const double v = std::abs(h.x_m[i + 1] - h.x_m[i]) / (f.t_s[i + 1] - f.t_s[i]);
        if (v > fastest) fastest = v, t_fastest = f.t_s[i], j_fastest = j;
      }
    }
    if (largest > kAbsurdWheelForce_N)
      w.push_back(fmt::format("{}: a force of {:.3g} N at t = {:.4g} s in {}, beyond any road vehicle's wheel ({:.0e} N): "
                              "the file is not a tyre's contact force (check its units)",
                              wheel_name(f, j), largest, t_largest, f.source, kAbsurdWheelForce_N));
    else if (ratio > kGroundForceFactor)
      w.push_back(fmt::format("{}: the dynamic force reaches {:.3g} N at t = {:.4g} s, {:.3g} times its static load of "
                              "{:.3g} N: far beyond a tyre's (the vehicle step warns beyond 1.5 times); check the file",
                              wheel_name(f, j), ratio * static_at, t_ratio, ratio, static_at));
    if (lowest < 0)
      w.push_back(fmt::format("{}: the contact force is negative ({:.3g} N at t = {:.4g} s): a tyre cannot pull the road; "
                              "the file is not a tyre's contact force or was edited",
                              wheel_name(f, j), lowest, t_lowest));
  }
  const double kmh = 3.6 * fastest;
  const double cs_min = ground::slowest_shear_speed(soil);
  if (fastest > cs_min)
    w.push_back(fmt::format("{} moves at {:.4g} km/h at t = {:.4g} s, faster than the soil's slowest shear wave "
                            "({:.4g} km/h): the ground answers with a Mach cone, far from any road vehicle and from "
                            "the validation case",
                            wheel_name(f, j_fastest), kmh, t_fastest, 3.6 * cs_min));
  else if (kmh > kRoadTrafficSpeed_kmh)
    w.push_back(fmt::format("{} moves at {:.4g} km/h at t = {:.4g} s, beyond road traffic (above {:.0f} km/h) and the "
                            "vehicle step's tyre models", wheel_name(f, j_fastest), kmh, t_fastest, kRoadTrafficSpeed_kmh));
  return w;
}

std::vector<std::string> receiver_warnings(const ReceiverLayout& b, const std::vector<std::pair<double, double>>& wheel_y_m,
                                           double duration_s, const std::vector<ground::Layer>& soil) {
  std::vector<std::string> w;
  double cp_max = 0;
  for (const auto& l : soil) cp_max = std::max(cp_max, l.material.cp_m_s());
  for (const auto& [name, p] : b.receivers) {
    const auto [x, y] = p;
    // The nearest side of the absorbing boundary and the option that moves it out.
    const std::pair<double, const std::string*> sides[4] = {
        {x - b.x_min_m, &b.x_option}, {b.x_max_m - x, &b.x_option}, {y - b.y_min_m, &b.y_option}, {b.y_max_m - y, &b.y_option}};
    const auto nearest = *std::min_element(std::begin(sides), std::end(sides), [](const auto& a, const auto& c) { return a.first < c.first; });
    if (nearest.first < 0)
      w.push_back(fmt::format("receiver {} lies inside the absorbing boundary ({:.3g} m into it): its record is damped "
                              "away; give a larger {}",
                              name, -nearest.first, *nearest.second));
    else if (nearest.first < 0.5 * b.wavelength_m)
      w.push_back(fmt::format("receiver {} lies {:.3g} m from the box's absorbing boundary, less than half a shear "
                              "wavelength at f_max ({:.3g} m): the boundary's reflection reaches it within a period of "
                              "the direct waves; give a larger {}",
                              name, nearest.first, 0.5 * b.wavelength_m, *nearest.second));
    // The fastest wave from the nearest wheel track must arrive within the run.
    double lateral = std::numeric_limits<double>::infinity();
    for (const auto& [lo, hi] : wheel_y_m) lateral = std::min(lateral, y < lo ? lo - y : y > hi ? y - hi : 0.0);
    if (cp_max > 0 && std::isfinite(lateral) && lateral / cp_max > duration_s)
      w.push_back(fmt::format("receiver {} lies {:.4g} m from the nearest wheel track: the ground's fastest wave "
                              "({:.4g} m/s) needs {:.3g} s, longer than the run's {:.3g} s, so it records nothing of "
                              "the loads",
                              name, lateral, cp_max, lateral / cp_max, duration_s));
  }
  return w;
}

}  // namespace roadvib::stages
