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

void check_layer(const LayerSpec& L, bool soil, const LayerFault& fault) {
  if (!(L.rho_kg_m3 > 0)) fault("rho_kg_m3", fmt::format("density must be > 0, got {:g} kg/m^3", L.rho_kg_m3));
  if (L.moduli) {
    if (!(L.E_Pa > 0)) fault("E_Pa", fmt::format("Young's modulus must be > 0, got {:g} Pa", L.E_Pa));
    if (!(L.nu >= 0 && L.nu < 0.5))
      fault("nu", fmt::format("Poisson's ratio must be in [0, 0.5), got {:g}{}", L.nu,
                              L.nu == 0.5 ? " (0.5 is incompressible: no finite compression wave speed)" : ""));
  } else {
    if (!(L.cs_m_s > 0)) fault("cs_m_s", fmt::format("the shear wave speed must be > 0, got {:g} m/s", L.cs_m_s));
    if (!(L.cp_m_s > 0)) fault("cp_m_s", fmt::format("the compression wave speed must be > 0, got {:g} m/s", L.cp_m_s));
    // As fem::Material::from_speeds: nu = (r2 - 2) / (2 (r2 - 1)) with r2 = (Cp / Cs)^2.
    const double r2 = (L.cp_m_s * L.cp_m_s) / (L.cs_m_s * L.cs_m_s);
    const double nu = (r2 - 2) / (2 * (r2 - 1));
    if (!(r2 > 1) || !(nu >= 0 && nu < 0.5))
      fault("cp_m_s", fmt::format("Cs = {:g} m/s and Cp = {:g} m/s give a Poisson ratio outside [0, 0.5): Cp must be at "
                                  "least sqrt(2) Cs = {:.4g} m/s",
                                  L.cs_m_s, L.cp_m_s, std::sqrt(2.0) * L.cs_m_s));
  }
  if (soil && !(L.eta >= 0)) fault("eta", fmt::format("the loss factor must not be negative, got {:g}", L.eta));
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
