// setback_sweep: a speed and vehicle sweep for setback distances. Each scenario (vehicle model and speed;
// default: truck_2d, truck_3axle_2d and city_bus_3d at 20, 30, 40 and 50 km/h over the case's obstacle) runs
// the three stages into DIR/<vehicle>_<speed>kmh/ (vehicle, ground, post, resolved_case.toml), from the same
// whole-run case as validation (--case). For each scenario and DIN 4150-3 building class it reports the
// setback distance: the smallest receiver distance beyond which the free-field vector PPV stays at or below
// the guideline value at each receiver's dominant frequency.
//
// Sample runs (quick default: coarse ground, resolved to 15 Hz; --full: the paper's 50 Hz, long):
//   ./build/default/examples/setback_sweep --out results/setback
//   ./build/default/examples/setback_sweep --vehicles truck_2d,city_bus_3d --speeds-kmh 20,40,60 --out results/sb
// With the Green's functions (the default ground method; --direct: the moving-load run per scenario) the
// ground of one vehicle is computed once, at its first (fastest) speed; its other speeds are convolutions.
// Writes DIR/ppv_vs_distance_speed.csv (distance_m, then <scenario>_ppv_vector_mm_s per scenario),
// DIR/setback.csv (vehicle, speed_km_h, building_class, guideline_mm_s_at_setback, ppv_vector_mm_s_at_setback,
// dominant_frequency_hz_at_setback, setback_m; "-": beyond the farthest receiver), DIR/setback.png (one panel
// per building class: setback against speed, one line per vehicle) and DIR/summary.json (per scenario the PPV
// arrays, dominant frequencies, DIN 4150-3 values, seconds, whether the Green's functions were computed,
// warnings; the setback table, null where beyond the farthest receiver).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "case_cli.hpp"
#include "pipeline_run.hpp"
#include "process_ranks.hpp"
#include "registry.hpp"
#include "resolved_case.hpp"
#include "roadvib/common/csv.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/plot.hpp"
#include "roadvib/common/program.hpp"
#include "roadvib/post/din4150.hpp"

using namespace roadvib;
using namespace roadvib::pipeline;
using nlohmann::json;

namespace {

constexpr double kQuickFmax_hz = 15.0;  // as validation: the quick default ground resolution
const char* kDefaultVehicles = "truck_2d,truck_3axle_2d,city_bus_3d";
const char* kDefaultSpeeds = "20,30,40,50";
const post::BuildingClass kClasses[] = {post::BuildingClass::commercial, post::BuildingClass::dwellings,
                                        post::BuildingClass::sensitive};

// DIN 4150-3 gives its guideline values per component at building FOUNDATIONS; the PPV here is the free-field
// vector PPV at the ground surface (at least each component's peak). A foundation's response differs from the
// free field (coupling loss, structure amplification), so the setback distances are INDICATIVE: a screening
// of where a closer look (a measurement at the foundation) is needed, not a demonstration of compliance.
const char* kSetbackNote =
    "indicative: the DIN 4150-3 Table 1 guideline values apply at building FOUNDATIONS (per component); the PPV "
    "compared with them is the FREE-FIELD vector PPV max |v(t)| at the ground surface (at least each component's "
    "peak), at each receiver's dominant frequency";

struct Planned {
  std::string name, vehicle;
  double speed_km_h = 0;
  RunCase rc;
};

/// A setback distance of one scenario and building class: the nearest receiver from which on (it and every
/// receiver farther away) the vector PPV is at or below the guideline; none when the farthest one exceeds.
struct Setback {
  std::optional<std::size_t> at;  // index into the receivers used (distance >= 0, sorted)
  bool below_everywhere = false;
};

/// As sensitivity: the ground window starts when the front axle is lead_m before the obstacle and switches the
/// loads on over ramp_s; unless the case sets lead_m, lead_m = max(6 m, v (ramp_s + 0.2 s)).
void set_lead(Planned& p) {
  if (p.rc.has("ground.lead_m")) return;
  const double ramp_s = p.rc.has("ground.ramp_s") ? std::stod(p.rc.text("ground.ramp_s")) : 0.5;
  const double lead_m = std::max(6.0, p.speed_km_h / 3.6 * (ramp_s + 0.2));
  p.rc.set("ground.lead_m", lead_m, "setback_sweep (from the speed)");
}

std::vector<std::string> parse_list(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (text[i] != ' ') {
      cur += text[i];
    }
  return out;
}

std::vector<std::string> parse_vehicles(const std::string& text) {
  const auto names = models::model_names();
  std::string avail;
  for (const auto& n : names) avail += (avail.empty() ? "" : ", ") + n;
  auto v = parse_list(text);
  if (v.empty()) throw InputError("--vehicles", "no vehicle model given (available: " + avail + ")");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::find(names.begin(), names.end(), v[i]) == names.end())
      throw InputError("--vehicles", "no vehicle model named '" + v[i] + "' (available: " + avail + ")");
    if (std::find(v.begin(), v.begin() + i, v[i]) != v.begin() + i)
      throw InputError("--vehicles", "'" + v[i] + "' is given twice");
  }
  return v;
}

