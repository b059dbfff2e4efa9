// stage_cases: the whole-run case applied to the stages' typed cases; check_case: the checks before a run.
#include "stage_cases.hpp"

#ifdef ROADVIB_HAS_MESHER
#include "roadvib/mesh/hex_hemisphere.hpp"
#endif

#include <cstdlib>
#include <fmt/format.h>
#include <tuple>

#include "registry.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::pipeline {

namespace fs = std::filesystem;

namespace {
/// Every [vehicle.parameters] name is a parameter of the model (case_error with the line otherwise).
void check_parameters(const RunCase& rc);
}  // namespace

StageCases::StageCases() {
  stages::vehicle_schema(vehicle_schema, vehicle);
  stages::ground_schema(ground_schema, ground);
  stages::post_schema(post_schema, post);
}

Schema& StageCases::schema(Stage s) {
  return s == Stage::vehicle ? vehicle_schema : s == Stage::ground ? ground_schema : post_schema;
}

void case_error(const RunCase& rc, const std::string& id, const std::string& message) {
  const std::string o = rc.origin(id);
  const auto colon = o.rfind(':');
  if (colon != std::string::npos && colon + 1 < o.size() && o.find_first_not_of("0123456789", colon + 1) == std::string::npos)
    throw InputError(id, message, o.substr(0, colon), std::atoi(o.c_str() + colon + 1));
  throw InputError(o.empty() ? id : o, message);  // set on the command line: name the option
}

fs::path case_relative_path(const RunCase& rc, const std::string& id) {
  fs::path p = rc.text(id);
  if (p.empty() || p.is_absolute()) return p;
  if (!rc.file.empty() && rc.origin(id).rfind(rc.file + ":", 0) == 0) p = fs::path(rc.file).parent_path() / p;
  return p.lexically_normal();
}

fs::path case_path(const RunCase& rc, const std::string& id) {
  const fs::path p = case_relative_path(rc, id);
  return p.empty() ? p : fs::absolute(p).lexically_normal();
}

InputError located(const RunCase& rc, const StageCases& c, Stage st, const InputError& e) {
  if (!e.file().empty()) return e;
  if (st == Stage::ground) {
    // A layer of [[soil.layers]] / [[road.layers]]: named with the line of its table.
    for (const auto& [flag, id, origins] : {std::tuple{"--soil layer ", "soil.layers ", &rc.soil_layer_origins},
                                            std::tuple{"--road layer ", "road.layers ", &rc.road_layer_origins}}) {
      if (e.item().rfind(flag, 0) != 0) continue;
      const std::string n = e.item().substr(std::string(flag).size());
      const auto k = std::size_t(std::atoi(n.c_str()));
      std::string file;
      int line = 0;
      if (k >= 1 && k <= origins->size() && split_origin((*origins)[k - 1], file, line))
        return InputError(id + n, message_of(e), file, line);
    }
  }
  return c.schema(st).located(e, true);
}

