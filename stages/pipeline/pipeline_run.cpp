// run_pipeline: the three stages called in turn, and their results read back from their files.
#include "pipeline_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "process_ranks.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/interrupt.hpp"
#include "roadvib/post/din4150.hpp"

namespace roadvib::pipeline {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json(const fs::path& p) {
  std::ifstream in(p);
  require(bool(in), p.string(), "missing (the stage did not write it)");
  return json::parse(in);
}

/// ppv.csv of postprocess: receiver, distance_m, ppv_x_mm_s, ppv_y_mm_s, ppv_z_mm_s, ppv_vector_mm_s, t_peak_s,
/// dominant_frequency_hz, kb_fmax.
void read_ppv(const fs::path& p, PipelineResult& r) {
  std::ifstream in(p);
  require(bool(in), p.string(), "missing (postprocess did not write it)");
  std::string line;
  std::getline(in, line);
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() < 9) throw InputError("ppv.csv row", "fewer than 9 columns", p.string(), n);
    auto num = [&](int c) { return f[c] == "-" || f[c].empty() ? NAN : std::stod(f[c]); };
    r.distance_m.push_back(num(1)), r.ppv_x_mm_s.push_back(num(2)), r.ppv_y_mm_s.push_back(num(3));
    r.ppv_z_mm_s.push_back(num(4)), r.ppv_vector_mm_s.push_back(num(5)), r.dominant_frequency_hz.push_back(num(7));
    r.kb_fmax.push_back(num(8));
  }
}

/// The "estimate" object a stage wrote into its summary (null when the file or the key is missing).
json stage_estimate(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return json::parse(in).value("estimate", json());
  } catch (const json::exception&) {
    return nullptr;
  }
}

}  // namespace

double PipelineResult::seconds() const {
  double s = 0;
  for (const auto& st : stages) s += st.seconds;
  return s;
}

double PipelineResult::cpu_seconds() const {
  double s = 0;
  for (const auto& st : stages) s += st.cpu_seconds;
  return s;
}

json PipelineResult::estimate_figures() const {
  json secs = json::object(), mem = json::object();
  double total_s = 0, peak_mb = 0;
  for (const auto& st : stages) {
    const json e = estimates.value(st.name, json());
    if (!e.is_object()) continue;
    secs[st.name] = e.value("seconds", 0.0), mem[st.name] = e.value("memory_mb", 0.0);
    total_s += e.value("seconds", 0.0), peak_mb = std::max(peak_mb, e.value("memory_mb", 0.0));
  }
  secs["total"] = total_s, mem["total"] = peak_mb;
  return {{"seconds", secs}, {"memory_mb", mem}};
}

double PipelineResult::peak_memory_mb() const {
  double m = 0;
  for (const auto& st : stages) m = std::max(m, st.peak_memory_mb);
  return m;
}

PipelineResult run_pipeline(const RunCase& rc, const StageDirs& dirs, const fs::path& log, const std::string& label) {
  PipelineResult res;
  res.cases = stage_cases(rc, dirs);
  const StageCases& c = *res.cases;
  const int n = c.run_vehicle ? 3 : 2;
  auto stage = [&](const std::string& name, Stage st, const std::function<void()>& run) {
    const std::string progress = fmt::format("{}stage {}/{}: {} ...", label, res.stages.size() + 1, n, name);
    std::printf("%s", progress.c_str());
    std::fflush(stdout);
    const auto body = [&] {
      try {
        run();
      } catch (const InputError& e) {
        throw located(rc, c, st, e);  // what only the run finds (the force file's window), named as the user set it
      }
    };
    const StageRun r = call_stage(name, log, progress, body);
    // The stage's estimate, made before its work, beside what it took.
    const fs::path summary = name == "truck_over_bump"   ? dirs.vehicle / "vehicle_summary.json"
                             : name == "ground_response" ? dirs.ground / "run.json"
                                                         : dirs.post / "run.json";
    const json e = stage_estimate(summary);
    res.estimates[name] = e;
    if (e.is_object())
      std::printf(" %.1f s, peak %.0f MB (estimated %.1f s, %.0f MB)\n", r.seconds, r.peak_memory_mb,
                  e.value("seconds", 0.0), e.value("memory_mb", 0.0));
    else
      std::printf(" %.1f s, peak %.0f MB\n", r.seconds, r.peak_memory_mb);
    std::fflush(stdout);
    res.stages.push_back(r);
  };
  // Over MPI ranks, the others step their slabs of the ground stage (run_pipeline_ground_share): they take
  // the stage folders and read the vehicle stage's forces once it is written.
  const bool ranks = stages::ground_ranks() > 1;
  if (ranks) (void)stages::broadcast_text(dirs.vehicle.string() + "\n" + dirs.ground.string() + "\n" + dirs.post.string());
  if (c.run_vehicle) stage("truck_over_bump", Stage::vehicle, [&] { stages::run_vehicle_stage(c.vehicle, c.origin); });
  if (ranks && c.run_vehicle) stages::ranks_barrier();
  if (c.build_mesh) {
    // route = "hemisphere" without a mesh: the mesher's hexahedral hemisphere of this case first.
    std::printf("mesh_ground --elements hexahedral (R = %s) -> %s\n",
                c.hemisphere_radius_m > 0 ? fmt::format("{:g} m", c.hemisphere_radius_m).c_str() : "twice the farthest receiver",
                c.ground.mesh.c_str());
    std::fflush(stdout);
    try {
      build_hemisphere_mesh(c.ground, c.hemisphere_radius_m, c.ground.mesh);
    } catch (const InputError& e) {
      throw located(rc, c, Stage::ground, e);
    }
  }
  try {
    stage("ground_response", Stage::ground, [&] { stages::run_ground_stage(c.ground); });
  } catch (const Interrupted&) {
    const fs::path kept = c.ground.resume.empty() ? c.ground.checkpoint_dir : c.ground.resume;
    std::error_code ec;
    if (!kept.empty() && fs::exists(kept, ec))
      std::printf("the ground run's checkpoint is kept in %s: resume with the same command and --resume %s\n",
                  kept.c_str(), kept.c_str());
    std::fflush(stdout);
    throw;
  }
  stage("postprocess", Stage::post, [&] { stages::run_post_stage(c.post); });

  read_ppv(dirs.post / "ppv.csv", res);
  const fs::path vsum = c.run_vehicle ? dirs.vehicle / "vehicle_summary.json" : c.forces_csv.parent_path() / "vehicle_summary.json";
  std::error_code ec;
  if (fs::exists(vsum, ec)) {
    const json vj = read_json(vsum);
    res.peak_dynamic_force_N = vj.value("peak_dynamic_force_N", json::array());
    for (const auto& w : vj.value("wheels", json::array()))
      res.peak_dynamic_wheel_force_N.push_back(w.value("peak_dynamic_force_N", 0.0));
    for (const auto& w : vj.value("warnings", json::array())) res.warnings.push_back("vehicle: " + w.get<std::string>());
  } else {
    res.warnings.push_back("vehicle: no vehicle_summary.json beside " + c.forces_csv.string() +
                           " (peak dynamic forces unknown)");
  }
  const json gj = read_json(dirs.ground / "run.json");
  for (const auto& w : gj.value("warnings", json::array())) res.warnings.push_back("ground: " + w.get<std::string>());
  res.warnings.push_back(fmt::format("ground resolution {:g} Hz: content above it is not resolved",
                                     gj.value("fmax_hz", 0.0)));
  for (const auto& w : res.warnings) std::printf("%swarning: %s\n", label.c_str(), w.c_str());
  std::fflush(stdout);
  return res;
}

