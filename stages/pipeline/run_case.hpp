// The whole-run case of validation and sensitivity: one TOML file with sections [vehicle]
// (+ [vehicle.parameters]), [obstacle], [road] (+ [[road.layers]]), [soil] (+ [[soil.layers]]), [ground],
// [receivers], [post], [output] and [sensitivity], every key with its SI unit in the name. It is translated
// into the options of the three stage programs (truck_over_bump, ground_response, postprocess); the stage
// programs and their own case files are unchanged. Unknown keys and wrong types are InputErrors with the
// file and line; the command line overrides the file (RunCase::set_text).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace roadvib::pipeline {

enum class Stage { none, vehicle, ground, post };
enum class ValueType { number, integer, text, boolean };
using Value = std::variant<double, std::int64_t, std::string, bool>;

/// One scalar key of the case: section.key, its type, and the stage option it becomes (stage_key, snake_case).
struct Setting {
  std::string section, key;
  ValueType type;
  Stage stage;
  std::string stage_key, help;
  std::string id() const { return section.empty() ? key : section + "." + key; }
};

/// Every scalar key of the case, in the order of the resolved file.
const std::vector<Setting>& settings();
/// The setting "section.key", or nullptr.
const Setting* find_setting(const std::string& id);

/// One layer of [[soil.layers]] or [[road.layers]]: thickness (inf: the half-space), and either the wave
/// speeds (cs_m_s, cp_m_s) or the moduli (E_Pa, nu), density, loss factor (soil only).
struct Layer {
  double thickness_m = 0, cs_m_s = 0, cp_m_s = 0, E_Pa = 0, nu = 0, rho_kg_m3 = 0, eta = 0;
  bool moduli = false;  // given as E_Pa, nu (else as cs_m_s, cp_m_s)
  std::string name;
};

/// One scenario of sensitivity: the base case with another obstacle and/or speed.
struct Scenario {
  std::string name;
  std::optional<double> speed_km_h;
  std::map<std::string, Value> obstacle;  // [obstacle] keys that replace the base case's
  std::string origin;                     // "file:line" where it was given
};

struct SensitivitySpec {
  std::optional<std::vector<Scenario>> scenarios;      // unset: the program's default list
  std::optional<std::vector<double>> sweep_speeds_km_h;  // unset: the program's default list
};

class RunCase {
 public:
  /// Reads a case file; throws InputError("section.key", ..., file, line) for an unknown key or a wrong type.
  void read_toml(const std::string& path);
  /// Sets "section.key" from text (the command line), converting it to the key's type. `item` names the
  /// source in errors (e.g. "--fmax-hz").
  void set_text(const std::string& id, const std::string& text, const std::string& item);
  void set(const std::string& id, Value v, const std::string& origin);
  /// Sets the key only if neither the file nor the command line did (a program default).
  void set_default(const std::string& id, Value v);
  bool has(const std::string& id) const { return values.count(id) > 0; }
  /// The value as text in the stage's command-line form (numbers in their shortest exact form).
  std::string text(const std::string& id) const;
  /// "FILE:LINE" or the option that set the key; empty for a default.
  std::string origin(const std::string& id) const;

  std::map<std::string, Value> values;            // section.key -> value; absent: the stage's default
  std::map<std::string, std::string> origins;     // section.key -> where it was set
  std::map<std::string, double> parameters;       // [vehicle.parameters]
  std::map<std::string, std::string> parameter_origins;
  std::optional<std::vector<Layer>> soil_layers, road_layers;  // unset: ground_response's defaults
  std::optional<std::string> receivers_m;         // "0:24" or "0,8,16"
  SensitivitySpec sensitivity;
  std::vector<std::string> ground_extra;          // raw ground_response options (--ground-option; not in the file)
  std::string file;                               // the case file read ("" if none)
};

/// "0.15,5e9,0.35,2300;..." (ground_response's --road) and "h,cs,cp,rho,eta;...;inf,..." (--soil).
std::string road_text(const std::vector<Layer>& layers);
std::string soil_text(const std::vector<Layer>& layers);
/// Their inverses (for the resolved case, read back from the ground stage's case.toml).
std::vector<Layer> parse_road_text(const std::string& text);
std::vector<Layer> parse_soil_text(const std::string& text);

/// Shortest text that reads back to the same double.
std::string exact(double v);
std::string value_text(const Value& v);

}  // namespace roadvib::pipeline