std::vector<double> parse_speeds(const std::string& text) {
  std::vector<double> v;
  for (const auto& s : parse_list(text)) {
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (*end != '\0' || !std::isfinite(x) || !(x > 0))
      throw InputError("--speeds-kmh", "expected positive speeds in km/h, got '" + s + "'");
    if (std::find(v.begin(), v.end(), x) != v.end()) throw InputError("--speeds-kmh", "'" + s + "' is given twice");
    v.push_back(x);
  }
  if (v.empty()) throw InputError("--speeds-kmh", "no speed given (e.g. --speeds-kmh 20,30,40,50)");
  return v;
}

/// The receivers on the -y side (distance >= 0), by distance: indices into the pipeline's receivers.
std::vector<std::size_t> near_side(const PipelineResult& r) {
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < r.distance_m.size(); ++k)
    if (r.distance_m[k] >= 0) idx.push_back(k);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return r.distance_m[a] < r.distance_m[b]; });
  return idx;
}

/// A receiver whose PPV or guideline is not finite (no dominant frequency, or below the table's 1 Hz) counts
/// as exceeding: nothing shows it below.
bool at_or_below(double ppv, double guideline) {
  return std::isfinite(ppv) && std::isfinite(guideline) && ppv <= guideline;
}

Setback setback(const PipelineResult& r, const std::vector<std::size_t>& idx, post::BuildingClass c) {
  Setback s;
  std::size_t first = idx.size();  // the nearest receiver from which on every one is at or below
  while (first > 0 && at_or_below(r.ppv_vector_mm_s[idx[first - 1]],
                                  post::guideline_mm_s(c, r.dominant_frequency_hz[idx[first - 1]])))
    --first;
  if (first < idx.size()) s.at = first;
  s.below_everywhere = first == 0 && !idx.empty();
  return s;
}

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

