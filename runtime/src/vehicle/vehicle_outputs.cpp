// Output files of the vehicle step. Column names carry SI units; the JSON summary repeats the key
// figures with the data status (the validation case's representative defaults flagged as such).
#include "roadvib/vehicle/vehicle_outputs.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "roadvib/common/plot.hpp"
#include "roadvib/common/resources.hpp"

namespace roadvib::vehicle {

static std::string csv_field(std::string_view s) {
  std::string o(s);
  if (o.find_first_of(",\"") == std::string::npos) return o;
  std::string q = "\"";
  for (char c : o) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// A long road description on title lines of at most about 90 characters, broken between words.
static std::string wrapped(const std::string& s) {
  std::string out, line;
  std::size_t p = 0;
  while (p < s.size()) {
    std::size_t q = s.find(' ', p);
    if (q == std::string::npos) q = s.size();
    const std::string word = s.substr(p, q - p);
    if (!line.empty() && line.size() + 1 + word.size() > 90) out += line + "\n", line.clear();
    line += (line.empty() ? "" : " ") + word;
    p = q + 1;
  }
  return out + line;
}

void write_vehicle_outputs(OutputDir& out, const VehicleReport& r) {
  write_csv(out.file("contact_forces.csv"), r.result.contact);
  write_csv(out.file("body_motion.csv"), r.result.motion);
  {
    std::ofstream f(out.file("parameters.csv"));
    f << "name,value,unit,status,description\n";
    auto info = r.model.parameter_info();
    auto val = r.model.parameters();
    for (std::size_t i = 0; i < info.size(); ++i) {
      bool overridden = r.vcase.parameters.count(std::string(info[i].name)) > 0;
      f << info[i].name << ',' << fmt::format("{:.10g}", val[i]) << ',' << csv_field(info[i].unit) << ','
        << (overridden ? std::string("user") : std::string(info[i].status)) << ',' << csv_field(info[i].description) << '\n';
    }
  }
  {
    std::ofstream f(out.file("modes.csv"));
    f << "mode,f_undamped_Hz,f_damped_Hz,damping_ratio,dominant_coordinate\n";
    int k = 1;
    for (const auto& m : r.lin.modes)
      f << k++ << ',' << fmt::format("{:.8g},{:.8g},{:.8g}", m.f_undamped_hz, m.f_damped_hz, m.damping_ratio) << ','
        << m.dominant << '\n';
  }
  nlohmann::ordered_json j;
  j["program"] = "roadvib truck_over_bump";
  j["version"] = ROADVIB_VERSION;
  j["model"] = std::string(r.model.name());
  j["generator"] = std::string(r.model.generator_banner());
  j["tyre_model"] = r.vcase.tyre;
  j["road_profile"] = r.prepared.road.describe();
  j["speed_kmh"] = r.vcase.speed_kmh;
  j["duration_s"] = r.prepared.run.duration_s;
  j["dt_s"] = r.prepared.run.integrator.dt_s;
  j["output_dt_s"] = r.prepared.run.output_dt_s;
  j["rho_inf"] = r.prepared.run.integrator.rho_inf;
  j["static_load_N"] = r.result.static_load_N;
  j["peak_dynamic_force_N"] = r.result.peak_dynamic_N;
  const WheelLayout& L = r.result.wheels;
  j["planar_model"] = L.planar;
  if (L.planar) j["track_width_m"] = L.track_width_m;
  auto wheels = nlohmann::ordered_json::array();
  for (std::size_t w = 0; w < L.wheels.size(); ++w)
    wheels.push_back({{"wheel", w + 1},
                      {"axle", L.wheels[w].axle + 1},
                      {"y_m", L.wheels[w].y_m},
                      {"static_load_N", r.result.static_wheel_N[w]},
                      {"peak_dynamic_force_N", r.result.peak_dynamic_wheel_N[w]}});
  j["wheels"] = wheels;
  auto lo = nlohmann::ordered_json::array();
  for (const auto& l : r.result.lift_offs)
    lo.push_back({{"axle", l.axle}, {"wheels", l.wheels}, {"t_begin_s", l.t_begin_s}, {"t_end_s", l.t_end_s}});
  j["lift_off"] = lo;
  auto modes = nlohmann::ordered_json::array();
  for (const auto& m : r.lin.modes)
    modes.push_back({{"f_undamped_hz", m.f_undamped_hz}, {"f_damped_hz", m.f_damped_hz}, {"damping_ratio", m.damping_ratio},
                     {"dominant", m.dominant}});
  j["modes"] = modes;
  j["representative_data"] = !r.prepared.representative.empty();
  j["representative_parameters"] = r.prepared.representative;
  j["warnings"] = vehicle_warnings(r);
  j["steps"] = r.result.steps;
  j["newton_iterations"] = r.result.newton_iterations;
  j["jacobian_evaluations"] = r.result.jacobians;
  j["seconds"] = r.result.wall_s;

  // Plot: total and dynamic force per axle (3D models: per wheel), and the road under each.
  const auto& c = r.result.contact;
  const auto& t = c.data[0];
  const bool per_wheel = !L.planar;
  const int n = per_wheel ? static_cast<int>(L.wheels.size()) : L.n_axles;
  const char* unit = per_wheel ? "wheel" : "axle";
  PlotPanel total{fmt::format("Contact force per {} (static + dynamic)", unit), "time (s)", "force (kN)", {}};
  PlotPanel dyn{"Dynamic part of the contact force", "time (s)", "dynamic force (kN)", {}};
  PlotPanel road{fmt::format("Road height under each {}", unit), "time (s)", "road height (mm)", {}};
  for (int i = 1; i <= n; ++i) {
    const auto& F = c.data[c.column(fmt::format("F_{}{}_N", unit, i))];
    const auto& Fd = c.data[c.column(fmt::format("F_dynamic_{}{}_N", unit, i))];
    const auto& x = c.data[c.column(fmt::format("x_{}{}_m", unit, i))];
    int tyre = per_wheel ? L.wheels[i - 1].tyre : 0;
    if (!per_wheel)
      while (L.tyre_axle[tyre] != i - 1) ++tyre;
    const road::Profile& under = *r.prepared.tyre_profiles[tyre];
    const std::string label = per_wheel ? fmt::format("wheel {} (y {:+.2f} m)", i, L.wheels[i - 1].y_m)
                                        : fmt::format("axle {}", i);
    PlotSeries a{label, t, {}}, b = a, h = a;
    for (std::size_t k = 0; k < t.size(); ++k) {
      a.y.push_back(F[k] / 1e3);
      b.y.push_back(Fd[k] / 1e3);
      h.y.push_back(1e3 * under.height_m(x[k]));
    }
    total.series.push_back(std::move(a));
    dyn.series.push_back(std::move(b));
    road.series.push_back(std::move(h));
  }
  plot_png(out.file("contact_forces.png"),
           fmt::format("{} at {:g} km/h, {} tyre\n{}", r.model.name(), r.vcase.speed_kmh, r.vcase.tyre,
                       wrapped(r.prepared.road.describe())),
           {total, dyn, road});
  // Last, so that the peak memory is the whole run's (the plot's series included), beside the estimate.
  j["peak_memory_mb"] = peak_rss_mb();
  if (r.estimate) j["estimate"] = estimate_json(*r.estimate);
  std::ofstream(out.file("vehicle_summary.json")) << j.dump(2) << '\n';
}

std::string vehicle_summary_text(const VehicleReport& r) {
  std::string s = fmt::format("model {} ({}), tyre {}, {:g} km/h\nroad: {}\n", r.model.name(), r.model.description(),
                              r.vcase.tyre, r.vcase.speed_kmh, r.prepared.road.describe());
  for (std::size_t i = 0; i < r.result.static_load_N.size(); ++i)
    s += fmt::format("axle {}: static load {:.1f} kN, peak dynamic force {:.2f} kN\n", i + 1,
                     r.result.static_load_N[i] / 1e3, r.result.peak_dynamic_N[i] / 1e3);
  const WheelLayout& L = r.result.wheels;
  if (L.planar)
    s += fmt::format("planar model: each tyre stands for two wheels at y = -+{:g} m (track {:g} m), half its force "
                     "each\n", 0.5 * L.track_width_m, L.track_width_m);
  else
    for (std::size_t w = 0; w < L.wheels.size(); ++w)
      s += fmt::format("wheel {} (axle {}, y = {:+.3f} m): static load {:.1f} kN, peak dynamic force {:.2f} kN\n", w + 1,
                       L.wheels[w].axle + 1, L.wheels[w].y_m, r.result.static_wheel_N[w] / 1e3,
                       r.result.peak_dynamic_wheel_N[w] / 1e3);
  s += "modes (linearised at static equilibrium):\n";
  for (const auto& m : r.lin.modes)
    s += fmt::format("  {:7.3f} Hz undamped, {:7.3f} Hz damped, damping ratio {:.3f}  ({})\n", m.f_undamped_hz,
                     m.f_damped_hz, m.damping_ratio, m.dominant);
  for (const auto& l : r.result.lift_offs) {
    std::string w;
    for (int k : l.wheels) w += fmt::format("{}{}", w.empty() ? "" : ", ", k);
    s += fmt::format("LIFT-OFF axle {} (wheel{} {}) from {:.4f} s to {:.4f} s\n", l.axle, l.wheels.size() > 1 ? "s" : "",
                     w, l.t_begin_s, l.t_end_s);
  }
  s += fmt::format("{} steps of {:g} s, {} Newton iterations, {} Jacobians, {:.3f} s wall\n", r.result.steps,
                   r.prepared.run.integrator.dt_s, r.result.newton_iterations, r.result.jacobians, r.result.wall_s);
  if (!r.prepared.representative.empty()) {
    s += "NOTE: this case uses representative data, not measured data (validation-case.md): ";
    for (std::size_t i = 0; i < r.prepared.representative.size(); ++i)
      s += (i ? ", " : "") + r.prepared.representative[i];
    s += "\n";
  }
  for (const auto& w : vehicle_warnings(r)) s += "warning: " + w + "\n";
  return s;
}

std::vector<std::string> vehicle_warnings(const VehicleReport& r) {
  std::vector<std::string> w = r.prepared.warnings;
  for (const auto& l : r.result.lift_offs) {
    std::string wheels;
    for (int k : l.wheels) wheels += fmt::format("{}{}", wheels.empty() ? "" : ", ", k);
    w.push_back(fmt::format("axle {} (wheel{} {}) leaves the road from {:.4f} s to {:.4f} s: the contact force is zero there "
                            "(a tyre cannot pull the road) and the landing dominates the dynamic force; check the "
                            "obstacle's height and the speed",
                            l.axle, l.wheels.size() > 1 ? "s" : "", wheels, l.t_begin_s, l.t_end_s));
  }
  for (std::size_t k = 0; k < r.result.static_wheel_N.size() && k < r.result.peak_dynamic_wheel_N.size(); ++k) {
    const double st = r.result.static_wheel_N[k], dyn = r.result.peak_dynamic_wheel_N[k];
    if (st > 0 && dyn > kImplausibleDynamicFactor * st)
      w.push_back(fmt::format("wheel {}: the dynamic force reaches {:.1f} kN, {:.1f} times its static load of {:.1f} kN: far "
                              "beyond the tyre and suspension models' range (linear springs and dampers); check the "
                              "obstacle's height and the speed",
                              k + 1, dyn / 1e3, dyn / st, st / 1e3));
  }
  return w;
}

}  // namespace roadvib::vehicle
