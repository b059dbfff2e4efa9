// Layer specifications: text forms and the elastic conversions.
#include "layer_spec.hpp"

#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/common/schema.hpp"

namespace roadvib::stages {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s)
    if (c == sep) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string join(const std::vector<std::string>& parts) {
  std::string o;
  for (std::size_t i = 0; i < parts.size(); ++i) o += (i ? ";" : "") + parts[i];
  return o;
}

}  // namespace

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

std::vector<LayerSpec> parse_soil_layers(const std::string& text, const std::string& item) {
  std::vector<LayerSpec> out;
  const auto parts = split(text, ';');
  require(!parts.empty(), item, "at least the half-space");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string it = fmt::format("{} layer {}", item, i + 1);
    const auto f = split(parts[i], ',');
    require(f.size() == 5, it, "expected thickness_m,cs_m_s,cp_m_s,rho_kg_m3,loss_factor");
    LayerSpec L;
    const bool last = i + 1 == parts.size();
    if (last) {
      require(f[0] == "inf", it, "the last layer is the half-space: its thickness must read 'inf'");
      L.thickness_m = INFINITY;
    } else {
      L.thickness_m = parse_number(f[0], it);
      require(L.thickness_m > 0, it, fmt::format("thickness must be positive, got {:g} m", L.thickness_m));
    }
    L.cs_m_s = parse_number(f[1], it), L.cp_m_s = parse_number(f[2], it), L.rho_kg_m3 = parse_number(f[3], it);
    L.eta = parse_number(f[4], it + " loss factor");
    require(L.eta >= 0, it, "the loss factor must not be negative");
    L.name = last ? "soil_halfspace" : fmt::format("soil_layer_{}", i + 1);
    out.push_back(L);
  }
  return out;
}

std::vector<LayerSpec> parse_road_layers(const std::string& text, const std::string& item) {
  static const char* names[] = {"road_asphalt", "road_base", "road_subbase"};
  std::vector<LayerSpec> out;
  const auto parts = split(text, ';');
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string it = fmt::format("{} layer {}", item, i + 1);
    const auto f = split(parts[i], ',');
    require(f.size() == 4, it, "expected thickness_m,E_Pa,nu,rho_kg_m3");
    LayerSpec L;
    L.moduli = true;
    L.thickness_m = parse_number(f[0], it);
    require(L.thickness_m > 0, it, fmt::format("thickness must be positive, got {:g} m", L.thickness_m));
    L.E_Pa = parse_number(f[1], it), L.nu = parse_number(f[2], it), L.rho_kg_m3 = parse_number(f[3], it);
    L.name = i < 3 ? names[i] : fmt::format("road_layer_{}", i + 1);
    out.push_back(L);
  }
  return out;
}

std::string soil_layers_text(const std::vector<LayerSpec>& layers) {
  std::vector<std::string> parts;
  for (const auto& L : layers)
    parts.push_back(fmt::format("{},{},{},{},{}", std::isinf(L.thickness_m) ? "inf" : exact(L.thickness_m),
                                exact(L.shear_speed()), exact(L.compression_speed()), exact(L.rho_kg_m3), exact(L.eta)));
  return join(parts);
}

std::string road_layers_text(const std::vector<LayerSpec>& layers) {
  std::vector<std::string> parts;
  for (const auto& L : layers)
    parts.push_back(fmt::format("{},{},{},{}", exact(L.thickness_m), exact(L.young_modulus()), exact(L.poisson_ratio()),
                                exact(L.rho_kg_m3)));
  return join(parts);
}

}  // namespace roadvib::stages