void plot_setback(const std::filesystem::path& png, const std::vector<std::string>& vehicles,
                  const std::vector<double>& speeds, const std::vector<Planned>& plan,
                  const std::vector<std::vector<Setback>>& sb, const std::vector<double>& used_m) {
  std::vector<double> sorted = speeds;
  std::sort(sorted.begin(), sorted.end());
  const double far_m = used_m.back();
  std::vector<PlotPanel> panels;
  for (std::size_t c = 0; c < std::size(kClasses); ++c) {
    PlotPanel p{fmt::format("{}: DIN 4150-3 guideline {:g}-{:g} mm/s (1-100 Hz) at foundations; no point: beyond the "
                            "farthest receiver ({:g} m)",
                            post::building_class_name(kClasses[c]), post::guideline_mm_s(kClasses[c], 1.0),
                            post::guideline_mm_s(kClasses[c], 100.0), far_m),
                "speed (km/h)", "setback distance (m)", {}, false, false, PlotKey::below};
    p.markers = true;
    for (const auto& v : vehicles) {
      PlotSeries s{v, {}, {}};
      for (double speed : sorted)
        for (std::size_t i = 0; i < plan.size(); ++i)
          if (plan[i].vehicle == v && plan[i].speed_km_h == speed && sb[i][c].at)
            s.x.push_back(speed), s.y.push_back(used_m[*sb[i][c].at]);
      if (s.x.empty()) s.x.push_back(sorted.front()), s.y.push_back(NAN);  // keeps each vehicle's colour
      p.series.push_back(s);
    }
    // The farthest receiver as a dashed line: a missing point's setback lies above it (and the distance axis
    // spans the receivers even where every setback is the same).
    p.series.push_back({fmt::format("farthest receiver ({:g} m)", far_m),
                        {sorted.front(), sorted.back()}, {far_m, far_m}, true});
    panels.push_back(p);
  }
  plot_png(png,
           "Setback distance (m) beyond which the free-field vector PPV stays at or below the DIN 4150-3 guideline\n"
           "(indicative: the guideline applies at building foundations, the PPV is the free field's; "
           "in steps of the receivers' spacing)",
           panels, 1000, 360);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"setback_sweep: a vehicle and speed sweep, one pipeline run per scenario; for each scenario and DIN\n"
               "4150-3 building class the setback distance beyond which the free-field PPV is at or below the\n"
               "guideline. Writes ppv_vs_distance_speed.csv, setback.csv/.png and summary.json. Settings as for\n"
               "validation."};
  CaseCli cli(app);
  stages::ProcessRanks ranks(argc, argv);  // only to refuse a start under mpirun with several processes
  std::string vehicles_text = kDefaultVehicles, speeds_text = kDefaultSpeeds;
  app.add_option("--vehicles", vehicles_text,
                 std::string("vehicle models, comma-separated (truck_over_bump --list-models; default ") +
                     kDefaultVehicles + ")");
  app.add_option("--speeds-kmh", speeds_text,
                 std::string("speeds, km/h, comma-separated (default ") + kDefaultSpeeds + ")");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return ranks.finish("setback_sweep", command_line_exit(app, e));
  }
  return ranks.finish("setback_sweep", guarded("setback_sweep", [&] {
    stages::require_one_process("setback_sweep", "run it on one process, or each scenario's validation under mpirun");
    RunCase base = cli.load();
    if (base.has("vehicle.contact_forces_csv"))
      case_error(base, "vehicle.contact_forces_csv",
                 "setback_sweep runs the vehicle step of every scenario (validation only)");
    const auto vehicles = parse_vehicles(vehicles_text);
    const auto speeds = parse_speeds(speeds_text);
    if (base.has("vehicle.model"))
      std::printf("setback_sweep: vehicle.model (%s) is replaced by the models of --vehicles\n",
                  base.origin("vehicle.model").c_str());
    if (base.has("speed_km_h"))
      std::printf("setback_sweep: speed_km_h (%s) is replaced by the speeds of --speeds-kmh\n",
                  base.origin("speed_km_h").c_str());
    if (base.sensitivity.scenarios || base.sensitivity.sweep_speeds_km_h)
      std::printf("setback_sweep: the case's [sensitivity] section is read by sensitivity only\n");
    base.set_default("ground.fmax_hz", kQuickFmax_hz);
    base.set_default("output.snapshot_every", std::int64_t(0));  // no VTU snapshots per scenario
    base.set_default("ground.method", std::string(base.has("ground.route") && base.text("ground.route") == "hemisphere" ? "direct" : "green"));     // impulse runs per wheel track, then convolutions
    const bool green = base.text("ground.method") == "green";

    // Per vehicle the speeds from the fastest: its window reaches farthest along x, so that with the Green's
    // functions its impulse runs cover the slower speeds too (a shorter reach first would be recomputed).
    std::vector<double> order = speeds;
    std::sort(order.begin(), order.end(), std::greater<>());
    std::vector<Planned> plan;
    for (const auto& v : vehicles)
      for (double speed : order) {
        Planned p{fmt::format("{}_{:g}kmh", v, speed), v, speed, base};
        p.rc.set("vehicle.model", v, "--vehicles");
        p.rc.set("speed_km_h", speed, "--speeds-kmh");
        set_lead(p);
        plan.push_back(std::move(p));
      }
    // With the Green's functions every speed of one vehicle takes the longest lead of its speeds (as
    // sensitivity does): the same reach along x, so that one set of impulse runs serves all of them.
    if (!base.has("ground.lead_m") && green)
      for (const auto& v : vehicles) {
        double lead = 0;
        for (const auto& p : plan)
          if (p.vehicle == v) lead = std::max(lead, std::stod(p.rc.text("ground.lead_m")));
        for (auto& p : plan)
          if (p.vehicle == v)
            p.rc.set("ground.lead_m", lead, "setback_sweep (the longest lead of the vehicle's speeds)");
      }
    if (cli.dry_run) {
      for (const auto& p : plan) {
        std::printf("# %s\n", p.name.c_str());
        print_dry_run(p.rc, "");
      }
      return 0;
    }

    check_case(base);
    for (const auto& p : plan) check_case(p.rc);
    auto dir = open_output(base);
    const double fmax = std::stod(base.text("ground.fmax_hz"));
    std::printf("setback_sweep: %zu vehicles x %zu speeds; ground resolved to %g Hz%s, method %s. The soil, road and "
                "vehicle data are REPRESENTATIVE (shared/reference/validation-case.md), not measured\n",
                vehicles.size(), speeds.size(), fmax, fmax < 50 ? " (quick; --full for the paper's 50 Hz)" : "",
                base.text("ground.method").c_str());
    const auto log = dir->file("pipeline.log");
    std::printf("log: %s\n", dir->final_path("pipeline.log").c_str());
    std::vector<PipelineResult> res;
    std::vector<json> green_tracks;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const auto& p = plan[i];
      std::printf("scenario %zu/%zu %s: %s at %g km/h\n", i + 1, plan.size(), p.name.c_str(), p.vehicle.c_str(),
                  p.speed_km_h);
      std::fflush(stdout);
      const StageDirs d = stage_dirs(*dir, p.name + "/");
      res.push_back(run_pipeline(p.rc, d, log, "  "));
      const auto rcase = resolve_case(p.rc, "setback_sweep (scenario " + p.name + ")", *res.back().cases);
      std::ofstream(dir->file(p.name + "/resolved_case.toml")) << rcase.toml;
      json tracks = json::array();
      if (std::ifstream in(d.ground / "run.json"); in) {
        const json gj = json::parse(in);
        if (gj.contains("green")) tracks = gj["green"].value("tracks", json::array());
      }
      std::size_t computed = 0;
      for (const auto& t : tracks) computed += t.value("computed", false) ? 1 : 0;
      green_tracks.push_back(tracks);
      const std::string reuse =
          tracks.empty() ? std::string()
                         : fmt::format("; Green's functions of {} track(s): {} computed, {} reused", tracks.size(),
                                       computed, tracks.size() - computed);
      std::printf("  scenario %zu/%zu %s done: %.1f s (cpu %.1f s), peak %.0f MB%s\n", i + 1, plan.size(),
                  p.name.c_str(), res.back().seconds(), res.back().cpu_seconds(), res.back().peak_memory_mb(),
                  reuse.c_str());
    }
    for (std::size_t i = 1; i < res.size(); ++i)
      require(res[i].distance_m == res[0].distance_m, plan[i].name, "receivers differ from the first scenario's");
    const auto idx = near_side(res[0]);
    require(!idx.empty(), "receivers.distances_m", "setback_sweep needs receivers at distances >= 0 (the -y side)");
    std::vector<double> used_m;
    for (auto k : idx) used_m.push_back(res[0].distance_m[k]);

    // Setbacks per scenario and class.
    std::vector<std::vector<Setback>> sb(plan.size());
    for (std::size_t i = 0; i < plan.size(); ++i)
      for (auto c : kClasses) sb[i].push_back(setback(res[i], idx, c));
    // Scenarios in the reported order: vehicle as given, speed ascending.
    std::vector<std::size_t> rep(plan.size());
    for (std::size_t i = 0; i < rep.size(); ++i) rep[i] = i;
    auto vehicle_index = [&](std::size_t i) {
      return std::find(vehicles.begin(), vehicles.end(), plan[i].vehicle) - vehicles.begin();
    };
    std::sort(rep.begin(), rep.end(), [&](std::size_t a, std::size_t b) {
      return std::pair(vehicle_index(a), plan[a].speed_km_h) < std::pair(vehicle_index(b), plan[b].speed_km_h);
    });

    // ppv_vs_distance_speed.csv
    Table t;
    t.add_column("distance_m", res[0].distance_m);
    for (auto i : rep) t.add_column(plan[i].name + "_ppv_vector_mm_s", res[i].ppv_vector_mm_s);
    write_csv(dir->file("ppv_vs_distance_speed.csv"), t);

    // setback.csv and the table of summary.json
    json table = json::array();
    {
      std::ofstream csv(dir->file("setback.csv"));
      csv << "vehicle,speed_km_h,building_class,guideline_mm_s_at_setback,ppv_vector_mm_s_at_setback,"
             "dominant_frequency_hz_at_setback,setback_m\n";
      for (auto i : rep)
        for (std::size_t c = 0; c < std::size(kClasses); ++c) {
          const auto& s = sb[i][c];
          json e;
          e["vehicle"] = plan[i].vehicle, e["speed_km_h"] = plan[i].speed_km_h;
          e["building_class"] = post::building_class_name(kClasses[c]);
          e["below_guideline_at_every_receiver"] = s.below_everywhere;
          std::string row =
              fmt::format("{},{:g},{}", plan[i].vehicle, plan[i].speed_km_h, e["building_class"].get<std::string>());
          if (s.at) {
            const auto k = idx[*s.at];
            const double f = res[i].dominant_frequency_hz[k];
            const double g = post::guideline_mm_s(kClasses[c], f);
            e["setback_m"] = used_m[*s.at];
            e["guideline_mm_s_at_setback"] = finite_or_null(g);
            e["ppv_vector_mm_s_at_setback"] = finite_or_null(res[i].ppv_vector_mm_s[k]);
            e["dominant_frequency_hz_at_setback"] = finite_or_null(f);
            row += fmt::format(",{:.10g},{:.10g},{:.10g},{:g}", g, res[i].ppv_vector_mm_s[k], f, used_m[*s.at]);
          } else {
            e["setback_m"] = nullptr;
            e["guideline_mm_s_at_setback"] = nullptr;
            e["ppv_vector_mm_s_at_setback"] = nullptr;
            e["dominant_frequency_hz_at_setback"] = nullptr;
            row += ",-,-,-,-";
          }
          csv << row << "\n";
          table.push_back(e);
        }
    }
    plot_setback(dir->file("setback.png"), vehicles, speeds, plan, sb, used_m);

    // summary.json
    json s;
    s["version"] = ROADVIB_VERSION;
    s["case"] = base.file.empty() ? json(nullptr) : json(base.file);
    s["representative_data"] = true;
    s["ground_fmax_hz"] = fmax;
    s["ground_method"] = base.text("ground.method");
    s["ppv_location"] = "free field (high-passed FEM velocity at the ground surface)";
    s["ppv_definition"] = "PPV_vector = max |v(t)| of the high-passed free-field velocity";
    s["setback_definition"] =
        "the smallest receiver distance d >= 0 such that PPV_vector <= the DIN 4150-3 guideline (at the receiver's "
        "dominant frequency) at d and at every receiver farther away; null: the farthest receiver still exceeds; "
        "the nearest receiver's distance (0 m with receivers from 0): at or below at every receiver";
    s["setback_note"] = kSetbackNote;
    s["receivers_m"] = res[0].distance_m;
    s["setback_receivers_m"] = used_m;
    s["vehicles"] = vehicles, s["speeds_km_h"] = speeds;
    json sc = json::object(), order_names = json::array(), run_order = json::array(), warnings = json::array();
    double total_s = 0, total_cpu = 0, total_mb = 0;
    for (auto i : rep) order_names.push_back(plan[i].name);
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const auto& r = res[i];
      run_order.push_back(plan[i].name);
      json e;
      e["vehicle"] = plan[i].vehicle, e["speed_km_h"] = plan[i].speed_km_h;
      e["ground_lead_m"] = std::stod(plan[i].rc.text("ground.lead_m"));
      e["ppv_mm_s"] = {{"x", r.ppv_x_mm_s}, {"y", r.ppv_y_mm_s}, {"z", r.ppv_z_mm_s}, {"vector", r.ppv_vector_mm_s}};
      e["dominant_frequency_hz"] = r.dominant_frequency_hz;
      e["din4150_3_guideline_mm_s"] = din4150_guidelines(r.dominant_frequency_hz);
      e["peak_dynamic_force_N"] = r.peak_dynamic_force_N;
      json st;
      for (const auto& x : r.stages) st[x.name] = x.seconds;
      e["seconds"] = r.seconds(), e["cpu_seconds"] = r.cpu_seconds(), e["seconds_per_stage"] = st;
      e["peak_memory_mb"] = r.peak_memory_mb();
      e["estimate"] = r.estimate_figures();  // the stages' own, made before their work
      e["green_tracks"] = green_tracks[i];
      e["warnings"] = r.warnings;
      sc[plan[i].name] = e;
      total_s += r.seconds(), total_cpu += r.cpu_seconds(), total_mb = std::max(total_mb, r.peak_memory_mb());
      for (const auto& w : r.warnings)
        if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
      for (auto k : idx)
        if (!std::isfinite(r.ppv_vector_mm_s[k]) ||
            !std::isfinite(post::guideline_mm_s(kClasses[0], r.dominant_frequency_hz[k])))
          warnings.push_back(fmt::format("{}: receiver at {:g} m has no PPV or no guideline (dominant frequency {:g} "
                                         "Hz, below 1 Hz or none): counted as exceeding",
                                         plan[i].name, r.distance_m[k], r.dominant_frequency_hz[k]));
    }
    s["scenarios"] = sc;
    s["scenario_order"] = order_names;
    s["run_order"] = run_order;
    s["setback"] = table;
    s["seconds"] = {{"total", total_s}, {"cpu_total", total_cpu}};
    s["peak_memory_mb"] = total_mb;
    s["warnings"] = warnings;
    std::ofstream(dir->file("summary.json")) << s.dump(2) << "\n";
    dir->commit();
    for (const auto& p : plan) fix_staged_paths(*dir, p.name);

    // The setback table.
    std::printf("\nSetback distance (m) from the vehicle's centre line beyond which the free-field vector PPV stays "
                "at or below\nthe DIN 4150-3 guideline (indicative: the guideline applies at foundations); '-': beyond "
                "the farthest receiver (%g m)\n",
                used_m.back());
    std::printf("  %-16s %12s", "vehicle", "speed (km/h)");
    for (auto c : kClasses) std::printf(" %26s", (post::building_class_name(c) + " (m)").c_str());
    std::printf("\n");
    for (auto i : rep) {
      std::printf("  %-16s %12g", plan[i].vehicle.c_str(), plan[i].speed_km_h);
      for (std::size_t c = 0; c < std::size(kClasses); ++c)
        std::printf(" %26s", sb[i][c].at ? fmt::format("{:g}", used_m[*sb[i][c].at]).c_str() : "-");
      std::printf("\n");
    }
    std::printf("total %.1f s (cpu %.1f s), peak memory %.0f MB. Wrote %s, setback.png, ppv_vs_distance_speed.csv, "
                "summary.json\n",
                total_s, total_cpu, total_mb, dir->final_path("setback.csv").c_str());
    return 0;
  }));
}
