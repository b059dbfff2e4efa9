// model_names_text, model_list (truck_over_bump --list-models) and one_line.
#include "model_list.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <vector>

#include "registry.hpp"

namespace roadvib::stages {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

// The tyres' wheel-centre points and whether they all lie at y = 0 in the design configuration (free
// coordinates 0, imposed coordinates on their schedule at t = 0: where prepare_vehicle places the axles).
std::string wheels(const vehicle::MultibodyModel& m) {
  const int nf = m.n_free(), na = m.n_all();
  std::vector<double> q(na, 0.0), qd(na, 0.0), qdd(na, 0.0), jac(3 * na), dv(3 * std::max(1, nf));
  m.imposed(0.0, q.data() + nf, qd.data() + nf, qdd.data() + nf);
  std::vector<std::string> centres;
  bool planar = true;
  for (const auto& fe : m.force_elements()) {
    if (fe.type != "tyre") continue;
    centres.emplace_back(m.points()[fe.point_a].name);
    vehicle::PointKinematics k;
    k.jac = jac.data();
    k.dvel_dq = dv.data();
    m.point(fe.point_a, 0.0, q.data(), qd.data(), k);
    planar = planar && std::abs(k.pos[1]) <= 1e-9;
  }
  if (centres.empty()) return "tyres: 0 (no wheel: truck_over_bump cannot run it)";
  return fmt::format("tyres: {} at {}{}", centres.size(), join(centres),
                     planar ? " (planar: each tyre stands for two wheels)" : "");
}

}  // namespace

std::string model_names_text() {
  std::string s;
  for (const auto& n : models::model_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string one_line(const std::string& text, std::size_t width) {
  std::string s = text.substr(0, text.find('\n'));
  if (s.size() <= width) return s;
  std::size_t cut = s.rfind(' ', width - 3);
  if (cut == std::string::npos || cut == 0) cut = width - 3;
  s.resize(cut);
  while (!s.empty() && (s.back() == ' ' || s.back() == ',' || s.back() == ';' || s.back() == ':')) s.pop_back();
  return s + "...";
}

std::string model_list() {
  const auto names = models::model_names();
  std::size_t w = 0;
  for (const auto& n : names) w = std::max(w, n.size());
  std::string out;
  for (const auto& n : names) {
    const auto m = models::make_model(n);
    std::vector<std::string> free, imposed;
    for (const auto& c : m->coordinates()) (c.imposed ? imposed : free).emplace_back(c.name);
    out += fmt::format("{:<{}}  {} | free: {} | imposed: {} | {}\n", n, w, one_line(std::string(m->description())),
                       join(free), join(imposed), wheels(*m));
  }
  return out;
}

}  // namespace roadvib::stages
