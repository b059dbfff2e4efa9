// Layer lists as option text (see layer_text.hpp).
#include "roadvib/ground/layer_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "roadvib/common/error.hpp"

namespace roadvib::ground {

std::vector<std::string> split(const std::string& s, char sep, bool skip_empty) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, sep);)
    if (!skip_empty || !part.empty()) out.push_back(part);
  return out;
}

double number(const std::string& text, const std::string& item) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (text.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw InputError(item, "not a number: '" + text + "'");
  }
}

double absorbing_layer_thickness(const std::string& text, const std::string& option, double automatic_m) {
  if (text == "auto") return automatic_m;
  if (text == "none") return 0;
  const std::string expected = "expected a thickness >= 0 m, auto or none, got '" + text + "'";
  double v = 0;
  try {
    v = number(text, option);
  } catch (const InputError&) {
    throw InputError(option, expected);
  }
  if (!(v >= 0) || !std::isfinite(v)) throw InputError(option, expected);
  return v;
}

namespace {
std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}
}  // namespace

std::vector<LayerRow> parse_layer_rows(const std::string& text, const std::string& option, const LayerColumns& cols) {
  std::vector<LayerRow> out;
  const auto parts = split(text, ';');
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string item = fmt::format("{} layer {}", option, i + 1);
    const auto f = split(parts[i], ',');
    require(f.size() == cols.names.size(), item, "expected " + join(cols.names, ","));
    LayerRow row;
    if (cols.halfspace_last && i + 1 == parts.size()) {
      require(f[0] == "inf", item, "the last layer is the half-space: its thickness must read 'inf'");
      row.thickness_m = std::numeric_limits<double>::infinity();
    } else {
      row.thickness_m = number(f[0], item + " " + cols.items[0]);
      require(std::isfinite(row.thickness_m) && row.thickness_m > 0, item,
              fmt::format("thickness must be positive, got {:g} m", row.thickness_m));
    }
    for (std::size_t k = 1; k < f.size(); ++k) row.fields.push_back(number(f[k], item + " " + cols.items[k]));
    out.push_back(std::move(row));
  }
  return out;
}

std::string format_layer_rows(const std::vector<LayerRow>& rows) {
  std::vector<std::string> parts;
  for (const auto& r : rows) {
    std::vector<std::string> f{std::isinf(r.thickness_m) ? std::string("inf") : fmt::format("{}", r.thickness_m)};
    for (double v : r.fields) f.push_back(fmt::format("{}", v));
    parts.push_back(join(f, ","));
  }
  return join(parts, ";");
}

std::vector<Layer> parse_soil_layers(const std::string& text, double eta_frequency_hz, const std::string& option) {
  static const LayerColumns cols{{"thickness_m", "cs_m_s", "cp_m_s", "rho_kg_m3", "loss_factor"},
                                 {"thickness", "cs", "cp", "rho", "loss factor"},
                                 true};
  const auto rows = parse_layer_rows(text, option, cols);
  require(!rows.empty(), option, "at least the half-space");
  std::vector<Layer> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string item = fmt::format("{} layer {}", option, i + 1);
    const auto& f = rows[i].fields;
    require(f[3] >= 0, item, "the loss factor must not be negative");
    const std::string name = i + 1 == rows.size() ? "soil_halfspace" : fmt::format("soil_layer_{}", i + 1);
    const double beta = fem::Material::beta_from_loss_factor(f[3], eta_frequency_hz);
    out.push_back({rows[i].thickness_m, fem::Material::from_speeds(name, f[0], f[1], f[2], beta, item)});
  }
  return out;
}

std::vector<Layer> parse_road_layers(const std::string& text, const std::string& option) {
  static const LayerColumns cols{{"thickness_m", "E_Pa", "nu", "rho_kg_m3"}, {"thickness", "E", "nu", "rho"}, false};
  static const char* names[] = {"road_asphalt", "road_base", "road_subbase"};
  const auto rows = parse_layer_rows(text, option, cols);
  std::vector<Layer> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& f = rows[i].fields;
    const std::string name = i < 3 ? names[i] : fmt::format("road_layer_{}", i + 1);
    out.push_back({rows[i].thickness_m,
                   fem::Material::from_moduli(name, f[0], f[1], f[2], 0.0, fmt::format("{} layer {}", option, i + 1))});
  }
  return out;
}

std::vector<Layer> parse_speed_layers(const std::string& text, const std::string& betas, const std::string& option,
                                      const std::string& beta_option) {
  static const LayerColumns cols{{"thickness_m", "cs_m_s", "cp_m_s", "rho_kg_m3"}, {"thickness", "cs", "cp", "rho"}, true};
  const auto b = betas.empty() ? std::vector<std::string>{} : split(betas, ',');
  const std::size_t n = split(text, ';').size();
  require(b.empty() || b.size() == n, beta_option, fmt::format("needs {} values, one per layer", n));
  const auto rows = parse_layer_rows(text, option, cols);
  std::vector<Layer> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double beta = b.empty() ? 0.0 : number(b[i], beta_option);
    require(beta >= 0, beta_option, "must not be negative");
    const auto& f = rows[i].fields;
    out.push_back({rows[i].thickness_m, fem::Material::from_speeds(fmt::format("layer_{}", i + 1), f[0], f[1], f[2], beta,
                                                                   fmt::format("{} layer {}", option, i + 1))});
  }
  return out;
}

}  // namespace roadvib::ground
