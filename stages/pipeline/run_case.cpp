// Reading the whole-run case (TOML, toml++) with file:line errors and command-line overrides.
#include "run_case.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <toml++/toml.h>

#include "roadvib/common/error.hpp"

namespace roadvib::pipeline {

namespace {

const std::vector<std::string> kSections = {"vehicle", "obstacle", "road", "soil", "ground",
                                            "receivers", "post", "output", "sensitivity"};
// Keys of a section that are not scalar settings (handled by hand below).
const std::map<std::string, std::vector<std::string>> kStructured = {
    {"vehicle", {"parameters"}}, {"road", {"layers"}}, {"soil", {"layers"}},
    {"receivers", {"distances_m"}}, {"sensitivity", {"scenarios", "sweep_speeds_km_h"}}};

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

/// The keys known in a section (scalar and structured).
std::vector<std::string> keys_of(const std::string& section) {
  std::vector<std::string> k;
  for (const auto& s : settings())
    if (s.section == section) k.push_back(s.key);
  if (auto it = kStructured.find(section); it != kStructured.end()) k.insert(k.end(), it->second.begin(), it->second.end());
  if (section.empty()) k.insert(k.end(), kSections.begin(), kSections.end());
  return k;
}

[[noreturn]] void unknown_key(const std::string& section, const std::string& key, const std::string& file, int line) {
  std::string best;
  std::size_t bd = 4;
  for (const auto& k : keys_of(section))
    if (auto d = edit_distance(k, key); d < bd) bd = d, best = k;
  const std::string where = section.empty() ? "at the top level" : "in [" + section + "]";
  throw InputError(section.empty() ? key : section + "." + key,
                   "unknown key " + where + (best.empty() ? "" : " (did you mean '" + best + "'?)"), file, line);
}

/// Reads a node as the setting's type; throws with file:line for a wrong type or a non-finite number.
Value read_value(const Setting& s, const toml::node& n, const std::string& item, const std::string& file) {
  return read_toml_value(&n, s.type, item, file);
}

double number_of(const toml::node& n, const std::string& item, const std::string& file, bool allow_inf = false) {
  if (!n.is_number()) throw InputError(item, "expected a number", file, line_of(n));
  const double v = *n.value<double>();
  if (std::isnan(v) || (!allow_inf && std::isinf(v))) throw InputError(item, "expected a finite number", file, line_of(n));
  return v;
}

/// [[soil.layers]] / [[road.layers]].
std::vector<Layer> read_layers(const toml::node& node, const std::string& section, const std::string& file) {
  const std::string item0 = section + ".layers";
  const auto* arr = node.as_array();
  if (!arr) throw InputError(item0, "expected an array of tables [[" + item0 + "]]", file, line_of(node));
  const bool soil = section == "soil";
  std::vector<Layer> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto& ln = (*arr)[i];
    const std::string item = fmt::format("{} {}", item0, i + 1);
    const auto* t = ln.as_table();
    if (!t) throw InputError(item, "expected a table", file, line_of(ln));
    Layer L;
    std::map<std::string, bool> seen;
    std::map<std::string, int> lines;
    for (auto&& [k, v] : *t) {
      const std::string key(k.str());
      const std::string it = item + "." + key;
      seen[key] = true;
      lines[key] = line_of(v);
      if (key == "name") {
        if (!v.is_string()) throw InputError(it, "expected a string", file, line_of(v));
        L.name = *v.value<std::string>();
      } else if (key == "thickness_m") {
        L.thickness_m = number_of(v, it, file, true);
      } else if (key == "cs_m_s") {
        L.cs_m_s = number_of(v, it, file);
      } else if (key == "cp_m_s") {
        L.cp_m_s = number_of(v, it, file);
      } else if (key == "E_Pa") {
        L.E_Pa = number_of(v, it, file);
      } else if (key == "nu") {
        L.nu = number_of(v, it, file);
      } else if (key == "rho_kg_m3") {
        L.rho_kg_m3 = number_of(v, it, file);
      } else if (key == "eta" && soil) {
        L.eta = number_of(v, it, file);
      } else {
        const std::vector<std::string> known = {"name", "thickness_m", "cs_m_s", "cp_m_s", "E_Pa", "nu", "rho_kg_m3", "eta"};
        std::string best;
        std::size_t bd = 4;
        for (const auto& kk : known)
          if (auto d = edit_distance(kk, key); d < bd) bd = d, best = kk;
        throw InputError(it, key == "eta" ? "the road layers are undamped in the ground step (no eta)"
                                          : "unknown key" + (best.empty() ? "" : " (did you mean '" + best + "'?)"),
                         file, line_of(v));
      }
    }
    const int line = line_of(ln);
    const bool speeds = seen["cs_m_s"] || seen["cp_m_s"], moduli = seen["E_Pa"] || seen["nu"];
    if (speeds == moduli || (speeds && !(seen["cs_m_s"] && seen["cp_m_s"])) || (moduli && !(seen["E_Pa"] && seen["nu"])))
      throw InputError(item, "give either cs_m_s and cp_m_s, or E_Pa and nu", file, line);
    if (!seen["thickness_m"]) throw InputError(item, "thickness_m is required (inf: the half-space)", file, line);
    if (!seen["rho_kg_m3"]) throw InputError(item, "rho_kg_m3 is required", file, line);
    if (soil && !seen["eta"]) throw InputError(item, "eta (loss factor) is required", file, line);
    const bool last = i + 1 == arr->size();
    if (soil && last && !std::isinf(L.thickness_m))
      throw InputError(item, "the last soil layer is the half-space: thickness_m = inf", file, line);
    if ((!soil || !last) && !(std::isfinite(L.thickness_m) && L.thickness_m > 0))
      throw InputError(item, "thickness_m must be positive and finite", file, line);
    L.moduli = moduli;
    // The ground model's physics, with the line of the key at fault (the ground stage checks the same).
    stages::check_layer(L, soil, [&](const std::string& field, const std::string& message) {
      throw InputError(item + "." + field, message, file, lines.count(field) ? lines[field] : line);
    });
    out.push_back(L);
  }
  if (soil && out.empty()) throw InputError(item0, "at least the half-space", file, line_of(node));
  return out;
}

/// [sensitivity]: sweep_speeds_km_h = [...] and [[sensitivity.scenarios]] (name, speed_km_h, obstacle = {...}).
void read_sensitivity(const toml::table& t, SensitivitySpec& s, const std::string& file) {
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    if (key == "sweep_speeds_km_h") {
      const auto* a = v.as_array();
      if (!a) throw InputError("sensitivity.sweep_speeds_km_h", "expected an array of numbers", file, line_of(v));
      std::vector<double> sp;
      for (const auto& e : *a) sp.push_back(number_of(e, "sensitivity.sweep_speeds_km_h", file));
      for (double x : sp)
        if (x <= 0) throw InputError("sensitivity.sweep_speeds_km_h", "speeds must be positive", file, line_of(v));
      s.sweep_speeds_km_h = sp;
    } else if (key == "scenarios") {
      const auto* a = v.as_array();
      if (!a) throw InputError("sensitivity.scenarios", "expected [[sensitivity.scenarios]] tables", file, line_of(v));
      std::vector<Scenario> list;
      for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string item = fmt::format("sensitivity.scenarios {}", i + 1);
        const auto* st = (*a)[i].as_table();
        if (!st) throw InputError(item, "expected a table", file, line_of((*a)[i]));
        Scenario sc;
        sc.origin = fmt::format("{}:{}", file, line_of((*a)[i]));
        for (auto&& [sk, sv] : *st) {
          const std::string skey(sk.str());
          if (skey == "name") {
            if (!sv.is_string()) throw InputError(item + ".name", "expected a string", file, line_of(sv));
            sc.name = *sv.value<std::string>();
          } else if (skey == "speed_km_h") {
            sc.speed_km_h = number_of(sv, item + ".speed_km_h", file);
          } else if (skey == "obstacle") {
            const auto* ot = sv.as_table();
            if (!ot) throw InputError(item + ".obstacle", "expected a table {type = ..., height_m = ...}", file, line_of(sv));
            for (auto&& [ok, ov] : *ot) {
              const std::string okey(ok.str());
              const Setting* st2 = find_setting("obstacle." + okey);
              if (!st2) unknown_key("obstacle", okey, file, line_of(ov));
              sc.obstacle[okey] = read_value(*st2, ov, item + ".obstacle." + okey, file);
            }
          } else {
            throw InputError(item + "." + skey, "unknown key (name, speed_km_h, obstacle)", file, line_of(sv));
          }
        }
        const int line = line_of((*a)[i]);
        if (sc.name.empty()) throw InputError(item, "name is required", file, line);
        if (sc.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
          throw InputError(item + ".name", "use lower-case letters, digits and '_' (it names a folder and CSV columns)",
                           file, line);
        if (sc.speed_km_h && *sc.speed_km_h <= 0) throw InputError(item + ".speed_km_h", "must be positive", file, line);
        list.push_back(sc);
      }
      s.scenarios = list;
    } else {
      unknown_key("sensitivity", key, file, line_of(v));
    }
  }
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string o;
  for (std::size_t i = 0; i < parts.size(); ++i) o += (i ? sep : "") + parts[i];
  return o;
}

}  // namespace

