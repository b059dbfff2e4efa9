// Registry of the generated vehicle models: lookups over the table CMake generates (registry_table.hpp).
#include "registry.hpp"

#include "registry_table.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::models {

namespace {

const ModelEntry& entry(const std::string& name) {
  for (const auto& e : model_table())
    if (name == e.name) return e;
  std::string list;
  for (const auto& e : model_table()) list += (list.empty() ? "" : ", ") + std::string(e.name);
  throw InputError("--model", "unknown model '" + name + "' (known: " + list + "; truck_over_bump --list-models)");
}

}  // namespace

std::vector<std::string> model_names() {
  std::vector<std::string> n;
  for (const auto& e : model_table()) n.emplace_back(e.name);
  return n;
}

std::unique_ptr<vehicle::MultibodyModel> make_model(const std::string& name) { return entry(name).make(); }

std::string model_description(const std::string& name) { return std::string(entry(name).description); }

}  // namespace roadvib::models
