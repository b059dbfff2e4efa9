// The registry's table, one entry per generated model: written by CMake (cmake/RoadvibModels.cmake) into
// the build folder as registry_table.cpp from the discovered descriptions; read by registry.cpp only.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "roadvib/vehicle/multibody_model.hpp"

namespace roadvib::models {

struct ModelEntry {
  std::string_view name;         // the generated class's kName (= its description file's name)
  std::string_view description;  // the generated class's kDescription
  std::unique_ptr<vehicle::MultibodyModel> (*make)();
};

/// Every model of the build, sorted by name.
std::span<const ModelEntry> model_table();

}  // namespace roadvib::models
