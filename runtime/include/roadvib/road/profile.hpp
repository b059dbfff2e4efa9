// Road profile along one wheel path: height z = h(x) in m and slope dh/dx.
#pragma once

#include <string>
#include <vector>

namespace roadvib::road {

/// Road height along the wheel path. Every profile is right-continuous: at a kink or jump x_k,
/// height_m(x_k) and slope(x_k) are the values of the segment that starts at x_k (one-sided from the
/// right). Outside its obstacle a profile is flat at its end heights.
class Profile {
 public:
  virtual ~Profile() = default;
  /// Road height h(x), m.
  virtual double height_m(double x_m) const = 0;
  /// dh/dx (dimensionless), right-sided at kinks.
  virtual double slope(double x_m) const = 0;
  /// One line naming the profile with every parameter and its unit.
  virtual std::string describe() const = 0;
  /// Extent of the obstacle (flat road: 0, 0).
  virtual double x_begin_m() const { return 0.0; }
  virtual double x_end_m() const { return 0.0; }
  /// Positions where h or dh/dx is discontinuous, sorted ascending. Envelope (tyre) models evaluate
  /// these exactly as contact candidates: corners decide where a rigid wheel touches.
  virtual std::vector<double> kinks_m() const { return {}; }
};

}  // namespace roadvib::road