void RunCase::read_toml(const std::string& path) {
  file = path;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("--case", "is a directory, expected a TOML case file", path);
  toml::table tbl;
  try {
    tbl = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError("case file", std::string(e.description()), path, static_cast<int>(e.source().begin.line));
  }
  auto scalar = [&](const std::string& section, const std::string& key, const toml::node& n) {
    const Setting* s = find_setting(section.empty() ? key : section + "." + key);
    if (!s) unknown_key(section, key, path, line_of(n));
    if (s->key == "roadvib_version") return;  // informative only
    const std::string id = s->id();
    values[id] = read_value(*s, n, id, path);
    origins[id] = fmt::format("{}:{}", path, line_of(n));
  };
  for (auto&& [k, node] : tbl) {
    const std::string sec(k.str());
    const auto* t = node.as_table();
    if (!t || std::find(kSections.begin(), kSections.end(), sec) == kSections.end()) {
      if (t) unknown_key("", sec, path, line_of(node));
      scalar("", sec, node);
      continue;
    }
    if (sec == "sensitivity") {
      read_sensitivity(*t, sensitivity, path);
      continue;
    }
    for (auto&& [kk, n] : *t) {
      const std::string key(kk.str());
      if (sec == "vehicle" && key == "parameters") {
        const auto* pt = n.as_table();
        if (!pt) throw InputError("vehicle.parameters", "expected a table [vehicle.parameters]", path, line_of(n));
        for (auto&& [pk, pv] : *pt) {
          const std::string name(pk.str());
          parameters[name] = number_of(pv, "vehicle.parameters." + name, path);
          parameter_origins[name] = fmt::format("{}:{}", path, line_of(pv));
        }
      } else if ((sec == "road" || sec == "soil") && key == "layers") {
        (sec == "road" ? road_layers : soil_layers) = read_layers(n, sec, path);
        auto& o = sec == "road" ? road_layer_origins : soil_layer_origins;
        o.clear();
        if (const auto* a = n.as_array())
          for (const auto& ln : *a) o.push_back(fmt::format("{}:{}", path, line_of(ln)));
      } else if (sec == "receivers" && key == "distances_m") {
        if (n.is_string()) {
          receivers_m = *n.value<std::string>();
        } else if (const auto* a = n.as_array()) {
          std::vector<std::string> d;
          for (const auto& e : *a) d.push_back(exact(number_of(e, "receivers.distances_m", path)));
          if (d.empty()) throw InputError("receivers.distances_m", "at least one receiver", path, line_of(n));
          receivers_m = join(d, ",");
        } else {
          throw InputError("receivers.distances_m", "expected an array of distances or a range string \"0:24\"", path,
                           line_of(n));
        }
        origins["receivers.distances_m"] = fmt::format("{}:{}", path, line_of(n));
      } else {
        scalar(sec, key, n);
      }
    }
  }
}

