// resolve_case: the whole-run case with every default filled in from the stage cases as they ran.
#include "resolved_case.hpp"

#include <cmath>
#include <fmt/format.h>
#include <sstream>

#include "registry.hpp"

namespace roadvib::pipeline {

namespace {

void write_layers(std::ostream& o, const std::string& section, const std::vector<Layer>& layers) {
  for (const auto& L : layers) {
    o << "\n[[" << section << ".layers]]\n";
    if (!L.name.empty()) o << "name = " << toml_value(L.name) << "\n";
    o << "thickness_m = " << toml_value(L.thickness_m) << "\n";
    if (L.moduli)
      o << "E_Pa = " << toml_value(L.E_Pa) << "\nnu = " << toml_value(L.nu) << "\n";
    else
      o << "cs_m_s = " << toml_value(L.cs_m_s) << "\ncp_m_s = " << toml_value(L.cp_m_s) << "\n";
    o << "rho_kg_m3 = " << toml_value(L.rho_kg_m3) << "\n";
    if (section == "soil") o << "eta = " << toml_value(L.eta) << "\n";
  }
}

}  // namespace

ResolvedCase resolve_case(const RunCase& rc, const std::string& program, const StageCases& cases,
                          const std::set<std::string>& no_fill, const SensitivitySpec* sens) {
  ResolvedCase out;
  std::ostringstream o;
  o << "# roadvib " << ROADVIB_VERSION << " " << program
    << ": the resolved whole-run case (every default filled in); --case on this file reproduces the run.\n"
    << "# Keys written as comments were left to the stage's automatic choice.\n";
  std::string section = "-";
  auto open = [&](const std::string& s) {
    if (s == section) return;
    section = s;
    if (!s.empty()) o << "\n[" << s << "]\n";
  };
  auto emit = [&](const std::string& s) {
    for (const auto& st : settings()) {
      if (st.section != s) continue;
      open(s);
      const std::string id = st.id();
      if (st.key == "roadvib_version") {
        o << "roadvib_version = " << toml_value(std::string(ROADVIB_VERSION)) << "\n";
        continue;
      }
      std::optional<Value> v;
      if (rc.has(id)) v = rc.values.at(id);
      if (v && st.path) v = case_path(rc, id).string();  // absolute: the case runs the same from any folder
      if (!v && st.stage != Stage::none && !no_fill.count(id)) v = cases.schema(st.stage).value(st.stage_key);
      if (!v && id == "ground.route") v = std::string("box");
      if (v)
        o << st.key << " = " << toml_value(*v) << "\n";
      else
        o << "# " << st.key << " = (automatic)    # " << st.help << "\n";
    }
  };
  emit("");
  emit("vehicle");
  o << "\n[vehicle.parameters]    # model parameters set by the case; the others at their defaults (commented)\n";
  for (const auto& [n, v] : rc.parameters) o << n << " = " << toml_value(v) << "\n";
  for (const auto& p : models::make_model(cases.vehicle.vehicle.model)->parameter_info())
    if (!rc.parameters.count(std::string(p.name)))
      o << fmt::format("# {} = {}  ({}, {})\n", std::string(p.name), exact(p.default_value), std::string(p.unit),
                       std::string(p.status));
  emit("obstacle");
  emit("road");
  write_layers(o, "road", rc.road_layers ? *rc.road_layers : cases.ground.road);
  emit("soil");
  write_layers(o, "soil", rc.soil_layers ? *rc.soil_layers : cases.ground.soil);
  emit("ground");
  emit("receivers");
  o << "distances_m = " << toml_value(rc.receivers_m ? *rc.receivers_m : cases.ground.receivers) << "\n";
  emit("post");
  emit("output");
  if (sens) {
    o << "\n[sensitivity]\nsweep_speeds_km_h = [";
    const auto& sp = sens->sweep_speeds_km_h ? *sens->sweep_speeds_km_h : std::vector<double>{};
    for (std::size_t i = 0; i < sp.size(); ++i) o << (i ? ", " : "") << toml_value(sp[i]);
    o << "]\n";
    for (const auto& sc : sens->scenarios ? *sens->scenarios : std::vector<Scenario>{}) {
      o << "\n[[sensitivity.scenarios]]\nname = " << toml_value(sc.name) << "\n";
      if (sc.speed_km_h) o << "speed_km_h = " << toml_value(*sc.speed_km_h) << "\n";
      if (!sc.obstacle.empty()) {
        o << "obstacle = {";
        bool first = true;
        for (const auto& [k, v] : sc.obstacle) o << (first ? " " : ", ") << k << " = " << toml_value(v), first = false;
        o << " }\n";
      }
    }
  }
  out.toml = o.str();
  return out;
}

}  // namespace roadvib::pipeline
