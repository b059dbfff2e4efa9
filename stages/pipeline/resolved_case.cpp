// resolve_case: the whole-run case with every default filled in from the stages' resolved cases.
#include "resolved_case.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <toml++/toml.h>

namespace roadvib::pipeline {

namespace fs = std::filesystem;

namespace {

std::string toml_text(const Value& v) {
  if (auto* d = std::get_if<double>(&v)) {
    if (std::isinf(*d)) return *d > 0 ? "inf" : "-inf";
    std::string t = exact(*d);
    if (t.find_first_of(".eE") == std::string::npos) t += ".0";
    return t;
  }
  if (auto* s = std::get_if<std::string>(&v)) {
    std::string o = "\"";
    for (char c : *s) {
      if (c == '"' || c == '\\') o += '\\';
      o += c;
    }
    return o + "\"";
  }
  return value_text(v);
}

std::optional<Value> node_value(const toml::node& n, ValueType t) {
  switch (t) {
    case ValueType::number:
      if (n.is_number()) return Value(*n.value<double>());
      break;
    case ValueType::integer:
      if (auto x = n.as_integer()) return Value(std::int64_t(x->get()));
      break;
    case ValueType::text:
      if (auto x = n.value_exact<std::string>()) return Value(*x);
      break;
    case ValueType::boolean:
      if (auto x = n.value_exact<bool>()) return Value(*x);
      break;
  }
  return std::nullopt;
}

/// A stage's resolved case (empty when the stage did not run).
toml::table read_stage(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return {};
  try {
    return toml::parse_file(p.string());
  } catch (const toml::parse_error&) {
    return {};
  }
}

/// vehicle/parameters.csv: name,value,unit,status,description -> "name = value  # unit, status" lines.
std::vector<std::string> parameter_defaults(const fs::path& csv) {
  std::vector<std::string> out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; f.size() < 4 && std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() == 4 && f[3] != "user") out.push_back(fmt::format("# {} = {}  ({}, {})", f[0], f[1], f[2], f[3]));
  }
  return out;
}

void write_layers(std::ostream& o, const std::string& section, const std::vector<Layer>& layers) {
  for (const auto& L : layers) {
    o << "\n[[" << section << ".layers]]\n";
    if (!L.name.empty()) o << "name = " << toml_text(L.name) << "\n";
    o << "thickness_m = " << toml_text(L.thickness_m) << "\n";
    if (L.moduli)
      o << "E_Pa = " << toml_text(L.E_Pa) << "\nnu = " << toml_text(L.nu) << "\n";
    else
      o << "cs_m_s = " << toml_text(L.cs_m_s) << "\ncp_m_s = " << toml_text(L.cp_m_s) << "\n";
    o << "rho_kg_m3 = " << toml_text(L.rho_kg_m3) << "\n";
    if (section == "soil") o << "eta = " << toml_text(L.eta) << "\n";
  }
}

}  // namespace

