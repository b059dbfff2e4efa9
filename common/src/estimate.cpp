// The estimate line, the memory check against the memory available and the estimate's JSON (estimate.hpp).
#include "roadvib/common/estimate.hpp"

#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/common/resources.hpp"

namespace roadvib {

namespace {

double sum(const std::vector<std::pair<std::string, double>>& parts) {
  double s = 0;
  for (const auto& p : parts) s += p.second;
  return s;
}

double part(const std::vector<std::pair<std::string, double>>& parts, const std::string& name) {
  for (const auto& p : parts)
    if (p.first == name) return p.second;
  return 0;
}

/// A figure with the digits that matter: 0.004, 0.12, 3.4, 42, 1234, 2.3e+09.
std::string figure(double v) {
  if (v != 0 && std::abs(v) < 0.01) return fmt::format("{:.1g}", v);
  if (std::abs(v) < 10) return fmt::format("{:.2g}", v);
  if (std::abs(v) < 1e7) return fmt::format("{:.0f}", v);
  return fmt::format("{:.2g}", v);
}

std::string listed(const std::vector<std::pair<std::string, double>>& parts, const char* unit) {
  std::string s;
  for (const auto& [name, v] : parts) s += (s.empty() ? "" : ", ") + name + " " + figure(v);
  return s + " " + unit;
}

std::string memory_parts(const Estimate& e) { return listed(e.memory_mb, "MB"); }

}  // namespace

double Estimate::total_mb() const { return sum(memory_mb); }
double Estimate::total_s() const { return sum(time_s); }
double Estimate::memory_part_mb(const std::string& name) const { return part(memory_mb, name); }
double Estimate::time_part_s(const std::string& name) const { return part(time_s, name); }

Estimate& Estimate::add_memory(std::string name, double mb) {
  memory_mb.emplace_back(std::move(name), mb);
  return *this;
}

Estimate& Estimate::set_memory(const std::string& name, double mb) {
  for (auto& p : memory_mb)
    if (p.first == name) {
      p.second = mb;
      return *this;
    }
  return add_memory(name, mb);
}

Estimate& Estimate::add_time(std::string name, double s) {
  time_s.emplace_back(std::move(name), s);
  return *this;
}

std::string format_estimate(const Estimate& e) {
  std::string detail;
  if (!e.memory_mb.empty()) detail += "memory: " + memory_parts(e);
  if (!e.time_s.empty()) detail += (detail.empty() ? "" : "; ") + std::string("time: ") + listed(e.time_s, "s");
  if (!e.basis.empty()) detail += (detail.empty() ? "" : "; ") + e.basis;
  return fmt::format("estimate: {} MB, {} s ({})", figure(e.total_mb()), figure(e.total_s()), detail);
}

void require_memory(const Estimate& e, const std::string& option, const std::string& reduce) {
  const double avail = available_memory_mb();
  if (avail > 0 && e.total_mb() > kUsableMemoryFraction * avail)
    throw InputError(option, fmt::format("the run would need about {} MB ({}), more than the {:.0f} MB this machine "
                                         "has available: {}",
                                         figure(e.total_mb()), memory_parts(e), avail, reduce));
}

nlohmann::json estimate_json(const Estimate& e) {
  nlohmann::json j;
  j["memory_mb"] = e.total_mb();
  j["seconds"] = e.total_s();
  j["memory_parts_mb"] = nlohmann::json::object();
  for (const auto& [name, v] : e.memory_mb) j["memory_parts_mb"][name] = v;
  j["time_parts_s"] = nlohmann::json::object();
  for (const auto& [name, v] : e.time_s) j["time_parts_s"][name] = v;
  j["basis"] = e.basis;
  return j;
}

}  // namespace roadvib