std::unique_ptr<StageCases> stage_cases(const RunCase& rc, const StageDirs& dirs) {
  auto c = std::make_unique<StageCases>();
  for (const auto& s : settings()) {
    if (s.stage == Stage::none || !rc.has(s.id())) continue;
    Value v = rc.values.at(s.id());
    if (s.path) v = case_path(rc, s.id()).string();
    const std::string origin = rc.origin(s.id());
    try {
      c->schema(s.stage).set(s.stage_key, v, origin.empty() ? s.id() : origin);
    } catch (const InputError& e) {
      case_error(rc, s.id(), e.what());
    }
  }
  auto& vc = c->vehicle.vehicle;
  vc.parameters = rc.parameters;
  for (const auto& [name, o] : rc.parameter_origins) c->origin["parameters." + name] = o;
  if (rc.soil_layers) c->ground.soil = *rc.soil_layers;
  if (rc.road_layers) c->ground.road = *rc.road_layers;
  if (rc.receivers_m) c->ground_schema.set_text("receivers_m", *rc.receivers_m, rc.origin("receivers.distances_m"));
  for (const auto& raw : rc.ground_extra) {
    // --ground-option=--KEY=VALUE (or KEY=VALUE): any key of the ground stage.
    std::string t = raw.rfind("--", 0) == 0 ? raw.substr(2) : raw;
    const auto eq = t.find('=');
    std::string key = t.substr(0, eq);
    for (auto& ch : key)
      if (ch == '-') ch = '_';
    const auto* k = c->ground_schema.find(key);
    if (!k) throw InputError("--ground-option " + raw, "ground_response has no option " + flag_of(key));
    if (eq == std::string::npos && k->type != KeyType::boolean)
      throw InputError("--ground-option " + raw, "expected " + flag_of(key) + "=VALUE");
    c->ground_schema.set_text(key, eq == std::string::npos ? "true" : t.substr(eq + 1), "--ground-option=" + flag_of(key));
  }
  c->vehicle.out = dirs.vehicle.string();
  c->run_vehicle = !rc.has("vehicle.contact_forces_csv");
  c->forces_csv = c->run_vehicle ? dirs.vehicle / "contact_forces.csv" : case_path(rc, "vehicle.contact_forces_csv");
  c->ground.forces = c->forces_csv.string();
  c->ground.resume_strict = false;  // the job's finished runs have removed their checkpoints
  c->ground.out = dirs.ground.string();
  c->post.receivers = (dirs.ground / "receivers.csv").string();
  c->post.out = dirs.post.string();
  if (rc.has("ground.route") && rc.text("ground.route") == "hemisphere") {
    // The hemisphere takes the moving loads directly; a mesh is built unless the case names one.
    if (c->ground.method == "green" && !rc.origin("ground.method").empty())
      case_error(rc, "ground.method", "the hemisphere route runs the moving loads directly: give method = \"direct\" or "
                                      "route = \"box\" for the Green's functions");
    c->ground.method = "direct";
    if (rc.has("ground.hemisphere_radius_m")) c->hemisphere_radius_m = std::stod(rc.text("ground.hemisphere_radius_m"));
    if (c->ground.mesh.empty()) c->build_mesh = true, c->ground.mesh = (dirs.ground.parent_path() / "mesh").string();
  }
  return c;
}

#ifdef ROADVIB_HAS_MESHER
namespace {

mesh::HexHemisphereSpec hemisphere_spec(const stages::GroundCase& g, double radius_m) {
  mesh::GroundMeshSpec ms;
  ms.layer_depths_m.clear();
  double depth = 0;
  for (std::size_t i = 0; i + 1 < g.soil.size(); ++i) ms.layer_depths_m.push_back(depth += g.soil[i].thickness_m);
  ms.soil_layer_names.assign(g.soil.size(), "soil");
  ms.road = !g.road.empty();
  ms.road_layer_thickness_m.clear(), ms.road_layer_names.clear();
  for (const auto& l : g.road) ms.road_layer_thickness_m.push_back(l.thickness_m), ms.road_layer_names.push_back(l.name);
  ms.road_width_m = g.road_width, ms.road_axis_y_m = g.road_axis;
  double far = 0;
  for (double d : stages::parse_distances(g.receivers, "--receivers-m")) far = std::max(far, std::abs(d));
  ms.receiver_max_distance_m = std::max(far, 1.0);  // radius 0: twice this
  const double size = g.size > 0 ? g.size : g.order * g.soil.front().shear_speed() / g.fmax / g.ppw;  // the box's
  mesh::HexHemisphereSpec spec;
  try {
    spec = mesh::resolved(mesh::hex_spec_from(mesh::resolved(ms), radius_m, size));
  } catch (const std::invalid_argument& e) {
    throw InputError("ground.hemisphere_radius_m", e.what());
  }
  return spec;
}

}  // namespace
#endif

