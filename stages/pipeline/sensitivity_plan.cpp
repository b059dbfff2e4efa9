// Scenario planning and the PPV comparisons of sensitivity.
#include "sensitivity_plan.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"

namespace roadvib::pipeline {

using nlohmann::json;

namespace {

const std::vector<std::string> kShapeKeys = {"height_m", "length_m", "ramp_up_m", "flat_m", "ramp_down_m", "profile_csv"};

std::string slug(const std::string& type) {
  std::string s;
  for (char c : type)
    if (c != '-') s += c;
  return s;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

}  // namespace

std::vector<Scenario> default_scenarios() {
  auto sc = [](std::string name, std::string type, double speed, std::optional<double> h = {}) {
    Scenario s;
    s.name = std::move(name), s.speed_km_h = speed, s.obstacle["type"] = std::move(type);
    if (h) s.obstacle["height_m"] = *h, s.obstacle["length_m"] = 1.7;
    return s;
  };
  return {sc("trapezoid_30kmh", "trapezoid", 30), sc("halfsine_h54mm_30kmh", "half-sine", 30, 0.054),
          sc("halfsine_h120mm_30kmh", "half-sine", 30, 0.120), sc("trapezoid_60kmh", "trapezoid", 60)};
}

std::vector<double> default_sweep_km_h(bool full) {
  return full ? std::vector<double>{20, 30, 40, 50, 60, 70} : std::vector<double>{20, 45, 70};
}

std::vector<PlannedScenario> plan_scenarios(const RunCase& base, const std::vector<Scenario>& scenarios,
                                            const std::vector<double>& sweep_km_h) {
  const std::string base_type = base.text("obstacle.type");
  std::vector<PlannedScenario> plan;
  auto add = [&](const Scenario& s) {
    for (const auto& p : plan)
      if (p.name == s.name) throw InputError("sensitivity.scenarios", "two scenarios named '" + s.name + "'");
    PlannedScenario p;
    p.name = s.name;
    p.rc = base;
    const std::string type = s.obstacle.count("type") ? std::get<std::string>(s.obstacle.at("type")) : base_type;
    if (type != base_type)  // another shape: none of the base obstacle's dimensions carry over
      for (const auto& k : kShapeKeys) p.rc.values.erase("obstacle." + k);
    for (const auto& [k, v] : s.obstacle) p.rc.set("obstacle." + k, v, s.origin), p.changed.insert("obstacle." + k);
    if (s.speed_km_h) p.rc.set("speed_km_h", *s.speed_km_h, s.origin), p.changed.insert("speed_km_h");
    p.obstacle_type = type;
    p.speed_km_h = std::stod(p.rc.text("speed_km_h"));
    p.base_obstacle = type == base_type && std::all_of(s.obstacle.begin(), s.obstacle.end(), [](const auto& kv) {
                        return kv.first == "type";
                      });
    plan.push_back(std::move(p));
  };
  for (const auto& s : scenarios) add(s);
  for (double v : sweep_km_h) {
    Scenario s;
    s.name = fmt::format("{}_{:g}kmh", slug(base_type), v);
    s.speed_km_h = v;
    s.origin = "sensitivity.sweep_speeds_km_h";
    if (std::none_of(plan.begin(), plan.end(), [&](const PlannedScenario& p) { return p.name == s.name; })) add(s);
  }
  return plan;
}

json compare_scenarios(const std::vector<PlannedScenario>& plan, const std::vector<PipelineResult>& res,
                       std::vector<std::string>& warnings) {
  json out;
  auto base_at = [&](double v) -> int {
    for (std::size_t i = 0; i < plan.size(); ++i)
      if (plan[i].base_obstacle && std::abs(plan[i].speed_km_h - v) < 1e-9) return int(i);
    return -1;
  };
  // Fig. 7(b): the speed doubled.
  const int i30 = base_at(30), i60 = base_at(60);
  if (i30 >= 0 && i60 >= 0) {
    json r;
    r["numerator"] = plan[i60].name, r["denominator"] = plan[i30].name;
    std::vector<double> rz, rv;
    for (std::size_t k = 0; k < res[i30].distance_m.size(); ++k) {
      rz.push_back(res[i60].ppv_z_mm_s[k] / res[i30].ppv_z_mm_s[k]);
      rv.push_back(res[i60].ppv_vector_mm_s[k] / res[i30].ppv_vector_mm_s[k]);
    }
    json jz = json::array(), jv = json::array();
    for (std::size_t k = 0; k < rz.size(); ++k) jz.push_back(finite_or_null(rz[k])), jv.push_back(finite_or_null(rv[k]));
    r["receivers_m"] = res[i30].distance_m;
    r["ratio_ppv_z"] = jz, r["median_ratio_ppv_z"] = finite_or_null(median(rz));
    r["ratio_ppv_vector"] = jv, r["median_ratio_ppv_vector"] = finite_or_null(median(rv));
    r["paper"] = "about 2 (Fig. 7b: twice as high when the speed is doubled)";
    out["speed_ratio_60_30"] = r;
  } else {
    out["speed_ratio_60_30"] = nullptr;
    warnings.push_back("no scenarios with the base obstacle at both 30 and 60 km/h: no PPV(60)/PPV(30) ratio");
  }
  // Fig. 7(a): each other obstacle against the base obstacle at the same speed.
  json shapes = json::array();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (plan[i].base_obstacle) continue;
    const int b = base_at(plan[i].speed_km_h);
    if (b < 0) {
      warnings.push_back(fmt::format("{}: no base-obstacle scenario at {:g} km/h to compare with", plan[i].name,
                                     plan[i].speed_km_h));
      continue;
    }
    json c;
    c["scenario"] = plan[i].name, c["reference"] = plan[b].name;
    bool all_below = true;
    std::vector<double> not_below, ratio;
    int beyond = 0;
    for (std::size_t k = 0; k < res[i].distance_m.size(); ++k) {
      ratio.push_back(res[i].ppv_z_mm_s[k] / res[b].ppv_z_mm_s[k]);
      if (!(res[i].distance_m[k] > 2.0)) continue;
      ++beyond;
      if (!(res[i].ppv_z_mm_s[k] < res[b].ppv_z_mm_s[k])) all_below = false, not_below.push_back(res[i].distance_m[k]);
    }
    json jr = json::array();
    for (double x : ratio) jr.push_back(finite_or_null(x));
    c["ratio_ppv_z"] = jr;
    c["median_ratio_ppv_z"] = finite_or_null(median(ratio));
    c["below_reference_at_every_receiver_beyond_2m"] = beyond > 0 ? json(all_below) : json(nullptr);
    c["receivers_not_below_m"] = not_below;
    c["paper"] = "half-sine below trapezoid (Fig. 7a)";
    shapes.push_back(c);
  }
  out["shape_comparison"] = shapes;
  // The sweep of the base obstacle: median PPV_z over the receivers against speed, PPV ~ v^n by least squares in logs.
  std::vector<std::pair<double, int>> sweep;
  for (std::size_t i = 0; i < plan.size(); ++i)
    if (plan[i].base_obstacle) sweep.push_back({plan[i].speed_km_h, int(i)});
  std::sort(sweep.begin(), sweep.end());
  json sw;
  std::vector<double> speeds, med, mx;
  std::vector<std::string> names;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto& [v, i] : sweep) {
    speeds.push_back(v), names.push_back(plan[i].name);
    const double m = median(res[i].ppv_z_mm_s);
    med.push_back(m);
    mx.push_back(*std::max_element(res[i].ppv_z_mm_s.begin(), res[i].ppv_z_mm_s.end()));
    if (m > 0 && std::isfinite(m)) {
      const double x = std::log(v), y = std::log(m);
      sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
    }
  }
  sw["scenarios"] = names, sw["speeds_km_h"] = speeds, sw["median_ppv_z_mm_s"] = med, sw["max_ppv_z_mm_s"] = mx;
  sw["exponent_n_of_ppv_z_median"] =
      n >= 2 && n * sxx - sx * sx > 0 ? json((n * sxy - sx * sy) / (n * sxx - sx * sx)) : json(nullptr);
  out["speed_sweep"] = sw;
  return out;
}

}  // namespace roadvib::pipeline
