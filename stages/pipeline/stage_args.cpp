// Translation of the whole-run case into stage options, and the pre-run checks of the case.
#include "stage_args.hpp"

#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "roadvib/common/error.hpp"
#include "roadvib/common/options.hpp"
#include "stage_runner.hpp"

namespace roadvib::pipeline {

namespace fs = std::filesystem;

void case_error(const RunCase& rc, const std::string& id, const std::string& message) {
  const std::string o = rc.origin(id);
  const auto colon = o.rfind(':');
  if (colon != std::string::npos && colon + 1 < o.size() && o.find_first_not_of("0123456789", colon + 1) == std::string::npos)
    throw InputError(id, message, o.substr(0, colon), std::atoi(o.c_str() + colon + 1));
  throw InputError(o.empty() ? id : o, message);  // set on the command line: name the option
}

fs::path case_path(const RunCase& rc, const std::string& id) {
  fs::path p = rc.text(id);
  if (p.empty() || p.is_absolute()) return p;
  if (!rc.file.empty() && rc.origin(id).rfind(rc.file + ":", 0) == 0) p = fs::path(rc.file).parent_path() / p;
  return fs::absolute(p).lexically_normal();
}

StageArgs stage_args(const RunCase& rc, const StageDirs& dirs) {
  StageArgs a;
  auto arg = [](const std::string& stage_key, const std::string& value) { return flag_of(stage_key) + "=" + value; };
  for (const auto& s : settings()) {
    if (s.stage == Stage::none || !rc.has(s.id())) continue;
    std::string v = rc.text(s.id());
    if (s.key == "profile_csv") v = case_path(rc, s.id()).string();
    auto& list = s.stage == Stage::vehicle ? a.vehicle : s.stage == Stage::ground ? a.ground : a.post;
    list.push_back(arg(s.stage_key, v));
  }
  for (const auto& [name, v] : rc.parameters) a.vehicle.insert(a.vehicle.end(), {"--param", name + "=" + exact(v)});
  a.vehicle.push_back(arg("out", dirs.vehicle.string()));
  a.run_vehicle = !rc.has("vehicle.contact_forces_csv");
  a.forces_csv = a.run_vehicle ? dirs.vehicle / "contact_forces.csv" : case_path(rc, "vehicle.contact_forces_csv");
  if (rc.soil_layers) a.ground.push_back(arg("soil", soil_text(*rc.soil_layers)));
  if (rc.road_layers) a.ground.push_back(arg("road", road_text(*rc.road_layers)));
  if (rc.receivers_m) a.ground.push_back(arg("receivers_m", *rc.receivers_m));
  a.ground.insert(a.ground.end(), rc.ground_extra.begin(), rc.ground_extra.end());
  a.ground.push_back(arg("forces", a.forces_csv.string()));
  a.ground.push_back(arg("out", dirs.ground.string()));
  a.post.push_back(arg("receivers", (dirs.ground / "receivers.csv").string()));
  a.post.push_back(arg("out", dirs.post.string()));
  return a;
}

namespace {

/// Parameter names of a vehicle model, from `truck_over_bump --list-params` (first column).
std::set<std::string> model_parameters(const fs::path& bin, const std::string& model) {
  char tmpl[] = "/tmp/roadvib_params_XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for truck_over_bump --list-params");
  close(fd);
  std::vector<std::string> args{"--list-params"};
  if (!model.empty()) args.push_back("--model=" + model);
  const auto r = run_stage("truck_over_bump", bin / "truck_over_bump", args, tmpl);
  std::ifstream in(tmpl);
  std::set<std::string> names;
  std::string text, line;
  while (std::getline(in, line)) {
    text += line + "\n";
    std::istringstream ls(line);
    std::string name;
    if (ls >> name) names.insert(name);
  }
  fs::remove(tmpl);
  if (r.exit_code != 0) throw InputError("vehicle.model", "truck_over_bump --list-params failed: " + text);
  return names;
}

}  // namespace

void check_case(const RunCase& rc, const fs::path& bin) {
  for (const char* id : {"vehicle.contact_forces_csv", "obstacle.profile_csv"}) {
    if (!rc.has(id) || rc.text(id).empty()) continue;
    const fs::path p = case_path(rc, id);
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) case_error(rc, id, "no such file '" + p.string() + "'");
  }
  if (!rc.parameters.empty()) {
    const std::string model = rc.text("vehicle.model");
    const auto names = model_parameters(bin, model);
    for (const auto& [name, v] : rc.parameters) {
      (void)v;
      if (names.count(name)) continue;
      RunCase tmp;
      tmp.file = rc.file;
      tmp.origins["vehicle.parameters." + name] =
          rc.parameter_origins.count(name) ? rc.parameter_origins.at(name) : std::string("--param");
      case_error(tmp, "vehicle.parameters." + name,
                 fmt::format("not a parameter of the model {} (truck_over_bump --list-params{})",
                             model.empty() ? "truck_2d" : model, model.empty() ? "" : " --model " + model));
    }
  }
}

}  // namespace roadvib::pipeline
