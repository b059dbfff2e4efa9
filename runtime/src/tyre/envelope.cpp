// Envelope of a road profile under a rigid superellipse cam, exact search and adaptive Hermite table
// (formulas in envelope.hpp; Schmeitz 2004 ch. 4, Pacejka 3rd ed. 10.1.3).
#include "roadvib/tyre/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "roadvib/common/error.hpp"

namespace roadvib::tyre {

namespace {
constexpr double kSampleDs = 1e-3;     // HeightBound sample spacing, m
constexpr double kBoundMargin = 1e-6;  // m: >= ds^2/8 * curvature for curvature <= 8 1/m
constexpr double kKinkEps = 1e-9;      // m: left value at a kink is h(k - eps)
constexpr double kGoldenTol = 1e-11;   // m: golden-section bracket width
constexpr int kGridPerA = 256;         // xi grid spacing a / 256
constexpr int kRefineTop = 3;          // local maxima of the grid refined
constexpr double kSlopeTol = 2e-6;     // table slope tolerance
constexpr double kMinWidth = 1e-6;     // m: narrowest table interval

// The search of one envelope value, with the profile's kinks cached.
class Search {
 public:
  Search(const road::Profile& p, const CamShape& s, const HeightBound* b)
      : p_(p), s_(s), bound_(b), kinks_(p.kinks_m()) {}

  EnvelopePoint operator()(double x) const {
    const double a = s_.a_m, b = s_.b_m, c = s_.c;
    const double h0 = p_.height_m(x);
    const double dxi_target = a / kGridPerA;
    double xr = a;  // half-width of the xi range that can hold the maximum
    if (bound_) {
      // Candidates need h(x+xi) + g(xi) >= h(x) + b, with h <= hsup: g(xi) >= b - d, d = hsup - h(x),
      // i.e. |xi/a| <= (1 - (1 - d/b)^c)^(1/c). Two passes: the narrower window gives a tighter hsup.
      for (int pass = 0; pass < 2; ++pass) {
        const double d = bound_->max_over(x - xr, x + xr) - h0;
        if (!(d < b)) break;
        const double u = d <= 0 ? 0.0 : std::pow(1.0 - std::pow(1.0 - d / b, c), 1.0 / c);
        const double xr_new = std::min(a, 1.05 * a * u + 2.0 * dxi_target);
        if (xr_new >= xr) break;
        xr = xr_new;
      }
    }
    auto f = [&](double xi) { return p_.height_m(x + xi) + s_.g(xi); };

    const int n = std::max(2, static_cast<int>(std::ceil(2.0 * xr / dxi_target)));
    const double dxi = 2.0 * xr / n;
    std::vector<double> fv(n + 1);
    for (int j = 0; j <= n; ++j) fv[j] = f(-xr + j * dxi);
    double best_xi = 0, best_f = -std::numeric_limits<double>::infinity();
    std::vector<int> peaks;
    for (int j = 0; j <= n; ++j) {
      if (fv[j] > best_f) best_f = fv[j], best_xi = -xr + j * dxi;
      const bool l = j == 0 || fv[j] >= fv[j - 1], r = j == n || fv[j] >= fv[j + 1];
      if (l && r) peaks.push_back(j);
    }
    std::sort(peaks.begin(), peaks.end(), [&](int i, int k) { return fv[i] > fv[k]; });
    if (peaks.size() > static_cast<std::size_t>(kRefineTop)) peaks.resize(kRefineTop);
    for (int j : peaks) {
      double lo = -xr + std::max(0, j - 1) * dxi, hi = -xr + std::min(n, j + 1) * dxi;
      golden(f, lo, hi, best_xi, best_f);
    }
    // Profile corners inside the range: exact candidates, the larger of the two one-sided heights
    // (a corner wins ties: the golden search only approaches it).
    bool corner = false;
    auto k0 = std::lower_bound(kinks_.begin(), kinks_.end(), x - xr);
    for (auto k = k0; k != kinks_.end() && *k <= x + xr; ++k) {
      const double xi = *k - x;
      const double v = std::max(p_.height_m(*k), p_.height_m(*k - kKinkEps)) + s_.g(xi);
      if (v >= best_f) best_f = v, best_xi = xi, corner = true;
    }
    // Slope by the envelope theorem: dw/dx = h'(x + xi*) = -g'(xi*). At a smooth maximum xi* is known only
    // to ~sqrt(machine eps) (the maximum is flat), so use h', whose error h'' dxi is the smaller (contact
    // needs road curvature <= cam curvature); at a corner xi* is exact and h' undefined: use -g'.
    const double slope = corner ? -s_.dg(best_xi) : p_.slope(x + best_xi);
    return {best_f - b, slope, best_xi};
  }