ResolvedCase resolve_case(const RunCase& rc, const std::string& program, const StageDirs& dirs,
                          const std::set<std::string>& no_fill, const SensitivitySpec* sens) {
  ResolvedCase out;
  const std::map<Stage, toml::table> stage = {{Stage::vehicle, read_stage(dirs.vehicle / "resolved_case.toml")},
                                              {Stage::ground, read_stage(dirs.ground / "case.toml")},
                                              {Stage::post, read_stage(dirs.post / "resolved_case.toml")}};
  // Stage options this case does not carry (an option added to a stage since): reported, never dropped silently.
  const std::map<Stage, std::set<std::string>> handled = {
      {Stage::vehicle, {"out", "parameters"}},
      {Stage::ground, {"forces", "mesh", "out", "soil", "road", "receivers_m"}},
      {Stage::post, {"receivers", "out", "distances_m"}}};
  const std::map<Stage, std::string> stage_name = {
      {Stage::vehicle, "truck_over_bump"}, {Stage::ground, "ground_response"}, {Stage::post, "postprocess"}};
  for (const auto& [st, tbl] : stage)
    for (auto&& [k, v] : tbl) {
      const std::string key(k.str());
      bool known = handled.at(st).count(key) > 0;
      for (const auto& s : settings()) known = known || (s.stage == st && s.stage_key == key);
      if (!known) {
        std::ostringstream val;
        v.visit([&](auto&& x) { val << x; });
        out.warnings.push_back(fmt::format("{} option {} = {} is not a key of the whole-run case (it took its default)",
                                           stage_name.at(st), key, val.str()));
      }
    }

  std::ostringstream o;
  o << "# roadvib " << ROADVIB_VERSION << " " << program
    << ": the resolved whole-run case (every default filled in); --case on this file reproduces the run.\n"
    << "# Keys written as comments were left to the stage program's automatic choice.\n";
  for (const auto& w : out.warnings) o << "# warning: " << w << "\n";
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
        o << "roadvib_version = " << toml_text(std::string(ROADVIB_VERSION)) << "\n";
        continue;
      }
      std::optional<Value> v;
      if (rc.has(id)) v = rc.values.at(id);
      if (v && (st.key == "profile_csv" || st.key == "contact_forces_csv")) v = case_path(rc, id).string();
      if (!v && st.stage != Stage::none && !no_fill.count(id))
        if (const auto* n = stage.at(st.stage).get(st.stage_key)) v = node_value(*n, st.type);
      if (v)
        o << st.key << " = " << toml_text(*v) << "\n";
      else
        o << "# " << st.key << " = (automatic)    # " << st.help << "\n";
    }
  };
  emit("");
  emit("vehicle");
  o << "\n[vehicle.parameters]    # model parameters set by the case; the others at their defaults (commented)\n";
  for (const auto& [n, v] : rc.parameters) o << n << " = " << toml_text(v) << "\n";
  for (const auto& l : parameter_defaults(dirs.vehicle / "parameters.csv")) o << l << "\n";
  emit("obstacle");
  emit("road");
  const auto* gsoil = stage.at(Stage::ground).get("soil");
  const auto* groad = stage.at(Stage::ground).get("road");
  if (rc.road_layers)
    write_layers(o, "road", *rc.road_layers);
  else if (groad && groad->is_string())
    write_layers(o, "road", parse_road_text(*groad->value<std::string>()));
  emit("soil");
  if (rc.soil_layers)
    write_layers(o, "soil", *rc.soil_layers);
  else if (gsoil && gsoil->is_string())
    write_layers(o, "soil", parse_soil_text(*gsoil->value<std::string>()));
  emit("ground");
  emit("receivers");
  if (rc.receivers_m)
    o << "distances_m = " << toml_text(*rc.receivers_m) << "\n";
  else if (const auto* r = stage.at(Stage::ground).get("receivers_m"); r && r->is_string())
    o << "distances_m = " << toml_text(*r->value<std::string>()) << "\n";
  emit("post");
  emit("output");
  if (sens) {
    o << "\n[sensitivity]\nsweep_speeds_km_h = [";
    const auto& sp = sens->sweep_speeds_km_h ? *sens->sweep_speeds_km_h : std::vector<double>{};
    for (std::size_t i = 0; i < sp.size(); ++i) o << (i ? ", " : "") << toml_text(sp[i]);
    o << "]\n";
    for (const auto& sc : sens->scenarios ? *sens->scenarios : std::vector<Scenario>{}) {
      o << "\n[[sensitivity.scenarios]]\nname = " << toml_text(sc.name) << "\n";
      if (sc.speed_km_h) o << "speed_km_h = " << toml_text(*sc.speed_km_h) << "\n";
      if (!sc.obstacle.empty()) {
        o << "obstacle = {";
        bool first = true;
        for (const auto& [k, v] : sc.obstacle) o << (first ? " " : ", ") << k << " = " << toml_text(v), first = false;
        o << " }\n";
      }
    }
  }
  out.toml = o.str();
  return out;
}

}  // namespace roadvib::pipeline
