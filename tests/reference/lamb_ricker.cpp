// Ricker-source responses of Lamb's problem by convolution with the step response:
//   u(t) = -integral_{tP}^{inf} G(s) F'(t - s) ds,   v(t) = -integral G(s) F''(t - s) ds
// (minus: the source points down, G is for an upward step). G is singular like |s - tR|^{-1/2} at the
// Rayleigh arrival (vertical from the left, radial from the right) and has kinks at tP and tS, so the
// s-axis is cut at tP, tS, tR; next to tS and tR the panels are graded geometrically and integrated in
// v = sqrt(|s - tS,R|), which makes the inverse square root smooth; elsewhere Gauss-Legendre panels of
// 1/8 of a Ricker period. F', F'' decay like exp(-pi^2 f0^2 x^2): nodes with |t - t0 - s| > 6.6/(pi f0)
// are dropped (relative weight below 1e-17).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "lamb_internal.hpp"
#include "lamb_ricker.hpp"
#include "quadrature.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/reference/lamb.hpp"

namespace roadvib::reference {

namespace {

constexpr double kWindowPiF0 = 6.6;  // pi f0 x beyond which the Ricker derivatives are dropped

struct Node {
  double s, w;
  double from_rayleigh;  // s - tR, exact, for nodes graded towards tR; NaN elsewhere
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void add_uniform(std::vector<Node>& nodes, double a, double b, const detail::ConvolutionResolution& res) {
  const auto& gl = detail::gauss_legendre(res.gauss_points);
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  for (int i = 0; i < res.gauss_points; ++i) nodes.push_back({c + h * gl.x[i], h * gl.w[i], kNaN});
}

// Panels at distances d in [0, zone] from `end` (s = end + dir d), graded towards d = 0, each integrated
// in v = sqrt(d): ds = 2 v dv.
void add_graded(std::vector<Node>& nodes, double end, double dir, double zone, bool rayleigh,
                const detail::ConvolutionResolution& res) {
  const auto& gl = detail::gauss_legendre(res.gauss_points);
  // Grading stops where d reaches 1e-11 of the arrival time: closer, s - tR is known to fewer than
  // five digits in double precision, and the square-root variable integrates the remainder exactly.
  const double d_floor = 1e-11 * std::abs(end);
  double d_hi = zone;
  for (int k = 0; k <= res.grading_levels; ++k) {
    const bool last = k == res.grading_levels || d_hi * res.grading_ratio < d_floor;
    const double d_lo = last ? 0.0 : d_hi * res.grading_ratio;
    const double v0 = std::sqrt(d_lo), v1 = std::sqrt(d_hi);
    const double c = 0.5 * (v0 + v1), h = 0.5 * (v1 - v0);
    for (int i = 0; i < res.gauss_points; ++i) {
      const double v = c + h * gl.x[i];
      nodes.push_back({end + dir * v * v, h * gl.w[i] * 2.0 * v, rayleigh ? dir * v * v : kNaN});
    }
    if (last) break;
    d_hi = d_lo;
  }
}

// Segment [a, b]; grade_* grades towards that end, rayleigh_* marks that end as tR.
void add_segment(std::vector<Node>& nodes, double a, double b, bool grade_a, bool grade_b,
                 bool rayleigh_a, bool rayleigh_b, double panel_s,
                 const detail::ConvolutionResolution& res) {
  if (!(b > a)) return;
  const double len = b - a;
  const double share = (grade_a && grade_b) ? 0.5 * len : len;
  const double za = grade_a ? std::min(panel_s, share) : 0.0;
  const double zb = grade_b ? std::min(panel_s, share) : 0.0;
  if (grade_a) add_graded(nodes, a, +1.0, za, rayleigh_a, res);
  if (grade_b) add_graded(nodes, b, -1.0, zb, rayleigh_b, res);
  const double ma = a + za, mb = b - zb;
  if (mb - ma > 1e-14 * len) {
    const int n = std::max(1, static_cast<int>(std::ceil((mb - ma) / panel_s)));
    for (int i = 0; i < n; ++i) add_uniform(nodes, ma + (mb - ma) * i / n, ma + (mb - ma) * (i + 1) / n, res);
  }
}

}  // namespace

namespace detail {

std::vector<std::array<double, 2>> ricker_response(const HalfSpace& hs, double r_m, double f0_hz,
                                                   double t0_s, double force_N,
                                                   const std::vector<double>& t_s, StepModel model,
                                                   Quantity quantity, const ConvolutionResolution& res) {
  require(res.gauss_points >= 2 && res.panels_per_period > 0.0 && res.grading_levels >= 0 &&
              res.grading_ratio > 0.0 && res.grading_ratio < 1.0,
          "resolution", "quadrature resolution out of range");
  const double nu = poisson_ratio(hs);
  require(std::isfinite(r_m) && r_m > 0.0, "r_m", "receiver distance must be positive");
  require(std::isfinite(f0_hz) && f0_hz > 0.0, "f0_hz", "Ricker frequency must be positive");
  require(std::isfinite(t0_s), "t0_s", "Ricker delay must be finite");
  require(std::isfinite(force_N), "force_N", "force amplitude must be finite");
  if (model == StepModel::pekeris)
    require(std::abs(nu - 0.25) < 1e-9, "cp_m_s",
            "the Pekeris (1955) step response needs Poisson ratio 1/4 (cp = sqrt(3) cs), got nu = " +
                std::to_string(nu));
  std::vector<std::array<double, 2>> out(t_s.size(), {0.0, 0.0});
  if (t_s.empty()) return out;
  for (double t : t_s) require(std::isfinite(t), "t_s", "times must be finite");

  const LambArrivals arr = lamb_arrivals(hs, r_m);
  const double window = kWindowPiF0 / (std::numbers::pi * f0_hz);
  const double s_max = *std::max_element(t_s.begin(), t_s.end()) - t0_s + window;
  if (!(s_max > arr.p_s)) return out;

  // Quadrature nodes on [tP, s_max], cut at tS and tR.
  const double panel = 1.0 / (res.panels_per_period * f0_hz);
  std::vector<Node> nodes;
  const double cuts[4] = {arr.p_s, arr.s_s, arr.rayleigh_s, std::max(s_max, arr.rayleigh_s)};
  for (int seg = 0; seg < 3; ++seg) {
    const double a = cuts[seg];
    if (a >= s_max) break;
    const double b = std::min(cuts[seg + 1], s_max);
    add_segment(nodes, a, b, seg > 0, b == cuts[seg + 1] && seg < 2, seg == 2, seg == 1, panel, res);
  }
  std::sort(nodes.begin(), nodes.end(), [](const Node& x, const Node& y) { return x.s < y.s; });

  // Step response at the nodes, m/N.
  const double mu = hs.rho_kg_m3 * hs.cs_m_s * hs.cs_m_s;
  const double tau_r = 1.0 / rayleigh_speed_ratio(nu);
  std::vector<double> gz(nodes.size()), gr(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    // tau and tau_R^2 - tau^2, the latter from the exact offset next to tR.
    double tau = nodes[i].s * hs.cs_m_s / r_m, rayleigh_gap = tau_r * tau_r - tau * tau;
    if (!std::isnan(nodes[i].from_rayleigh)) {
      const double dtau = nodes[i].from_rayleigh * hs.cs_m_s / r_m;
      tau = tau_r + dtau;
      rayleigh_gap = -dtau * (2.0 * tau_r + dtau);
    }
    if (model == StepModel::kausel) {
      const LambStep g = kausel_step(nu, tau, rayleigh_gap);
      gz[i] = g.uz / (mu * r_m);
      gr[i] = g.ur / (mu * r_m);
    } else {
      gz[i] = pekeris_uz(tau, rayleigh_gap) / (mu * r_m);
      gr[i] = std::numeric_limits<double>::quiet_NaN();
    }
    if (!std::isfinite(gz[i]) || (model == StepModel::kausel && !std::isfinite(gr[i])))
      throw SolverError("lamb_ricker: step response not finite at s = " + std::to_string(nodes[i].s) +
                        " s (quadrature node on an arrival)");
  }

  // Ricker derivatives, x = t - t0 - s, c = pi^2 f0^2:
  //   F'  = F0 (4 c^2 x^3 - 6 c x) exp(-c x^2),   F'' = F0 (-8 c^3 x^4 + 24 c^2 x^2 - 6 c) exp(-c x^2).
  const double c = std::numbers::pi * std::numbers::pi * f0_hz * f0_hz;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    const double lo = t_s[k] - t0_s - window, hi = t_s[k] - t0_s + window;
    auto first = std::lower_bound(nodes.begin(), nodes.end(), lo,
                                  [](const Node& n, double v) { return n.s < v; });
    double sz = 0.0, sr = 0.0;
    for (auto it = first; it != nodes.end() && it->s <= hi; ++it) {
      const double x = t_s[k] - t0_s - it->s, cx2 = c * x * x;
      const double kern = quantity == Quantity::displacement
                              ? (4.0 * cx2 - 6.0) * c * x
                              : ((-8.0 * cx2 + 24.0) * cx2 - 6.0) * c;
      const double wk = it->w * kern * std::exp(-cx2);
      const std::size_t i = static_cast<std::size_t>(it - nodes.begin());
      sz += wk * gz[i];
      sr += wk * gr[i];
    }
    out[k] = {-force_N * sz, -force_N * sr};
  }
  return out;
}

}  // namespace detail

std::vector<std::array<double, 2>> lamb_ricker_displacement(const HalfSpace& hs, double r_m,
                                                            double f0_hz, double t0_s, double force_N,
                                                            const std::vector<double>& t_s,
                                                            StepModel model) {
  return detail::ricker_response(hs, r_m, f0_hz, t0_s, force_N, t_s, model,
                                 detail::Quantity::displacement);
}

std::vector<std::array<double, 2>> lamb_ricker_velocity(const HalfSpace& hs, double r_m, double f0_hz,
                                                        double t0_s, double force_N,
                                                        const std::vector<double>& t_s,
                                                        StepModel model) {
  return detail::ricker_response(hs, r_m, f0_hz, t0_s, force_N, t_s, model,
                                 detail::Quantity::velocity);
}

}  // namespace roadvib::reference
