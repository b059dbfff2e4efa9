// sensitivity: the paper's sensitivity analysis (section 4.2, Fig. 7) end to end. Each scenario (obstacle
// shape and speed; default: trapezoid 30 km/h, the half-sine bump at 30 km/h with H = 54 and 120 mm,
// trapezoid 60 km/h, and a speed sweep of the trapezoid) runs the three stages into DIR/<scenario>/
// (vehicle, ground, post, resolved_case.toml), from the same whole-run case as validation (--case).
//
// Sample runs (quick default: coarse ground, resolved to 12 Hz; --full: the paper's 50 Hz, long):
//   ./build/default/examples/sensitivity --out results/sensitivity
//   ./build/default/examples/sensitivity --case examples/cases/sensitivity.toml --out results/sens
//   ./build/default/examples/sensitivity --full --slurm jobs/sens --out results/sens   # a Slurm job array
//   bash jobs/sens/submit.sh        # or bash jobs/sens/run_local.sh: every task here, then the collect step
// Writes DIR/ppv_vs_distance.csv (distance_m, then <scenario>_ppv_z_mm_s per scenario (PPV = max |v_z|, paper
// eq. 4), then <scenario>_ppv_vector_mm_s), DIR/ppv_vs_distance.png (Fig. 7: (a) shapes, (b) speeds), and
// DIR/summary.json (per scenario the PPV arrays, seconds, peak memory, their estimates, warnings; PPV(60)/PPV(30)
// per receiver and its median; whether each other shape is below the trapezoid at every receiver beyond 2 m, as
// found).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "case_cli.hpp"
#include "pipeline_run.hpp"
#include "process_ranks.hpp"
#include "resolved_case.hpp"
#include "roadvib/common/csv.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/program.hpp"
#include "roadvib/common/plot.hpp"
#include "scenario_array.hpp"
#include "sensitivity_plan.hpp"

using namespace roadvib;
using namespace roadvib::pipeline;
using nlohmann::json;

namespace {

// The quick default: a coarse ground (resolved to this frequency) so that the whole set runs fast.
constexpr double kQuickFmax_hz = 12.0;

/// ground_response starts when the front axle is lead_m before the obstacle and switches the loads on over
/// ramp_s: at high speed its default lead (6 m) would leave the switch-on unfinished when the front axle meets
/// the obstacle. Unless the case sets lead_m, each scenario gets lead_m = max(6 m, v (ramp_s + 0.2 s)).
void set_lead(PlannedScenario& p) {
  if (p.rc.has("ground.lead_m")) return;
  const double ramp_s = p.rc.has("ground.ramp_s") ? std::stod(p.rc.text("ground.ramp_s")) : 0.5;
  const double lead_m = std::max(6.0, p.speed_km_h / 3.6 * (ramp_s + 0.2));
  p.rc.set("ground.lead_m", lead_m, "sensitivity (from the speed)");
}

void plot_fig7(const std::filesystem::path& png, const std::vector<PlannedScenario>& plan,
               const std::vector<PipelineResult>& res) {
  PlotPanel shape{"(a) obstacle shape: PPV_z = max |v_z| (free field)", "distance from the wheel path (m)", "PPV_z (mm/s)",
                  {}, false, true};
  PlotPanel speed{"(b) speed, base obstacle", "distance from the wheel path (m)", "PPV_z (mm/s)", {}, false, true};
  shape.markers = speed.markers = true;  // one point per receiver
  std::vector<double> other_speeds;
  for (const auto& p : plan)
    if (!p.base_obstacle) other_speeds.push_back(p.speed_km_h);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    PlotSeries s{plan[i].name, {}, {}};
    for (std::size_t k = 0; k < res[i].distance_m.size(); ++k)
      if (res[i].ppv_z_mm_s[k] > 0) s.x.push_back(res[i].distance_m[k]), s.y.push_back(res[i].ppv_z_mm_s[k]);
    const bool in_a = !plan[i].base_obstacle || std::count(other_speeds.begin(), other_speeds.end(), plan[i].speed_km_h);
    if (in_a) shape.series.push_back(s);
    if (plan[i].base_obstacle) speed.series.push_back(s);
  }
  std::vector<PlotPanel> panels;
  for (auto* p : {&shape, &speed})
    if (!p->series.empty()) panels.push_back(*p);
  if (!panels.empty()) plot_png(png, "PPV against distance (the paper's Fig. 7); free field", panels, 1000, 440);
}

