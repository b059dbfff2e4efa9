// model_names_text, model_list (truck_over_bump --list-models) and one_line.
#include "model_list.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <vector>

#include "registry.hpp"
#include "roadvib/vehicle/wheel_layout.hpp"

namespace roadvib::stages {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

// The tyres' wheel-centre points, and whether the model is planar (wheel_layout's rule: every tyre at y = 0
// in the design configuration, where prepare_vehicle places the wheels).
std::string wheels(const vehicle::MultibodyModel& m) {
  std::vector<std::string> centres;
  for (const auto& fe : m.force_elements())
    if (fe.type == "tyre") centres.emplace_back(m.points()[fe.point_a].name);
  if (centres.empty()) return "tyres: 0 (no wheel: truck_over_bump cannot run it)";
  const bool planar = vehicle::wheel_layout(m, std::nullopt).planar;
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
