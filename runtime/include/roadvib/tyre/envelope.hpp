// Envelope of a road profile under a rigid convex cam (a superellipse; the circle is c = 2, a = b = R0):
//   w(x) = max over |xi| <= a of [h(x + xi) + g(xi)] - b,   g(xi) = b (1 - |xi/a|^c)^(1/c)
// (rolling rigid disc: the circle c = 2; elliptical cam: Schmeitz, PhD thesis TU Delft 2004, ch. 4;
// Pacejka, Tire and Vehicle Dynamics 3rd ed., 10.1.3). By the envelope theorem its slope is
// dw/dx = h'(x + xi*) = -g'(xi*), xi* the arg-max (the cam's tangent at the contact point); the first
// form is used at smooth maxima, the second at profile corners. EnvelopeTable tabulates w and its slope adaptively for cubic Hermite lookup.
#pragma once

#include <memory>
#include <vector>

#include "roadvib/road/profile.hpp"

namespace roadvib::tyre {

/// The superellipse |xi/a|^c + |zeta/b|^c = 1, upper half zeta = g(xi).
struct CamShape {
  double a_m, b_m, c;
  double g(double xi_m) const;
  double dg(double xi_m) const;  // dg/dxi (finite: |xi/a| is capped at 1 - 1e-12)
};

struct EnvelopePoint {
  double w_m = 0;    // envelope height w(x), m
  double slope = 0;  // dw/dx = -g'(xi*)
  double xi_m = 0;   // arg-max xi* (contact point at x + xi*), m
};

/// Upper bound of h over an interval, from samples every 1 mm with the profile's kinks (both sides)
/// and a margin of 1e-6 m (covers curvature up to 8 1/m between samples); +inf outside its range.
class HeightBound {
 public:
  HeightBound(const road::Profile& p, double lo_m, double hi_m);
  double max_over(double x0_m, double x1_m) const;

 private:
  double lo_, hi_ = 0, ds_;
  std::vector<double> block_max_;  // max per block of kBlock samples
  static constexpr int kBlock = 16;
};

/// The exact envelope at x: grid over xi (spacing a/256, limited to the xi range where the cam can touch
/// given the height bound), golden-section refinement of the best local maxima to 1e-11 m, and
/// every profile kink in range as an exact candidate (left and right values).
EnvelopePoint envelope_exact(const road::Profile& p, const CamShape& shape, double x_m,
                             const HeightBound* bound = nullptr);

class EnvelopeTable {
 public:
  struct Value {
    double w_m, slope, dslope_dx;  // w, dw/dx, d2w/dx2 (1/m) from the Hermite cubic
  };
  /// Tabulates [x_min, x_max]: nodes every base_dx_m, each interval bisected until the Hermite cubic
  /// matches the exact envelope at its midpoint to tol_m in height and 2e-6 in slope (or is 1e-6 m wide).
  /// Measured on the validation plateau at 20 000 random points: height error <= 1e-8 m, slope <= 1e-5
  /// (c = 1.8: the cam's u^1.8 tip makes the envelope's curvature singular over a convex corner).
  EnvelopeTable(std::shared_ptr<const road::Profile> p, CamShape shape, double x_min_m, double x_max_m,
                double tol_m = 1e-8, double base_dx_m = 0.005);
  Value at(double x_m) const;                  // throws InputError("x_w_m") outside [x_min, x_max]
  EnvelopePoint exact(double x_m) const;       // direct maximisation (for tests)
  std::size_t size() const { return xs_.size(); }
  const CamShape& shape() const { return shape_; }
  double x_min_m() const { return xs_.front(); }
  double x_max_m() const { return xs_.back(); }

 private:
  std::shared_ptr<const road::Profile> p_;
  CamShape shape_;
  HeightBound bound_;
  std::vector<double> xs_, ws_, ms_;
};

}  // namespace roadvib::tyre