void check_hemisphere_mesh(const stages::GroundCase& g, double radius_m) {
#ifdef ROADVIB_HAS_MESHER
  (void)hemisphere_spec(g, radius_m);
#else
  (void)g, (void)radius_m;
  throw InputError("ground.route", "this build has no mesher (ROADVIB_BUILD_MESHER=OFF): route = \"hemisphere\" is not available");
#endif
}

void build_hemisphere_mesh(const stages::GroundCase& g, double radius_m, const std::filesystem::path& dir) {
  check_hemisphere_mesh(g, radius_m);
#ifdef ROADVIB_HAS_MESHER
  std::filesystem::create_directories(dir);
  mesh::write_hex_json(dir / "hex_mesh.json", mesh::build_hex_hemisphere(hemisphere_spec(g, radius_m)));
#else
  (void)dir;
#endif
}

void check_case(const RunCase& rc) {
  if (rc.has("ground.route") && rc.text("ground.route") != "box" && rc.text("ground.route") != "hemisphere")
    case_error(rc, "ground.route", "expected \"box\" or \"hemisphere\", got '" + rc.text("ground.route") + "'");
  if (rc.has("ground.hemisphere_radius_m") && !(std::stod(rc.text("ground.hemisphere_radius_m")) > 0))
    case_error(rc, "ground.hemisphere_radius_m", "must be > 0");
  for (const char* id : {"vehicle.contact_forces_csv", "obstacle.profile_csv"}) {
    if (!rc.has(id) || rc.text(id).empty()) continue;
    const fs::path p = case_path(rc, id);
    std::error_code ec;
    if (fs::is_directory(p, ec)) case_error(rc, id, "'" + p.string() + "' is a directory, expected a CSV file");
    if (!fs::is_regular_file(p, ec)) case_error(rc, id, "no such file '" + p.string() + "'");
  }
  if (!rc.parameters.empty()) check_parameters(rc);
  // Every stage's own checks of its case, before the first stage runs (the folders are placeholders).
  const auto c = stage_cases(rc, {"DIR/vehicle", "DIR/ground", "DIR/post"});
  try {
    if (c->run_vehicle) stages::check_vehicle_case(c->vehicle, c->origin);
  } catch (const InputError& e) {
    throw located(rc, *c, Stage::vehicle, e);
  }
  try {
    stages::check_ground_case(c->ground);
    if (c->build_mesh) check_hemisphere_mesh(c->ground, c->hemisphere_radius_m);
  } catch (const InputError& e) {
    throw located(rc, *c, Stage::ground, e);
  }
  try {
    // receivers.csv samples every output_dt_s rounded to whole steps: every 2/3 of it at the finest.
    stages::check_post_case(c->post, c->ground.output_dt > 0 ? 1.5 / c->ground.output_dt : 0.0);
  } catch (const InputError& e) {
    throw located(rc, *c, Stage::post, e);
  }
}

namespace {

void check_parameters(const RunCase& rc) {
  const std::string model = rc.has("vehicle.model") ? rc.text("vehicle.model") : stages::VehicleStageCase().vehicle.model;
  std::unique_ptr<vehicle::MultibodyModel> m;
  try {
    m = models::make_model(model);
  } catch (const std::exception& e) {
    case_error(rc, "vehicle.model", e.what());
  }
  for (const auto& [name, v] : rc.parameters) {
    (void)v;
    if (m->parameter_index(name) >= 0) continue;
    RunCase tmp;
    tmp.file = rc.file;
    tmp.origins["vehicle.parameters." + name] =
        rc.parameter_origins.count(name) ? rc.parameter_origins.at(name) : std::string("--param");
    case_error(tmp, "vehicle.parameters." + name,
               fmt::format("'{}' is not a parameter of the model {} (truck_over_bump --list-params --model {})", name,
                           model, model));
  }
}

}  // namespace

}  // namespace roadvib::pipeline