std::vector<std::string> parse_list(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += text[i];
    }
  return out;
}

std::vector<double> parse_speeds(const std::string& text) {
  std::vector<double> v;
  std::string cur;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == ',') {
      if (!cur.empty()) {
        char* end = nullptr;
        const double x = std::strtod(cur.c_str(), &end);
        if (*end != '\0' || !(x > 0)) throw InputError("--sweep-kmh", "expected positive speeds, got '" + cur + "'");
        v.push_back(x);
      }
      cur.clear();
    } else {
      cur += text[i];
    }
  }
  return v;
}

/// argv[1..] without the options named in `drop` (each with its value: "--x V" or "--x=V").
std::vector<std::string> arguments_without(int argc, char** argv, const std::vector<std::string>& drop) {
  std::vector<std::string> out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    bool dropped = false;
    for (const auto& d : drop) {
      if (a == d) dropped = true, ++i;  // and its value
      if (a.rfind(d + "=", 0) == 0) dropped = true;
    }
    if (!dropped) out.push_back(a);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sensitivity: the paper's sensitivity analysis (obstacle shape, speed) end to end, one pipeline run per\n"
               "scenario; writes ppv_vs_distance.csv/.png (Fig. 7) and summary.json. Settings as for validation."};
  CaseCli cli(app);
  stages::ProcessRanks ranks(argc, argv);  // only to refuse a start under mpirun with several processes
  std::string only, sweep_text;
  app.add_option("--scenarios", only, "run only these scenarios (comma-separated names)");
  app.add_option("--sweep-kmh", sweep_text, "speeds of the sweep of the base obstacle, km/h, comma-separated (\"\": none)");
  std::string slurm_dir, collect_dir;
  int slurm_cpus = 2;
  app.add_option("--slurm", slurm_dir,
                 "write the scenarios as a Slurm job array into DIR instead of running them: one task per scenario, then "
                 "a collect step (DIR/submit.sh submits them, DIR/run_local.sh runs the same here)");
  app.add_option("--slurm-cpus", slurm_cpus, "cores per task of the job array (OMP_NUM_THREADS of each task)")->check(CLI::PositiveNumber);
  app.add_option("--collect", collect_dir,
                 "assemble ppv_vs_distance.csv/.png and summary.json from the tasks of a job array written by --slurm DIR "
                 "(with the same other options)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return ranks.finish("sensitivity", command_line_exit(app, e));
  }
  return ranks.finish("sensitivity", guarded("sensitivity", [&] {
    stages::require_one_process("sensitivity", "use --slurm DIR for a job array of one run per scenario, or run each "
                                               "scenario's validation under mpirun");
    RunCase base = cli.load();
    if (base.has("vehicle.contact_forces_csv"))
      case_error(base, "vehicle.contact_forces_csv", "sensitivity runs the vehicle step of every scenario (validation only)");
    base.set_default("speed_km_h", 30.0);
    base.set_default("obstacle.type", std::string("trapezoid"));
    base.set_default("ground.fmax_hz", kQuickFmax_hz);
    base.set_default("output.snapshot_every", std::int64_t(0));  // no VTU snapshots per scenario
    base.set_default("ground.method", std::string(base.has("ground.route") && base.text("ground.route") == "hemisphere" ? "direct" : "green"));     // impulse runs per wheel track, then convolutions
    const bool full = cli.full;
    std::vector<Scenario> scenarios = base.sensitivity.scenarios ? *base.sensitivity.scenarios : default_scenarios();
    std::vector<double> sweep = base.sensitivity.sweep_speeds_km_h ? *base.sensitivity.sweep_speeds_km_h
                                                                    : default_sweep_km_h(full);
    if (app.count("--sweep-kmh")) sweep = parse_speeds(sweep_text);
    auto plan = plan_scenarios(base, scenarios, sweep);
    if (!only.empty()) {
      std::vector<PlannedScenario> kept;
      for (const auto& name : parse_list(only)) {
        auto it = std::find_if(plan.begin(), plan.end(), [&](const PlannedScenario& p) { return p.name == name; });
        if (it == plan.end()) throw InputError("--scenarios", "no scenario named '" + name + "'");
        kept.push_back(*it);
      }
      plan = kept;
    }
    require(!plan.empty(), "sensitivity.scenarios", "no scenario to run");
    require(slurm_dir.empty() || collect_dir.empty(), "--collect", "give either --slurm (write the array) or --collect");
    const bool lead_given = base.has("ground.lead_m");
    for (auto& p : plan) set_lead(p);
    // With the Green's functions every scenario takes the longest lead: the same reach along x for all, so
    // that one set of impulse runs serves every scenario (the convolution's cost hardly grows with it).
    if (!lead_given && base.text("ground.method") == "green") {
      double lead = 0;
      for (const auto& p : plan) lead = std::max(lead, std::stod(p.rc.text("ground.lead_m")));
      for (auto& p : plan) p.rc.set("ground.lead_m", lead, "sensitivity (the longest lead of the scenarios)");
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
    if (!slurm_dir.empty()) {
      // One task per scenario: this command restricted to it (with the lead it has in the whole plan).
      ScenarioArray a;
      a.dir = slurm_dir, a.workdir = std::filesystem::current_path(), a.cpus_per_task = slurm_cpus;
      a.job_name = "roadvib-sensitivity";
      for (const auto& p : plan) a.scenarios.push_back(p.name);
      const std::string self = std::filesystem::canonical("/proc/self/exe").string();
      a.task_command = {self};
      for (auto& x : arguments_without(argc, argv, {"--slurm", "--slurm-cpus", "--scenarios", "--out"}))
        a.task_command.push_back(x);
      const bool green = base.text("ground.method") == "green";
      if (green && !lead_given) a.task_command.push_back("--set"), a.task_command.push_back("ground.lead_m=" + plan[0].rc.text("ground.lead_m"));
      a.collect_command = {self};
      for (auto& x : arguments_without(argc, argv, {"--slurm", "--slurm-cpus"})) a.collect_command.push_back(x);
      a.first_fills_cache = green;
      write_scenario_array(a);
      std::printf("sensitivity: %zu scenarios written as a job array in %s: submit with %s/submit.sh (Slurm), or run "
                  "here with %s/run_local.sh; the collect step writes the tables and plots\n",
                  plan.size(), slurm_dir.c_str(), slurm_dir.c_str(), slurm_dir.c_str());
      return 0;
    }
    auto dir = open_output(base);
    const double fmax = std::stod(base.text("ground.fmax_hz"));
    std::printf("sensitivity: %zu scenarios; ground resolved to %g Hz%s: PPV and spectra above %g Hz are not resolved. "
                "The soil, road and truck data are REPRESENTATIVE (shared/reference/validation-case.md), not measured\n",
                plan.size(), fmax, fmax < 50 ? " (quick; --full for the paper's 50 Hz)" : "", fmax);
    const auto log = dir->file("pipeline.log");
    std::printf("log: %s\n", dir->final_path("pipeline.log").c_str());
    std::vector<PipelineResult> res;
    json warnings = json::array();
    for (std::size_t i = 0; i < plan.size() && !collect_dir.empty(); ++i)  // the tasks of a job array ran them
      res.push_back(read_scenario_result(std::filesystem::path(collect_dir) / "runs" / plan[i].name, plan[i].name));
    for (std::size_t i = 0; i < plan.size() && collect_dir.empty(); ++i) {
      const auto& p = plan[i];
      std::printf("scenario %zu/%zu %s: %s at %g km/h\n", i + 1, plan.size(), p.name.c_str(), p.obstacle_type.c_str(),
                  p.speed_km_h);
      std::fflush(stdout);
      const StageDirs d = stage_dirs(*dir, p.name + "/");
      res.push_back(run_pipeline(p.rc, d, log, "  "));
      const auto rcase = resolve_case(p.rc, "sensitivity (scenario " + p.name + ")", *res.back().cases);
      std::ofstream(dir->file(p.name + "/resolved_case.toml")) << rcase.toml;
      std::printf("  scenario %zu/%zu %s done: %.1f s (cpu %.1f s), peak %.0f MB\n", i + 1, plan.size(), p.name.c_str(),
                  res.back().seconds(), res.back().cpu_seconds(), res.back().peak_memory_mb());
    }
    // Every scenario shares the receivers of the base case.
    for (std::size_t i = 1; i < res.size(); ++i)
      require(res[i].distance_m == res[0].distance_m, plan[i].name, "receivers differ from the first scenario's");

    // ppv_vs_distance.csv
    Table t;
    t.add_column("distance_m", res[0].distance_m);
    for (std::size_t i = 0; i < plan.size(); ++i) t.add_column(plan[i].name + "_ppv_z_mm_s", res[i].ppv_z_mm_s);
    for (std::size_t i = 0; i < plan.size(); ++i) t.add_column(plan[i].name + "_ppv_vector_mm_s", res[i].ppv_vector_mm_s);
    write_csv(dir->file("ppv_vs_distance.csv"), t);
    plot_fig7(dir->file("ppv_vs_distance.png"), plan, res);

    // summary.json
    json s;
    s["version"] = ROADVIB_VERSION;
    s["case"] = base.file.empty() ? json(nullptr) : json(base.file);
    s["resolved_case"] = "resolved_case.toml";
    if (!collect_dir.empty()) {  // each task's folder keeps its scenario's stages and resolved case
      s["resolved_case"] = nullptr;
      s["collected_from"] = std::filesystem::absolute(collect_dir).lexically_normal().string() + "/runs";
    }
    s["representative_data"] = true;
    s["ground_fmax_hz"] = fmax;
    s["ppv_definition"] = "PPV_z = max |v_z(t)| (paper eq. 4) of the high-passed free-field velocity; vector: max |v(t)|";
    s["receivers_m"] = res[0].distance_m;
    std::vector<std::string> cmp_warnings;
    json sc = json::object(), secs = json::object(), mem = json::object();
    double total_s = 0, total_mb = 0, total_cpu = 0;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const auto& r = res[i];
      json o;
      for (const char* k : {"type", "height_m", "length_m", "ramp_up_m", "flat_m", "ramp_down_m"})
        if (plan[i].rc.has(std::string("obstacle.") + k)) {
          const auto& v = plan[i].rc.values.at(std::string("obstacle.") + k);
          o[k] = std::holds_alternative<double>(v) ? json(std::get<double>(v)) : json(value_text(v));
        }
      json e;
      e["obstacle"] = o, e["speed_km_h"] = plan[i].speed_km_h, e["base_obstacle"] = plan[i].base_obstacle;
      e["ppv_mm_s"] = {{"x", r.ppv_x_mm_s}, {"y", r.ppv_y_mm_s}, {"z", r.ppv_z_mm_s}, {"vector", r.ppv_vector_mm_s}};
      e["dominant_frequency_hz"] = r.dominant_frequency_hz;
      e["din4150_3_guideline_mm_s"] = din4150_guidelines(r.dominant_frequency_hz);
      e["peak_dynamic_force_N"] = r.peak_dynamic_force_N;
      e["peak_dynamic_wheel_force_N"] = r.peak_dynamic_wheel_force_N;
      json st;
      for (const auto& x : r.stages) st[x.name] = x.seconds;
      e["seconds"] = r.seconds(), e["cpu_seconds"] = r.cpu_seconds(), e["seconds_per_stage"] = st;
      e["peak_memory_mb"] = r.peak_memory_mb();
      e["estimate"] = r.estimate_figures();  // the stages' own, made before their work
      e["warnings"] = r.warnings;
      sc[plan[i].name] = e;
      secs[plan[i].name] = r.seconds(), mem[plan[i].name] = r.peak_memory_mb();
      total_s += r.seconds(), total_cpu += r.cpu_seconds(), total_mb = std::max(total_mb, r.peak_memory_mb());
      for (const auto& w : r.warnings)
        if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
    }
    secs["total"] = total_s, secs["cpu_total"] = total_cpu, mem["total"] = total_mb;
    s["scenarios"] = sc;
    s["scenario_order"] = [&] {
      std::vector<std::string> n;
      for (const auto& p : plan) n.push_back(p.name);
      return n;
    }();
    const json cmp = compare_scenarios(plan, res, cmp_warnings);
    for (auto it = cmp.begin(); it != cmp.end(); ++it) s[it.key()] = it.value();
    for (const auto& w : cmp_warnings) warnings.push_back(w);
    s["seconds"] = secs, s["peak_memory_mb"] = mem;
    s["warnings"] = warnings;
    std::ofstream(dir->file("summary.json")) << s.dump(2) << "\n";

    // The base case resolved, with the scenarios as run (the sweep written out as scenarios).
    SensitivitySpec ran;
    ran.sweep_speeds_km_h = std::vector<double>{};
    ran.scenarios = std::vector<Scenario>{};
    for (const auto& p : plan) {
      Scenario x;
      x.name = p.name, x.speed_km_h = p.speed_km_h;
      for (const auto& id : p.changed)
        if (id.rfind("obstacle.", 0) == 0) x.obstacle[id.substr(9)] = p.rc.values.at(id);
      ran.scenarios->push_back(x);
    }
    if (!collect_dir.empty()) {
      dir->commit();
      std::printf("sensitivity: collected %zu scenarios from %s/runs: wrote %s, ppv_vs_distance.png, summary.json\n",
                  plan.size(), collect_dir.c_str(), dir->final_path("ppv_vs_distance.csv").c_str());
      return 0;
    }
    std::size_t fill = 0;
    while (fill < plan.size() && !plan[fill].base_obstacle) ++fill;
    std::set<std::string> no_fill;
    if (!lead_given) no_fill.insert("ground.lead_m");  // per scenario, from its speed
    if (fill == plan.size()) {
      fill = 0;
      for (const auto& st : settings())
        if (st.section == "obstacle") no_fill.insert(st.id());
    }
    const auto rbase = resolve_case(base, "sensitivity", *res[fill].cases, no_fill, &ran);
    std::ofstream(dir->file("resolved_case.toml")) << rbase.toml;
    dir->commit();
    for (const auto& p : plan) fix_staged_paths(*dir, p.name);

    // The PPV table.
    std::printf("\nPPV_z = max |v_z| (free field, mm/s)\n  distance");
    for (const auto& p : plan) std::printf(" %*s", int(std::max<std::size_t>(10, p.name.size())), p.name.c_str());
    std::printf("\n");
    for (std::size_t k = 0; k < res[0].distance_m.size(); ++k) {
      std::printf("  %6.1f m", res[0].distance_m[k]);
      for (std::size_t i = 0; i < plan.size(); ++i)
        std::printf(" %*.4f", int(std::max<std::size_t>(10, plan[i].name.size())), res[i].ppv_z_mm_s[k]);
      std::printf("\n");
    }
    if (const auto& r = s["speed_ratio_60_30"]; !r.is_null())
      std::printf("PPV_z(%s) / PPV_z(%s): median over the receivers %s (paper: about 2)\n",
                  r["numerator"].get<std::string>().c_str(), r["denominator"].get<std::string>().c_str(),
                  r["median_ratio_ppv_z"].dump().c_str());
    for (const auto& c : s["shape_comparison"])
      std::printf("%s below %s at every receiver beyond 2 m: %s\n", c["scenario"].get<std::string>().c_str(),
                  c["reference"].get<std::string>().c_str(), c["below_reference_at_every_receiver_beyond_2m"].dump().c_str());
    std::printf("total %.1f s (cpu %.1f s), peak memory %.0f MB. Wrote %s, ppv_vs_distance.png, summary.json, resolved_case.toml\n",
                total_s, total_cpu, total_mb, dir->final_path("ppv_vs_distance.csv").c_str());
    return 0;
  }));
}
