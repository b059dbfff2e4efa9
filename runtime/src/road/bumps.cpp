// Smooth single obstacles: half-sine bump h = H sin(pi s/L) and one-minus-cosine hump
// h = H/2 (1 - cos(2 pi s/L)), s = x - x_start.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "checks.hpp"
#include "cosine_hump.hpp"
#include "roadvib/road/profiles.hpp"

namespace roadvib::road {

namespace {
using std::numbers::pi;

class HalfSine final : public Profile {
 public:
  HalfSine(double x0, double h, double l) : x0_(x0), h_(h), l_(l) {}
  double height_m(double x) const override {
    const double s = x - x0_;
    return (s < 0 || s > l_) ? 0.0 : h_ * std::sin(pi * s / l_);
  }
  double slope(double x) const override {  // right-sided: 0 at s = L
    const double s = x - x0_;
    return (s < 0 || s >= l_) ? 0.0 : h_ * pi / l_ * std::cos(pi * s / l_);
  }
  std::string describe() const override {
    return fmt::format("half-sine bump: x_start {} m, height {} m, length {} m", x0_, h_, l_);
  }
  double x_begin_m() const override { return x0_; }
  double x_end_m() const override { return x0_ + l_; }
  std::vector<double> kinks_m() const override { return {x0_, x0_ + l_}; }  // slope jumps at both ends

 private:
  double x0_, h_, l_;
};

}  // namespace

ProfilePtr make_half_sine(double x_start_m, double height_m, double length_m) {
  roadvib::detail::require_finite(x_start_m, "x_start_m");
  roadvib::detail::require_nonzero(height_m, "height_m");
  roadvib::detail::require_positive(length_m, "length_m", "zero-length obstacle: must be > 0");
  return std::make_shared<HalfSine>(x_start_m, height_m, length_m);
}

ProfilePtr make_cosine(double x_start_m, double height_m, double length_m) {
  roadvib::detail::require_finite(x_start_m, "x_start_m");
  roadvib::detail::require_nonzero(height_m, "height_m");
  roadvib::detail::require_positive(length_m, "length_m", "zero-length obstacle: must be > 0");
  return std::make_shared<detail::CosineHump>(
      x_start_m, height_m, length_m,
      fmt::format("one-minus-cosine hump: x_start {} m, height {} m, length {} m", x_start_m, height_m, length_m));
}

}  // namespace roadvib::road
