// The models of the registry as the vehicle stage's help texts and `truck_over_bump --list-models` show them.
#pragma once

#include <string>

namespace roadvib::stages {

/// The registry's model names, comma-separated (help texts).
std::string model_names_text();

/// One line per model of the registry: its name, its description shortened to one line, its free and imposed
/// coordinates, and its wheels (the number of tyre elements and each tyre's wheel-centre point; for a planar
/// model, every wheel centre at y = 0 in the design configuration, each tyre stands for two wheels).
std::string model_list();

/// A description on one line of at most `width` characters: its first line, cut at a word with "..." if longer.
std::string one_line(const std::string& text, std::size_t width = 80);

}  // namespace roadvib::stages
