// The whole-run case of validation and sensitivity: one TOML file with sections [vehicle]
// (+ [vehicle.parameters]), [obstacle], [road] (+ [[road.layers]]), [soil] (+ [[soil.layers]]), [ground],
// [receivers], [post], [output] and [sensitivity], every key with its SI unit in the name. Its scalar keys are
// those of the three stages' schemas at their whole-run places (case_settings.cpp); the structured ones
// (layers, receiver distances, model parameters, scenarios) are read here. Unknown keys and wrong types are InputErrors with the
// file and line; the command line overrides the file (RunCase::set_text).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "layer_spec.hpp"
#include "roadvib/common/schema.hpp"

namespace roadvib::pipeline {

enum class Stage { none, vehicle, ground, post };
using ValueType = KeyType;

/// One scalar key of the case: section.key, its type, and the stage option it becomes (stage_key, snake_case).
struct Setting {
  std::string section, key;
  ValueType type;
  Stage stage;
  std::string stage_key, help;
  bool path = false;  // a file or folder: relative in the case file means relative to the case file's folder
  std::string id() const { return section.empty() ? key : section + "." + key; }
};

/// Every scalar key of the case, in the order of the resolved file: the keys of the three stages' schemas
/// at their whole-run places, and the pipeline's own (roadvib_version, vehicle.contact_forces_csv,
/// ground.route, output.dir).
const std::vector<Setting>& settings();
/// The setting "section.key", or nullptr.
const Setting* find_setting(const std::string& id);

/// One layer of [[soil.layers]] or [[road.layers]] (the ground stage's layer specification).
using Layer = stages::LayerSpec;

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
  std::vector<std::string> soil_layer_origins, road_layer_origins;  // "FILE:LINE" of each [[...layers]] table
  std::optional<std::string> receivers_m;         // "0:24" or "0,8,16"
  SensitivitySpec sensitivity;
  std::vector<std::string> ground_extra;          // ground_response options --KEY=VALUE (--ground-option; not in the file)
  std::string file;                               // the case file read ("" if none)
};

}  // namespace roadvib::pipeline
