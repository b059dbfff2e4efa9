// The scalar keys of the whole-run case: those of the three stages' schemas at their whole-run places, and
// the pipeline's own. There is no second table of keys: a key added to a stage's schema is a key of the
// whole-run case (by default in the stage's section).
#include <algorithm>

#include "ground_stage.hpp"
#include "post_stage.hpp"
#include "run_case.hpp"
#include "vehicle_stage.hpp"

namespace roadvib::pipeline {

namespace {

void add_keys(std::vector<Setting>& out, const Schema& s, Stage stage) {
  for (const auto& k : s.keys()) {
    if (k.case_id.empty() || k.structured) continue;
    const auto dot = k.case_id.find('.');
    const std::string section = dot == std::string::npos ? "" : k.case_id.substr(0, dot);
    out.push_back({section, k.case_id.substr(dot == std::string::npos ? 0 : dot + 1), k.type, stage, k.key, k.help, k.path});
  }
}

std::vector<Setting> make_settings() {
  std::vector<Setting> out = {
      {"", "roadvib_version", ValueType::text, Stage::none, "", "version that wrote a resolved case (informative)"},
      {"vehicle", "contact_forces_csv", ValueType::text, Stage::none, "",
       "re-run from this contact_forces.csv instead of running the vehicle step", true},
      {"ground", "route", ValueType::text, Stage::none, "",
       "ground route: box (spectral elements on a box) | hemisphere (curved spectral elements on the mesher's hexahedral "
       "hemisphere: [ground] mesh = a folder of mesh_ground --elements hexahedral, or built into OUT/mesh at the box's "
       "element size and hemisphere_radius_m; the moving-load run)"},
      {"ground", "hemisphere_radius_m", ValueType::number, Stage::none, "",
       "route = hemisphere without a mesh: the sphere's radius, m (0: twice the farthest receiver, as mesh_ground)"},
      {"output", "dir", ValueType::text, Stage::none, "",
       "output directory (written as a whole: a finished run replaces the files of the run before it)", true}};
  stages::VehicleStageCase vc;
  Schema vs("truck_over_bump", "vehicle");
  stages::vehicle_schema(vs, vc);
  stages::GroundCase gc;
  Schema gs("ground_response", "ground");
  stages::ground_schema(gs, gc);
  stages::PostCase pc;
  Schema ps("postprocess", "post");
  stages::post_schema(ps, pc);
  add_keys(out, vs, Stage::vehicle);
  add_keys(out, gs, Stage::ground);
  add_keys(out, ps, Stage::post);
  return out;
}

}  // namespace

const std::vector<Setting>& settings() {
  static const std::vector<Setting> s = make_settings();
  return s;
}

const Setting* find_setting(const std::string& id) {
  const auto& s = settings();
  auto it = std::find_if(s.begin(), s.end(), [&](const Setting& x) { return x.id() == id; });
  return it == s.end() ? nullptr : &*it;
}

}  // namespace roadvib::pipeline