 private:
  const road::Profile& p_;
  CamShape s_;
  const HeightBound* bound_;
  std::vector<double> kinks_;

  template <class F>
  static void golden(const F& f, double lo, double hi, double& best_xi, double& best_f) {
    constexpr double r = 0.6180339887498949;  // (sqrt(5) - 1) / 2
    double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    while (hi - lo > kGoldenTol) {
      if (f1 < f2) {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + r * (hi - lo), f2 = f(x2);
      } else {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - r * (hi - lo), f1 = f(x1);
      }
    }
    if (f1 > best_f) best_f = f1, best_xi = x1;
    if (f2 > best_f) best_f = f2, best_xi = x2;
  }
};

// Cubic Hermite on [x0, x1] with values w and slopes m at the ends (value, d/dx, d2/dx2 at x).
EnvelopeTable::Value hermite(double x0, double w0, double m0, double x1, double w1, double m1, double x) {
  const double h = x1 - x0, t = (x - x0) / h, t2 = t * t, t3 = t2 * t;
  const double v = (2 * t3 - 3 * t2 + 1) * w0 + (t3 - 2 * t2 + t) * h * m0 + (-2 * t3 + 3 * t2) * w1 +
                   (t3 - t2) * h * m1;
  const double d = ((6 * t2 - 6 * t) * w0 + (3 * t2 - 4 * t + 1) * h * m0 + (-6 * t2 + 6 * t) * w1 +
                    (3 * t2 - 2 * t) * h * m1) / h;
  const double dd =
      ((12 * t - 6) * w0 + (6 * t - 4) * h * m0 + (-12 * t + 6) * w1 + (6 * t - 2) * h * m1) / (h * h);
  return {v, d, dd};
}
}  // namespace

double CamShape::g(double xi) const {
  const double u = std::min(1.0, std::abs(xi) / a_m);
  return b_m * std::pow(1.0 - std::pow(u, c), 1.0 / c);
}

double CamShape::dg(double xi) const {
  // g' = -(b/a) u^(c-1) (1 - u^c)^(1/c - 1) sign(xi), u = |xi|/a
  const double u = std::min(1.0 - 1e-12, std::abs(xi) / a_m);
  const double v = (b_m / a_m) * std::pow(u, c - 1.0) * std::pow(1.0 - std::pow(u, c), 1.0 / c - 1.0);
  return xi > 0 ? -v : (xi < 0 ? v : 0.0);
}

HeightBound::HeightBound(const road::Profile& p, double lo_m, double hi_m) : lo_(lo_m), ds_(kSampleDs) {
  const long n = std::max(1L, static_cast<long>(std::ceil((hi_m - lo_m) / ds_)));
  hi_ = lo_ + n * ds_;
  const long nb = (n + kBlock - 1) / kBlock;
  block_max_.assign(nb, -std::numeric_limits<double>::infinity());
  for (long i = 0; i <= n; ++i) {
    const double v = p.height_m(lo_ + i * ds_);
    // sample i closes block (i-1)/kBlock and opens block i/kBlock
    const long b1 = std::min(nb - 1, i / kBlock), b0 = i > 0 ? std::min(nb - 1, (i - 1) / kBlock) : b1;
    block_max_[b0] = std::max(block_max_[b0], v);
    block_max_[b1] = std::max(block_max_[b1], v);
  }
  for (double k : p.kinks_m()) {
    if (k < lo_ || k > lo_ + n * ds_) continue;
    const long b = std::min(nb - 1, static_cast<long>((k - lo_) / (ds_ * kBlock)));
    block_max_[b] = std::max({block_max_[b], p.height_m(k), p.height_m(k - kKinkEps)});
  }
  for (double& v : block_max_) v += kBoundMargin;
}

double HeightBound::max_over(double x0, double x1) const {
  const double bw = ds_ * kBlock;
  if (x0 < lo_ || x1 > hi_) return std::numeric_limits<double>::infinity();
  const long j0 = static_cast<long>((x0 - lo_) / bw);
  const long j1 = std::min(static_cast<long>(block_max_.size()) - 1, static_cast<long>((x1 - lo_) / bw));
  double m = -std::numeric_limits<double>::infinity();
  for (long j = j0; j <= j1; ++j) m = std::max(m, block_max_[j]);
  return m;
}

EnvelopePoint envelope_exact(const road::Profile& p, const CamShape& shape, double x_m, const HeightBound* bound) {
  return Search(p, shape, bound)(x_m);
}

EnvelopeTable::EnvelopeTable(std::shared_ptr<const road::Profile> p, CamShape shape, double x_min_m,
                             double x_max_m, double tol_m, double base_dx_m)
    : p_(std::move(p)), shape_(shape), bound_(*p_, x_min_m - shape.a_m - 0.01, x_max_m + shape.a_m + 0.01) {
  const Search search(*p_, shape_, &bound_);
  const long nb = std::max(1L, static_cast<long>(std::ceil((x_max_m - x_min_m) / base_dx_m)));
  const double dx = (x_max_m - x_min_m) / nb;
  auto push = [&](double x, const EnvelopePoint& e) {
    xs_.push_back(x);
    ws_.push_back(e.w_m);
    ms_.push_back(e.slope);
  };
  // Bisect [x0, x1] until the Hermite cubic matches the exact envelope at the midpoint.
  auto refine = [&](auto&& self, double x0, const EnvelopePoint& e0, double x1, const EnvelopePoint& e1) -> void {
    const double xm = 0.5 * (x0 + x1);
    const EnvelopePoint em = search(xm);
    const Value hv = hermite(x0, e0.w_m, e0.slope, x1, e1.w_m, e1.slope, xm);
    const bool bad = std::abs(hv.w_m - em.w_m) > tol_m || std::abs(hv.slope - em.slope) > kSlopeTol;
    if (!bad || x1 - x0 <= kMinWidth) return;
    self(self, x0, e0, xm, em);
    push(xm, em);
    self(self, xm, em, x1, e1);
  };
  EnvelopePoint e0 = search(x_min_m);
  for (long i = 0; i < nb; ++i) {
    const double x0 = x_min_m + i * dx, x1 = i + 1 == nb ? x_max_m : x_min_m + (i + 1) * dx;
    const EnvelopePoint e1 = search(x1);
    push(x0, e0);
    refine(refine, x0, e0, x1, e1);
    e0 = e1;
  }
  push(x_max_m, e0);
}

EnvelopeTable::Value EnvelopeTable::at(double x) const {
  if (!(x >= xs_.front() && x <= xs_.back()))
    throw InputError("x_w_m", fmt::format("{} m is outside the tabulated wheel path [{}, {}] m", x, xs_.front(),
                                          xs_.back()));
  const long n = static_cast<long>(xs_.size());
  long i = static_cast<long>(std::upper_bound(xs_.begin(), xs_.end(), x) - xs_.begin()) - 1;
  i = std::clamp(i, 0L, n - 2);
  return hermite(xs_[i], ws_[i], ms_[i], xs_[i + 1], ws_[i + 1], ms_[i + 1], x);
}

EnvelopePoint EnvelopeTable::exact(double x) const { return Search(*p_, shape_, &bound_)(x); }

}  // namespace roadvib::tyre
