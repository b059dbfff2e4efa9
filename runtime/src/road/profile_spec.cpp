// make_profile: resolves a ProfileSpec (defaults of the validation case) into a profile.
#include "roadvib/road/profile_spec.hpp"

#include <cmath>

#include <fmt/format.h>

#include "roadvib/common/error.hpp"

namespace roadvib::road {

namespace {
// Validation-case plateau proportions (representative): 0.5 up, 0.7 flat, 0.5 down of 1.7 m.
constexpr double kValHeight = 0.054, kValLength = 1.7, kValRamp = 0.5, kValFlat = 0.7;

ProfilePtr make_trapezoid_from(const ProfileSpec& s) {
  const double h = s.height_m.value_or(kValHeight);
  const bool any = s.ramp_up_m || s.flat_m || s.ramp_down_m;
  if (!any) {
    const double l = s.length_m.value_or(kValLength);
    if (!(l > 0)) throw InputError("length_m", fmt::format("zero-length obstacle: must be > 0, got {}", l));
    const double ramp = l * kValRamp / kValLength;
    return make_trapezoid(s.x_start_m, h, ramp, l - 2.0 * ramp, ramp);
  }
  for (auto [v, name] : {std::pair{s.ramp_up_m, "ramp_up_m"}, {s.flat_m, "flat_m"}, {s.ramp_down_m, "ramp_down_m"}})
    if (!v) throw InputError(name, "a trapezoid needs ramp_up_m, flat_m and ramp_down_m together");
  const double total = *s.ramp_up_m + *s.flat_m + *s.ramp_down_m;
  if (s.length_m && std::abs(*s.length_m - total) > 1e-9 * std::max(1.0, total))
    throw InputError("length_m", fmt::format("{} m differs from ramp_up_m + flat_m + ramp_down_m = {} m",
                                             *s.length_m, total));
  return make_trapezoid(s.x_start_m, h, *s.ramp_up_m, *s.flat_m, *s.ramp_down_m);
}

ProfilePtr make_obstacle(const ProfileSpec& s) {
  if (s.kind == "flat") return make_flat();
  if (s.kind == "trapezoid") return make_trapezoid_from(s);
  if (s.kind == "half-sine")
    return make_half_sine(s.x_start_m, s.height_m.value_or(kValHeight), s.length_m.value_or(kValLength));
  if (s.kind == "cosine")
    return make_cosine(s.x_start_m, s.height_m.value_or(kValHeight), s.length_m.value_or(kValLength));
  if (s.kind == "step") return make_step(s.x_start_m, s.height_m.value_or(kValHeight), s.length_m.value_or(0.0));
  if (s.kind == "pothole") {
    PotholeShape shape;
    if (s.pothole_shape == "ramps")
      shape = PotholeShape::ramps;
    else if (s.pothole_shape == "cosine")
      shape = PotholeShape::cosine;
    else
      throw InputError("pothole_shape", fmt::format("must be ramps or cosine, got '{}'", s.pothole_shape));
    return make_pothole(s.x_start_m, s.height_m.value_or(0.05), s.length_m.value_or(1.0), shape,
                        s.ramp_up_m.value_or(0.05));
  }
  if (s.kind == "csv") {
    if (s.csv_path.empty()) throw InputError("csv_path", "kind csv needs a file (columns x_m, z_m)");
    return make_csv_profile(s.csv_path);
  }
  throw InputError("kind", fmt::format("unknown profile '{}' (flat, trapezoid, half-sine, cosine, step, pothole, csv)",
                                       s.kind));
}
}  // namespace

ProfilePtr make_profile(const ProfileSpec& spec) {
  ProfilePtr p = make_obstacle(spec);
  if (spec.roughness) p = add_roughness(std::move(p), *spec.roughness);
  return p;
}

}  // namespace roadvib::road