std::unique_ptr<OutputDir> open_output(const RunCase& rc) {
  if (!rc.has("output.dir") || rc.text("output.dir").empty())
    throw InputError("--out", "an output directory is required (--out DIR or [output] dir = ...)");
  try {
    auto dir = std::make_unique<OutputDir>(case_relative_path(rc, "output.dir"));
    // The run's inputs must not be files the run replaces (a re-run into the folder its forces came from).
    if (rc.has("vehicle.contact_forces_csv")) dir->keep(case_path(rc, "vehicle.contact_forces_csv"), "--forces");
    if (rc.has("obstacle.profile_csv")) dir->keep(case_path(rc, "obstacle.profile_csv"), "obstacle.profile_csv");
    return dir;
  } catch (const InputError& e) {
    std::string m = e.what();
    if (m.rfind("--out: ", 0) == 0) m = m.substr(7);
    case_error(rc, "output.dir", m);
  }
}

json din4150_guidelines(const std::vector<double>& f_hz) {
  json g;
  g["location"] = "building foundations (DIN 4150-3:2016 Table 1, short-term); the PPV beside it is FREE FIELD";
  g["frequency_hz"] = f_hz;
  for (auto cls : {post::BuildingClass::commercial, post::BuildingClass::dwellings, post::BuildingClass::sensitive}) {
    json v = json::array();
    for (double f : f_hz) {
      const double x = post::guideline_mm_s(cls, f);
      v.push_back(std::isfinite(x) ? json(x) : json(nullptr));
    }
    g[post::building_class_name(cls)] = v;
  }
  return g;
}

namespace {
/// `p` absolute, normalised, without a trailing separator.
fs::path absolute_folder(const fs::path& p) {
  fs::path a = fs::absolute(p).lexically_normal();
  if (!a.has_filename() && a.has_relative_path()) a = a.parent_path();
  return a;
}
}  // namespace

void run_pipeline_ground_share(const RunCase& rc) {
  std::istringstream folders(stages::broadcast_text(""));
  StageDirs dirs;
  for (fs::path* p : {&dirs.vehicle, &dirs.ground, &dirs.post}) {
    std::string line;
    std::getline(folders, line);
    *p = line;
  }
  const auto cases = stage_cases(rc, dirs);
  if (cases->run_vehicle) stages::ranks_barrier();  // rank 0's vehicle stage is written
  stages::run_ground_stage(cases->ground);
}

StageDirs stage_dirs(OutputDir& dir, const std::string& sub) {
  return {absolute_folder(dir.file(sub + "vehicle")), absolute_folder(dir.file(sub + "ground")),
          absolute_folder(dir.file(sub + "post"))};
}

void fix_staged_paths(const OutputDir& dir, const std::string& sub) {
  const fs::path final_dir = absolute_folder(dir.dir());
  fix_staged_paths(final_dir / sub, absolute_folder(dir.staging()).string(), final_dir.string());
}

void fix_staged_paths(const fs::path& folder, const std::string& staging, const std::string& final_dir) {
  for (const char* f : {"vehicle/resolved_case.toml", "ground/case.toml", "post/resolved_case.toml"}) {
    const auto p = folder / f;
    std::ifstream in(p);
    if (!in) continue;
    std::string text(std::istreambuf_iterator<char>(in), {});
    in.close();
    for (std::size_t at = 0; (at = text.find(staging, at)) != std::string::npos; at += final_dir.size())
      text.replace(at, staging.size(), final_dir);
    std::ofstream(p) << text;
  }
}

}  // namespace roadvib::pipeline
