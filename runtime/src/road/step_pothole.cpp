// Step (exact jump or cosine-smoothed rise) and pothole (linear walls or cosine dip).
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "checks.hpp"
#include "cosine_hump.hpp"
#include "piecewise_linear.hpp"
#include "roadvib/road/profiles.hpp"

namespace roadvib::road {

namespace {
using std::numbers::pi;

// Exact step: h = 0 for x < x0, H for x >= x0 (right-continuous).
class ExactStep final : public Profile {
 public:
  ExactStep(double x0, double h) : x0_(x0), h_(h) {}
  double height_m(double x) const override { return x < x0_ ? 0.0 : h_; }
  double slope(double) const override { return 0.0; }
  std::string describe() const override {
    return fmt::format("step: x_start {} m, height {} m, exact jump (rise 0 m)", x0_, h_);
  }
  double x_begin_m() const override { return x0_; }
  double x_end_m() const override { return x0_; }
  std::vector<double> kinks_m() const override { return {x0_}; }

 private:
  double x0_, h_;
};

// Smoothed step: h = H/2 (1 - cos(pi s / r)) over 0 <= s <= r, slope continuous at both ends.
class SmoothStep final : public Profile {
 public:
  SmoothStep(double x0, double h, double r) : x0_(x0), h_(h), r_(r) {}
  double height_m(double x) const override {
    const double s = x - x0_;
    if (s <= 0) return 0.0;
    if (s >= r_) return h_;
    return 0.5 * h_ * (1.0 - std::cos(pi * s / r_));
  }
  double slope(double x) const override {
    const double s = x - x0_;
    return (s <= 0 || s >= r_) ? 0.0 : 0.5 * h_ * pi / r_ * std::sin(pi * s / r_);
  }
  std::string describe() const override {
    return fmt::format("step: x_start {} m, height {} m, smoothed as H/2 (1 - cos(pi s/rise)) over rise {} m",
                       x0_, h_, r_);
  }
  double x_begin_m() const override { return x0_; }
  double x_end_m() const override { return x0_ + r_; }

 private:
  double x0_, h_, r_;
};

}  // namespace

ProfilePtr make_step(double x_start_m, double height_m, double rise_m) {
  roadvib::detail::require_finite(x_start_m, "x_start_m");
  roadvib::detail::require_nonzero(height_m, "height_m");
  roadvib::detail::require_nonnegative(rise_m, "rise_m");
  if (rise_m == 0.0) return std::make_shared<ExactStep>(x_start_m, height_m);
  return std::make_shared<SmoothStep>(x_start_m, height_m, rise_m);
}

ProfilePtr make_pothole(double x_start_m, double depth_m, double length_m, PotholeShape shape,
                        double ramp_m) {
  roadvib::detail::require_finite(x_start_m, "x_start_m");
  roadvib::detail::require_positive(depth_m, "depth_m", "must be > 0 (the depth below the road)");
  roadvib::detail::require_positive(length_m, "length_m", "zero-length obstacle: must be > 0");
  if (shape == PotholeShape::cosine)  // h = -D/2 (1 - cos(2 pi s / L))
    return std::make_shared<detail::CosineHump>(
        x_start_m, -depth_m, length_m,
        fmt::format("pothole (cosine): x_start {} m, depth {} m, length {} m", x_start_m, depth_m, length_m));
  roadvib::detail::require_nonnegative(ramp_m, "ramp_m");
  if (2.0 * ramp_m > length_m)
    throw InputError("ramp_m", fmt::format("two walls of {} m do not fit in the pothole length {} m", ramp_m,
                                           length_m));
  const double x3 = x_start_m + length_m;
  std::vector<double> xs{x_start_m, x_start_m + ramp_m, x3 - ramp_m, x3};
  std::vector<double> zs{0.0, -depth_m, -depth_m, 0.0};
  return std::make_shared<detail::PiecewiseLinear>(
      std::move(xs), std::move(zs),
      fmt::format("pothole (linear walls): x_start {} m, depth {} m, length {} m, wall length {} m{}", x_start_m,
                  depth_m, length_m, ramp_m, ramp_m == 0.0 ? " (vertical walls)" : ""));
}

}  // namespace roadvib::road