void RunCase::set(const std::string& id, Value v, const std::string& from) {
  values[id] = std::move(v);
  origins[id] = from;
}

void RunCase::set_default(const std::string& id, Value v) {
  if (!has(id)) values[id] = std::move(v);
}

void RunCase::set_text(const std::string& id, const std::string& text, const std::string& item) {
  if (id == "receivers.distances_m") {
    receivers_m = text, origins[id] = item;
    return;
  }
  const Setting* s = find_setting(id);
  if (!s) throw InputError(item, "unknown case key '" + id + "'");
  switch (s->type) {
    case ValueType::number: {
      const double v = parse_number(text, item);
      if (!std::isfinite(v)) throw InputError(item, "expected a finite number");
      set(id, v, item);
      break;
    }
    case ValueType::integer: {
      std::int64_t v = 0;
      auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || p != text.data() + text.size()) throw InputError(item, "expected an integer, got '" + text + "'");
      set(id, v, item);
      break;
    }
    case ValueType::text: set(id, text, item); break;
    case ValueType::boolean:
      if (text != "true" && text != "false") throw InputError(item, "expected true or false, got '" + text + "'");
      set(id, text == "true", item);
      break;
  }
}

std::string RunCase::text(const std::string& id) const {
  auto it = values.find(id);
  return it == values.end() ? std::string() : value_text(it->second);
}

std::string RunCase::origin(const std::string& id) const {
  auto it = origins.find(id);
  return it == origins.end() ? std::string() : it->second;
}

}  // namespace roadvib::pipeline
