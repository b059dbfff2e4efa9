// The one-minus-cosine shape h = H/2 (1 - cos(2 pi s/L)), s = x - x_start, over 0 <= s <= L: the cosine hump
// (H > 0) and the cosine pothole (H = -depth), with the description each prints.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "roadvib/road/profile.hpp"

namespace roadvib::road::detail {

class CosineHump final : public Profile {
 public:
  CosineHump(double x0, double h, double l, std::string description)
      : x0_(x0), h_(h), l_(l), description_(std::move(description)) {}
  double height_m(double x) const override {
    const double s = x - x0_;
    return (s < 0 || s > l_) ? 0.0 : 0.5 * h_ * (1.0 - std::cos(2.0 * std::numbers::pi * s / l_));
  }
  double slope(double x) const override {
    const double s = x - x0_;
    return (s < 0 || s > l_) ? 0.0 : h_ * std::numbers::pi / l_ * std::sin(2.0 * std::numbers::pi * s / l_);
  }
  std::string describe() const override { return description_; }
  double x_begin_m() const override { return x0_; }
  double x_end_m() const override { return x0_ + l_; }

 private:
  double x0_, h_, l_;
  std::string description_;
};

}  // namespace roadvib::road::detail
