// Layer specifications: text forms and the elastic conversions.
#include "layer_spec.hpp"

#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/common/schema.hpp"
#include "roadvib/ground/layer_text.hpp"

namespace roadvib::stages {

double LayerSpec::shear_speed() const { return moduli ? std::sqrt(E_Pa / (2 * (1 + nu)) / rho_kg_m3) : cs_m_s; }
double LayerSpec::compression_speed() const {
  return moduli ? std::sqrt(E_Pa * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho_kg_m3) : cp_m_s;
}
double LayerSpec::poisson_ratio() const {
  if (moduli) return nu;
  const double a = cp_m_s * cp_m_s, b = cs_m_s * cs_m_s;
  return (a - 2 * b) / (2 * (a - b));
}
double LayerSpec::young_modulus() const {
  return moduli ? E_Pa : 2 * rho_kg_m3 * cs_m_s * cs_m_s * (1 + poisson_ratio());
}

namespace {

const ground::LayerColumns kSoil{{"thickness_m", "cs_m_s", "cp_m_s", "rho_kg_m3", "loss_factor"},
                                 {"thickness", "cs", "cp", "rho", "loss factor"}, true};
const ground::LayerColumns kRoad{{"thickness_m", "E_Pa", "nu", "rho_kg_m3"}, {"thickness", "E", "nu", "rho"}, false};

}  // namespace

std::vector<LayerSpec> parse_soil_layers(const std::string& text, const std::string& item) {
  const auto rows = ground::parse_layer_rows(text, item, kSoil);
  std::vector<LayerSpec> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& f = rows[i].fields;
    LayerSpec L;
    L.thickness_m = rows[i].thickness_m, L.cs_m_s = f[0], L.cp_m_s = f[1], L.rho_kg_m3 = f[2], L.eta = f[3];
    require(L.eta >= 0, fmt::format("{} layer {}", item, i + 1), "the loss factor must not be negative");
    L.name = i + 1 == rows.size() ? "soil_halfspace" : fmt::format("soil_layer_{}", i + 1);
    out.push_back(L);
  }
  return out;
}

std::vector<LayerSpec> parse_road_layers(const std::string& text, const std::string& item) {
  static const char* names[] = {"road_asphalt", "road_base", "road_subbase"};
  std::vector<LayerSpec> out;
  if (text.find_first_not_of(" \t") == std::string::npos) return out;  // no road
  const auto rows = ground::parse_layer_rows(text, item, kRoad);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& f = rows[i].fields;
    LayerSpec L;
    L.moduli = true;
    L.thickness_m = rows[i].thickness_m, L.E_Pa = f[0], L.nu = f[1], L.rho_kg_m3 = f[2];
    L.name = i < 3 ? names[i] : fmt::format("road_layer_{}", i + 1);
    out.push_back(L);
  }
  return out;
}

std::string soil_layers_text(const std::vector<LayerSpec>& layers) {
  std::vector<ground::LayerRow> rows;
  for (const auto& L : layers)
    rows.push_back({L.thickness_m, {L.shear_speed(), L.compression_speed(), L.rho_kg_m3, L.eta}});
  return ground::format_layer_rows(rows);
}

std::string road_layers_text(const std::vector<LayerSpec>& layers) {
  std::vector<ground::LayerRow> rows;
  for (const auto& L : layers) rows.push_back({L.thickness_m, {L.young_modulus(), L.poisson_ratio(), L.rho_kg_m3}});
  return ground::format_layer_rows(rows);
}

}  // namespace roadvib::stages
