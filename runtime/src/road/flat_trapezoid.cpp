// Flat road and the trapezoidal plateau (validation case of Ducarne, Ainalis and Kouroussis: 54 mm high;
// representative ramps 0.5 / 0.7 / 0.5 m).
#include <fmt/format.h>

#include "checks.hpp"
#include "piecewise_linear.hpp"
#include "roadvib/road/profiles.hpp"

namespace roadvib::road {

namespace {
class Flat final : public Profile {
 public:
  double height_m(double) const override { return 0.0; }
  double slope(double) const override { return 0.0; }
  std::string describe() const override { return "flat road (h = 0 m)"; }
};
}  // namespace

ProfilePtr make_flat() { return std::make_shared<Flat>(); }

ProfilePtr make_trapezoid(double x_start_m, double height_m, double ramp_up_m, double flat_m,
                          double ramp_down_m) {
  roadvib::detail::require_finite(x_start_m, "x_start_m");
  roadvib::detail::require_nonzero(height_m, "height_m");
  roadvib::detail::require_positive(ramp_up_m, "ramp_up_m");
  roadvib::detail::require_nonnegative(flat_m, "flat_m");
  roadvib::detail::require_positive(ramp_down_m, "ramp_down_m");
  const double x1 = x_start_m + ramp_up_m, x2 = x1 + flat_m, x3 = x2 + ramp_down_m;
  std::vector<double> xs{x_start_m, x1, x2, x3}, zs{0.0, height_m, height_m, 0.0};
  if (flat_m == 0.0) {  // triangle: drop the duplicate node
    xs = {x_start_m, x1, x3};
    zs = {0.0, height_m, 0.0};
  }
  return std::make_shared<detail::PiecewiseLinear>(
      std::move(xs), std::move(zs),
      fmt::format("trapezoidal plateau: x_start {} m, height {} m, ramp up {} m, flat {} m, ramp down {} m "
                  "(total {} m)",
                  x_start_m, height_m, ramp_up_m, flat_m, ramp_down_m, x3 - x_start_m));
}

}  // namespace roadvib::road
