// The vehicle models this build generated, by name (what `--model NAME` selects): every description found
// in models/ and in the ROADVIB_USER_MODELS folders (cmake/RoadvibModels.cmake writes the table).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "roadvib/vehicle/multibody_model.hpp"

namespace roadvib::models {

/// Names of every generated model, sorted.
std::vector<std::string> model_names();
/// A fresh instance with default parameters; InputError("--model", ...) for an unknown name.
std::unique_ptr<vehicle::MultibodyModel> make_model(const std::string& name);
/// The model's description as its file gives it (it may span several lines); InputError("--model", ...) for
/// an unknown name.
std::string model_description(const std::string& name);

}  // namespace roadvib::models
