// Layer lists as option text, top first, layers separated by ';' and fields by ',':
//   soil   "h,cs,cp,rho,eta;...;inf,cs,cp,rho,eta"  [m, m/s, m/s, kg/m^3, loss factor]
//   road   "h,E,nu,rho;..."                          [m, Pa, -, kg/m^3]
//   speeds "h,cs,cp,rho;...;inf,cs,cp,rho"           [m, m/s, m/s, kg/m^3] (with damping coefficients apart)
// In soil and speed lists the last layer is the half-space, its thickness written "inf". Errors are
// InputErrors naming the option as the caller passes it and the layer, e.g. "--soil layer 2".
#pragma once

#include <string>
#include <vector>

#include "roadvib/ground/layer.hpp"

namespace roadvib::ground {

/// `text` cut at `sep` (nothing after a trailing separator); empty pieces are kept unless skip_empty.
std::vector<std::string> split(const std::string& text, char sep, bool skip_empty = false);

/// The number in `text` (blanks may follow it); InputError(item, "not a number: 'TEXT'") otherwise.
double number(const std::string& text, const std::string& item);

/// An absorbing layer's thickness as the user wrote it: "auto" gives automatic_m, "none" 0, else a thickness
/// >= 0 m; InputError(option, "expected a thickness >= 0 m, auto or none, got 'TEXT'") otherwise.
double absorbing_layer_thickness(const std::string& text, const std::string& option, double automatic_m);

/// One layer of a list as numbers: the thickness (infinity for the half-space) and the other fields.
struct LayerRow {
  double thickness_m = 0;
  std::vector<double> fields;
};

/// The columns of a list: names (thickness first) as the error messages spell them, and whether the last
/// layer is the half-space.
struct LayerColumns {
  std::vector<std::string> names;  ///< e.g. {"thickness_m", "cs_m_s", ...}
  std::vector<std::string> items;  ///< the field in an item, e.g. {"thickness", "cs", ...}
  bool halfspace_last = true;
};

/// The rows of a list, each with names.size() fields; thicknesses positive and finite, the half-space's "inf".
std::vector<LayerRow> parse_layer_rows(const std::string& text, const std::string& option, const LayerColumns& columns);
/// The rows as text again (numbers in their shortest exact form, "inf" for the half-space).
std::string format_layer_rows(const std::vector<LayerRow>& rows);

/// Soil layers (regions soil_layer_1, ..., soil_halfspace); beta = eta / (2 pi f_eta) (paper eq. 3).
std::vector<Layer> parse_soil_layers(const std::string& text, double eta_frequency_hz, const std::string& option);
/// Road layers, undamped (regions road_asphalt, road_base, road_subbase, road_layer_4, ...); "" gives none.
std::vector<Layer> parse_road_layers(const std::string& text, const std::string& option);
/// Layers by wave speeds (regions layer_1, layer_2, ...) with stiffness-proportional damping "b1,b2,..." [s],
/// one per layer (empty: undamped); errors about the damping name beta_option.
std::vector<Layer> parse_speed_layers(const std::string& text, const std::string& betas, const std::string& option,
                                      const std::string& beta_option);

}  // namespace roadvib::ground
