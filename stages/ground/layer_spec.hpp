// A soil or road layer as a user gives it (thickness, wave speeds or moduli, density, loss factor), its
// text form "h,cs,cp,rho,eta;...;inf,..." (soil) / "h,E,nu,rho;..." (road, top first) on the command line
// and in the stage's case file, and the conversions between speeds and moduli of isotropic elasticity.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace roadvib::stages {

struct LayerSpec {
  std::string name;
  double thickness_m = 0;  // inf: the half-space (the last soil layer)
  double cs_m_s = 0, cp_m_s = 0, E_Pa = 0, nu = 0, rho_kg_m3 = 0, eta = 0;
  bool moduli = false;  // given as E_Pa, nu (else as cs_m_s, cp_m_s)
  /// The other pair from the one given: G = rho cs^2, M = rho cp^2 = E (1 - nu) / ((1 + nu)(1 - 2 nu)),
  /// E = 2 G (1 + nu), nu = (cp^2 - 2 cs^2) / (2 (cp^2 - cs^2)).
  double shear_speed() const;
  double compression_speed() const;
  double young_modulus() const;
  double poisson_ratio() const;
};

/// Receives a layer's fault: the field at fault ("rho_kg_m3", "E_Pa", "nu", "cs_m_s", "cp_m_s", "eta") and what
/// was expected; it throws.
using LayerFault = std::function<void(const std::string& field, const std::string& message)>;

/// The physics of one layer, as the ground model takes it: density > 0; as moduli E > 0 and a Poisson ratio in
/// [0, 0.5); as wave speeds Cs, Cp > 0 with Cp >= sqrt(2) Cs (the same Poisson range); a soil layer's loss factor
/// >= 0. Calls `fault` for the first field at fault.
void check_layer(const LayerSpec& L, bool soil, const LayerFault& fault);

/// Parses soil layers; `item` ("--soil") names the option in errors ("--soil layer 2: ...").
std::vector<LayerSpec> parse_soil_layers(const std::string& text, const std::string& item);
/// Parses road layers (top first); "" is no road.
std::vector<LayerSpec> parse_road_layers(const std::string& text, const std::string& item);
std::string soil_layers_text(const std::vector<LayerSpec>& layers);
std::string road_layers_text(const std::vector<LayerSpec>& layers);

}  // namespace roadvib::stages
