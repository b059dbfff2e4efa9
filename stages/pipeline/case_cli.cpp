// CaseCli: the shared command-line overrides of the whole-run case.
#include "case_cli.hpp"

#include <array>
#include <cstdio>
#include <filesystem>

#include "roadvib/common/error.hpp"
#include "stage_cases.hpp"

namespace roadvib::pipeline {

namespace fs = std::filesystem;

CaseCli::CaseCli(CLI::App& app) {
  app.add_option("--case", case_file, "whole-run TOML case file (examples/cases/*.toml); the command line overrides it");
  const std::vector<std::array<std::string, 3>> table = {
      {"output.dir", "--out", "output directory"},
      {"speed_km_h", "--speed-kmh,--speed-km-h", "truck speed, km/h"},
      {"obstacle.type", "--obstacle", "trapezoid | half-sine | cosine | flat | step | pothole | csv"},
      {"obstacle.height_m", "--height-m", "obstacle height, m"},
      {"obstacle.length_m", "--length-m", "obstacle length, m"},
      {"vehicle.tyre", "--tyre", "tyre model: point | disc | cam"},
      {"vehicle.contact_forces_csv", "--forces", "re-run ground and post from this contact_forces.csv (no vehicle step)"},
      {"ground.load", "--load", "ground loading: total (as in the paper) | dynamic"},
      {"receivers.distances_m", "--receivers-m", "receiver distances, m: \"0:24\" (every metre) or \"0,8,16\""},
      {"ground.fmax_hz", "--fmax-hz", "ground resolution target, Hz"},
      {"ground.green_cache", "--green-cache", "folder of the Green's functions' cache (default: ~/.cache/roadvib/green)"},
      {"ground.duration_s", "--duration-s", "ground run length, s (0: ground_response's automatic window)"},
      {"post.highpass_hz", "--highpass-hz", "high-pass corner of the post-processing, Hz"},
      {"post.highpass_order", "--highpass-order", "high-pass order of each pass"},
  };
  overrides_.reserve(table.size());
  for (const auto& [id, flag, help] : table) {
    overrides_.push_back({id, flag.substr(0, flag.find(',')), nullptr, {}});
    overrides_.back().opt = app.add_option(flag, overrides_.back().value, help + " (case key " + id + ")");
  }
  app.add_option("--param", params_, "vehicle model parameter NAME=VALUE (case [vehicle.parameters]; repeatable)");
  app.add_option("--set", sets_, "any case key SECTION.KEY=VALUE, e.g. --set ground.depth_m=12 (repeatable)");
  app.add_option("--ground-option", ground_extra_,
                 "any ground_response option, e.g. --ground-option=--depth-m=12 (repeatable)");
  app.add_option("--checkpoint-every-s", checkpoint_every_s,
                 "wall-clock seconds between checkpoints of the ground runs (kept in OUT.checkpoint when the run is "
                 "interrupted, removed when it succeeds)");
  app.add_option("--resume", resume,
                 "checkpoint folder (OUT.checkpoint) of an interrupted run of the same command: its ground runs continue "
                 "where they stopped");
  app.add_flag("--direct", direct, "the moving-load ground run instead of the Green's functions' convolution");
  app.add_flag("--full", full, "the paper's ground resolution (50 Hz): long");
  app.add_flag("--dry-run", dry_run, "print the stage command lines and exit (nothing is run or written)");
}

RunCase CaseCli::load() const {
  RunCase rc;
  if (!case_file.empty()) rc.read_toml(case_file);
  bool fmax_given = false;
  for (const auto& o : overrides_) {
    if (o.opt->count() == 0) continue;
    rc.set_text(o.id, o.value, o.flag);
    fmax_given = fmax_given || o.id == "ground.fmax_hz";
  }
  for (const auto& s : sets_) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set", "expected SECTION.KEY=VALUE, got '" + s + "'");
    const std::string id = s.substr(0, eq);
    if (id == "receivers.distances_m" || find_setting(id)) {
      rc.set_text(id, s.substr(eq + 1), "--set " + id);
      fmax_given = fmax_given || id == "ground.fmax_hz";
    } else {
      throw InputError("--set " + id, "not a scalar key of the case (see examples/cases/validation.toml)");
    }
  }
  for (const auto& p : params_) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--param", "expected NAME=VALUE, got '" + p + "'");
    const std::string name = p.substr(0, eq), val = p.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(val.c_str(), &end);
    if (val.empty() || *end != '\0') throw InputError("--param " + name, "expected a number, got '" + val + "'");
    rc.parameters[name] = v, rc.parameter_origins[name] = "--param";
  }
  rc.ground_extra = ground_extra_;
  if (checkpoint_every_s != 0 || !resume.empty()) {
    // Beside the final output folder (the stages write into its staging folder, removed on an interrupt).
    fs::path out = fs::path(rc.has("output.dir") ? rc.text("output.dir") : std::string()).lexically_normal();
    if (!out.has_filename()) out = out.parent_path();
    if (!out.empty()) rc.ground_extra.push_back("--checkpoint-dir=" + out.string() + ".checkpoint");
    rc.ground_extra.push_back("--checkpoint-every-s=" + exact(checkpoint_every_s));
    if (!resume.empty()) rc.ground_extra.push_back("--resume=" + resume);
  }
  if (full && !fmax_given) rc.set("ground.fmax_hz", 50.0, "--full");
  if (direct) rc.set("ground.method", std::string("direct"), "--direct");
  return rc;
}

void print_dry_run(const RunCase& rc, const std::string& label) {
  const auto c = stage_cases(rc, {"DIR/vehicle", "DIR/ground", "DIR/post"});
  auto line = [&](const char* exe, const Schema& s) {
    std::printf("%s%s", label.c_str(), exe);
    for (const auto& x : s.command_line()) std::printf(" %s", x.c_str());
    std::printf("\n");
  };
  if (c->run_vehicle) line("truck_over_bump", c->vehicle_schema);
  line("ground_response", c->ground_schema);
  line("postprocess", c->post_schema);
}

}  // namespace roadvib::pipeline
