// Leapfrog stepping of the spectral-element box with diagonal mass and dashpots (see the header).
#include "roadvib/sem/explicit_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <random>
#include <stdexcept>

#include "roadvib/common/error.hpp"
#include "roadvib/fem/largest_eigenvalue.hpp"

namespace roadvib::sem {

namespace {

/// The power iteration's start vector: fem::start_vector's, also on a slab of a box split over processes
/// (slab_partition.hpp), where each rank draws the numbers of its own DOFs from the one sequence of the whole
/// box (in its DOF order: rows of x, then y, then z) and leaves its ghosts zero: the estimates, and so the
/// steps, do not depend on the number of ranks. uniform_real_distribution<double> over mt19937_64 takes one
/// engine number per value (53 bits of mantissa from one 64-bit draw), so a rank skips the numbers of the
/// DOFs before its own with discard().
std::vector<double> start_vector(const ElasticBox& box, unsigned seed) {
  const auto& fixed = box.constrained();
  const Halo* halo = box.halo();
  if (!halo) return fem::start_vector(box.n_dofs(), seed, &fixed);
  const BoxGrid& g = box.grid();
  const SlabLayout& s = halo->layout();
  const std::size_t rows = g.nyn() * g.nzn(), nxn = g.nxn();
  std::vector<std::uint64_t> mine(rows, 0), below, total;
  for (std::size_t row = 0; row < rows; ++row)
    for (std::size_t ix = s.own_lo; ix < s.own_hi; ++ix)
      for (int c = 0; c < 3; ++c) mine[row] += !fixed[ElasticBox::dof(ix + nxn * row, c)];
  halo->scan(mine, below, total);
  std::vector<double> x(box.n_dofs(), 0.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::uint64_t before_row = 0, drawn = 0;  // numbers of the whole box before this row; engine position
  for (std::size_t row = 0; row < rows; ++row) {
    rng.discard(before_row + below[row] - drawn);
    drawn = before_row + below[row];
    for (std::size_t ix = s.own_lo; ix < s.own_hi; ++ix)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = ElasticBox::dof(ix + nxn * row, c);
        if (!fixed[i]) x[i] = uni(rng), ++drawn;
      }
    before_row += total[row];
  }
  return x;
}

/// The power iterations' inner product sum_i w_i x_i y_i (w = 1 without mass, else the node's mass), summed
/// per x node plane of the whole box in DOF order and then over the planes in order: the same sums in the
/// same order whether the box is whole or split into slabs over processes (each rank sums its owned planes;
/// the ranks' plane sums meet by a sum in which every plane has one nonzero term), so the estimates, and the
/// steps, are equal bit for bit.
fem::InnerProduct plane_ordered_dot(const ElasticBox& box, const std::vector<double>* mass) {
  return [&box, mass](const std::vector<double>& x, const std::vector<double>& y) {
    const Halo* halo = box.halo();
    const BoxGrid& g = box.grid();
    const std::size_t nxn = g.nxn(), rows = g.nyn() * g.nzn();
    const std::size_t lo = halo ? halo->layout().own_lo : 0, hi = halo ? halo->layout().own_hi : nxn;
    const std::size_t first = halo ? halo->layout().global_plane(0) : 0;
    std::vector<double> plane(halo ? halo->global_grid().nxn() : nxn, 0.0);
    for (std::size_t row = 0; row < rows; ++row)
      for (std::size_t ix = lo; ix < hi; ++ix) {
        const std::size_t node = ix + nxn * row;
        const double w = mass ? (*mass)[node] : 1.0;
        double& p = plane[first + ix];
        for (std::size_t c = 0; c < 3; ++c) p += w * x[3 * node + c] * y[3 * node + c];
      }
    if (halo) halo->sum_in_place(plane);
    double sum = 0;
    for (double p : plane) sum += p;
    return sum;
  };
}

/// On a slab, a per-node flag at the ghost nodes replaced by the flag of the rank that owns each.
void take_owners_flags(const ElasticBox& box, std::vector<std::uint8_t>& node_flag) {
  if (!box.halo()) return;
  std::vector<double> v(box.n_dofs(), 0.0);
  for (std::size_t nd = 0; nd < node_flag.size(); ++nd) v[ElasticBox::dof(nd, 0)] = node_flag[nd];
  box.halo()->update_ghosts(v.data());
  for (std::size_t nd = 0; nd < node_flag.size(); ++nd) node_flag[nd] = v[ElasticBox::dof(nd, 0)] != 0;
}

/// omega_max^2 of M^-1 K: power iteration (fem/largest_eigenvalue.hpp) on the symmetric
/// S = M^-1/2 K M^-1/2 (same spectrum) with `minus_k(z, y)` doing y -= K z, from a start vector that is zero
/// on the constrained DOFs. On a slab, z's ghosts come from their owners before each product.
template <class Product>
double power_iteration(const ElasticBox& box, int iterations, Product&& minus_k) {
  const std::size_t n = box.n_dofs();
  const auto& m = box.node_mass_kg();
  const auto& fixed = box.constrained();
  std::vector<double> z(n);
  const auto product = [&](const std::vector<double>& x, std::vector<double>& y) {  // y = S x
    for (std::size_t i = 0; i < n; ++i) z[i] = fixed[i] ? 0.0 : x[i] / std::sqrt(m[i / 3]);
    if (box.halo()) box.halo()->update_ghosts(z.data());
    std::fill(y.begin(), y.end(), 0.0);
    minus_k(z.data(), y.data());
    for (std::size_t i = 0; i < n; ++i) y[i] = fixed[i] ? 0.0 : -y[i] / std::sqrt(m[i / 3]);
  };
  return fem::power_iteration_largest(start_vector(box, 12345), iterations, product, {}, plane_ordered_dot(box, nullptr));
}

}  // namespace

double max_eigenvalue(const ElasticBox& box, int iterations, bool damped_only) {
  return power_iteration(box, iterations, [&](const double* z, double* y) {
    if (damped_only)
      box.subtract_damped_internal_force(z, y);
    else
      box.subtract_internal_force(z, nullptr, y);
  });
}

double max_eigenvalue(const ElasticBox& box, const ElementSet& set, int iterations) {
  return power_iteration(box, iterations, [&](const double* z, double* y) { box.subtract_internal_force(set, z, nullptr, y); });
}

double stable_step_s(const ElasticBox& box, double lambda_max, double tau) {
  const double w = std::sqrt(lambda_max);
  double beta = 0;
  bool all_damped = true;
  for (const auto& r : box.regions()) beta = std::max(beta, r.beta_s), all_damped = all_damped && r.beta_s > 0;
  if (beta == 0) return 2 / w;
  const double wd = all_damped ? w : std::sqrt(1.05 * max_eigenvalue(box, kStabilityIterations, true));
  if (tau > 0) return std::min(2 / w, 2 / (wd * std::sqrt(1 + beta / tau)));  // band-limited damping (header)
  // The lagged limit of fem::lagged_damping_limit_s in the form 2 / w (sqrt(1 + xi^2) - xi): the same value
  // but for rounding, and the box's steps (and its results to the last digit) are those of this form.
  const double xi = beta * wd / 2;
  return std::min(2 / w, 2 / wd * (std::sqrt(1 + xi * xi) - xi));
}

LtsChebyshev lts_chebyshev(int p, double nu) {
  LtsChebyshev c;
  c.delta = 1 + nu / (double(p) * p);
  double t0 = 1, t1 = c.delta, u0 = 1, u1 = 2 * c.delta;  // T_0, T_1, U_0, U_1 at delta
  for (int m = 1; m < p; ++m) {
    const double t2 = 2 * c.delta * t1 - t0, u2 = 2 * c.delta * u1 - u0;
    t0 = t1, t1 = t2, u0 = u1, u1 = u2;
  }
  c.t_p = t1;                                    // T_p(delta)
  c.slope = c.delta * p * u0 / c.t_p;            // P'(1) = delta T_p'(delta) / T_p(delta), T_p' = p U_{p-1}
  if (p == 1) c.slope = c.delta / c.t_p;         // U_0 = 1: the loop above did not run
  return c;
}

LtsPlan plan_local_time_stepping(const ElasticBox& box, const std::vector<std::uint8_t>& fine, double safety, double dt_s,
                                 double lambda_max, double tau) {
  std::size_t n_fine = 0;
  std::vector<std::uint8_t> coarse(fine.size());
  for (std::size_t e = 0; e < fine.size(); ++e) coarse[e] = !fine[e], n_fine += fine[e] && !box.is_void(e);
  if (!(lambda_max > 0)) lambda_max = max_eigenvalue(box);
  const double lambda_c = max_eigenvalue(box, box.element_set(coarse));
  LtsPlan plan = lts_plan(stable_step_s(box, 1.05 * lambda_c, tau), 2 / std::sqrt(1.05 * lambda_max), safety, dt_s);
  plan.n_fine_elements = n_fine;
  return plan;
}

LtsPlan lts_plan(double coarse_stable_dt_s, double fine_stable_dt_s, double safety, double dt_s) {
  LtsPlan plan;
  plan.coarse_stable_dt_s = coarse_stable_dt_s, plan.fine_stable_dt_s = fine_stable_dt_s;
  plan.dt_s = dt_s > 0 ? dt_s : safety * plan.coarse_stable_dt_s;
  // A step above the coarse elements' own limit is unstable whatever the substeps: refused before they are
  // counted (a step of seconds would ask for tens of thousands of them).
  if (plan.dt_s > plan.coarse_stable_dt_s)
    throw InputError("--dt-s", fmt::format("{:.4g} s is above the stable step {:.4g} s of the soil's elements (the road's "
                                           "are substepped): give at most {:.4g} s, or 0 for 0.9 of it",
                                           plan.dt_s, plan.coarse_stable_dt_s, plan.coarse_stable_dt_s));
  plan.substeps = lts_substeps(plan.dt_s, plan.fine_stable_dt_s, safety);
  return plan;
}

int lts_substeps(double dt_s, double fine_stable_dt_s, double safety) {
  // The fine modes stay stable while dt^2 omega^2 <= 2 (1 + 1 / delta) P'(1) (see fine_substeps); P'(1) ~ p^2.
  const double need = dt_s * dt_s / (safety * safety * fine_stable_dt_s * fine_stable_dt_s) * 4;
  int p = std::max(1, int(std::ceil(dt_s / (safety * fine_stable_dt_s) - 1e-9)));
  for (;; ++p) {
    const auto c = lts_chebyshev(p, kLtsNu);
    if (2 * (1 + 1 / c.delta) * c.slope >= need) return p;
  }
}

void ExplicitStepper::init_factors(double tau) {
  require(tau >= 0, "damping cut-off", "the low-pass time constant must not be negative");
  tau_ = tau, relax_ = tau > 0 ? std::exp(-dt_ / (2 * tau)) : 0;  // the stages' T = 2 tau (header)
  if (tau > 0) vf_.assign(box_.n_dofs(), 0), w2_.assign(box_.n_dofs(), 0);
  if (box_.halo()) v_halo_ = box_.halo()->upper_plane_pattern();
  const std::size_t n = box_.n_dofs();
  u_.assign(n, 0), u_prev_.assign(n, 0), v_.assign(n, 0), v_prev_.assign(n, 0), r_.assign(n, 0);
  a_.assign(n, 0), b_.assign(n, 0);
  // The perfectly matched layer's real stretch scales its nodes' mass (perfectly_matched_layer.hpp).
  mass_ = box_.node_mass_kg();
  if (box_.pml()) {
    pml_ = box_.pml()->initial_state(dt_);
    for (std::size_t i = 0; i < mass_.size(); ++i) mass_[i] *= box_.pml()->mass_scale()[i];
  }
  const auto& m = mass_;
  const auto& d = box_.dashpot_n_s_m();
  for (std::size_t i = 0; i < n; ++i) {
    if (box_.constrained()[i]) continue;  // a = b = 0 keeps v = 0
    const double den = m[i / 3] + 0.5 * dt_ * d[i];
    a_[i] = (m[i / 3] - 0.5 * dt_ * d[i]) / den;
    b_[i] = dt_ / den;
  }
}

ExplicitStepper::ExplicitStepper(const ElasticBox& box, double dt_s, double lambda_max, double tau)
    : box_(box), dt_(dt_s) {
  if (!(lambda_max > 0)) lambda_max = max_eigenvalue(box);
  dt_stable_ = stable_step_s(box, 1.05 * lambda_max, tau);
  require(dt_s > 0 && dt_s <= dt_stable_, "--dt-s",
          fmt::format("the explicit step {:.4g} s is above the stable limit {:.4g} s of this mesh and damping", dt_s,
                      dt_stable_));
  init_factors(tau);
}

ExplicitStepper::ExplicitStepper(const ElasticBox& box, double dt_s, const LocalTimeStepping& lts, double tau)
    : box_(box), dt_(dt_s), p_(lts.substeps) {
  require(dt_s > 0, "--dt-s", "must be positive");
  init_factors(tau);
  const std::vector<std::uint8_t> coarse = init_local_time_stepping(lts);
  // Stability: the coarse step's damped bound (the soil's beta), and the LTS operator's spectrum (undamped).
  dt_stable_ = lts.coarse_stable_dt_s > 0 ? lts.coarse_stable_dt_s
                                          : stable_step_s(box, 1.05 * max_eigenvalue(box, box.element_set(coarse)), tau);
  // Power iteration finds the eigenvalue of largest modulus: a large negative one (fine modes beyond their
  // limit make A_p negative, an exponential growth) fails as surely as one above 4 / dt^2.
  const double lambda_lts = 1.05 * std::abs(lts_operator_eigenvalue(kStabilityIterations));
  lts_ratio_ = dt_ * dt_ * lambda_lts / 4;
  require(dt_s <= dt_stable_ && lts_ratio_ < 1, "--dt-s",
          fmt::format("the explicit step {:.4g} s with {} substeps is unstable (coarse limit {:.4g} s; dt^2 lambda / 4 of "
                      "the local time stepping operator {:.3g}, must stay below 1)",
                      dt_s, p_, dt_stable_, lts_ratio_));
}

ExplicitStepper::ExplicitStepper(const ElasticBox& box, double dt_s, const LocalTimeStepping* lts, double tau,
                                 Unchecked)
    : box_(box), dt_(dt_s), dt_stable_(dt_s), p_(lts ? lts->substeps : 1) {
  init_factors(tau);
  if (lts) init_local_time_stepping(*lts);
}

ExplicitStepper ExplicitStepper::unchecked(const ElasticBox& box, double dt_s, const LocalTimeStepping* lts,
                                           double damping_tau_s) {
  return ExplicitStepper(box, dt_s, lts, damping_tau_s, Unchecked{});
}

std::vector<std::uint8_t> ExplicitStepper::init_local_time_stepping(const LocalTimeStepping& lts) {
  const ElasticBox& box = box_;
  const BoxGrid& g = box.grid();
  if (lts.fine_element.size() != g.n_elements() || lts.substeps < 1)
    throw std::invalid_argument("ExplicitStepper: local time stepping needs one flag per element and substeps >= 1");
  const std::size_t N = std::size_t(g.order);
  auto for_nodes = [&](std::size_t e, auto&& fn) {
    const std::size_t ex = e % g.nex(), ey = (e / g.nex()) % g.ney(), ez = e / (g.nex() * g.ney());
    for (std::size_t c = 0; c <= N; ++c)
      for (std::size_t b = 0; b <= N; ++b)
        for (std::size_t a = 0; a <= N; ++a) fn(g.node(ex * N + a, ey * N + b, ez * N + c));
  };
  std::vector<std::uint8_t> fine_node(g.n_nodes(), 0), touch(g.n_elements(), 0), sub_node(g.n_nodes(), 0);
  std::vector<std::uint8_t> coarse(g.n_elements(), 0);
  for (std::size_t e = 0; e < g.n_elements(); ++e) {
    if (box.is_void(e)) continue;
    coarse[e] = !lts.fine_element[e];
    if (!lts.fine_element[e]) continue;
    require(box.regions()[box.region_of(e)].beta_s == 0 &&
                (!box.is_layered(e) || [&] {
                  for (int k = 0; k <= g.order; ++k)
                    if (box.regions()[box.level_region(e, k)].beta_s != 0) return false;
                  return true;
                }()),
            "local time stepping", "the fine elements (the road) must be undamped");
    for_nodes(e, [&](std::size_t nd) { fine_node[nd] = 1; });
  }
  // A ghost node may be fine through an element of the rank that owns it: its owner knows.
  take_owners_flags(box, fine_node);
  for (std::size_t e = 0; e < g.n_elements(); ++e) {
    if (box.is_void(e)) continue;
    for_nodes(e, [&](std::size_t nd) { touch[e] = touch[e] || fine_node[nd]; });
    if (touch[e]) for_nodes(e, [&](std::size_t nd) { sub_node[nd] = 1; });
  }
  touch_fine_ = box.element_set(touch);
  if (box.halo()) {
    // The substeps exchange the increment d at the substep nodes of the ghost planes only: the owners' flags
    // say which (a ghost's own flag can miss an element of another rank; the nodes it misses are not read).
    std::vector<std::uint8_t> owner_flag = sub_node;
    take_owners_flags(box, owner_flag);
    sub_halo_ = box.halo()->pattern(owner_flag);
  }
  for (std::size_t nd = 0; nd < g.n_nodes(); ++nd)
    for (int c = 0; c < 3; ++c) {
      if (fine_node[nd]) fine_dofs_.push_back(ElasticBox::dof(nd, c));
      if (sub_node[nd]) sub_dofs_.push_back(ElasticBox::dof(nd, c));
    }
  const std::size_t n = box.n_dofs();
  uc_.assign(n, 0), zf_.assign(n, 0), y_.assign(n, 0), d_.assign(n, 0), d_prev_.assign(n, 0), w_.assign(n, 0);
  const auto ch = lts_chebyshev(p_, kLtsNu);
  lts_delta_ = ch.delta, lts_alpha_ = dt_ * dt_ / (2 * ch.slope);
  return coarse;
}

void ExplicitStepper::fine_substeps(const double* u, std::vector<double>& r) {
  // Stabilised LF-LTS (Grote, Michel and Sauter, Math. Comp. 90 (2021) 2603, with the damped Chebyshev
  // polynomial of Carle, Hochbruck and Sturm 2020) in the increment d = z - u_n, B = M^-1 K P, g = w - B u_n:
  //   d_1 = delta alpha g,  d_{m+1} = 2 delta d_m - d_{m-1} + 2 delta alpha (T_m(delta) g - B d_m),
  //   a_n = 2 d_p / (dt^2 T_p(delta)),  delta = 1 + nu / p^2,  alpha = dt^2 T_p(delta) / (2 delta T_p'(delta)).
  // nu = 0 is Diaz and Grote's scheme, whose fine modes can sit exactly on the stability limit; nu > 0 keeps
  // them below it by the factor (1 + 1 / T_p(delta)) / 2. Each substep is one product over the elements that
  // touch a fine DOF: T_m g - B d_m = T_m w - B (T_m u_n + d_m).
  const auto& m = mass_;
  const auto& fixed = box_.constrained();
  const long ns = long(sub_dofs_.size()), nf = long(fine_dofs_.size());
#pragma omp parallel for schedule(static) if (ns >= 20000)
  for (long k = 0; k < ns; ++k) {
    const std::size_t i = sub_dofs_[std::size_t(k)];
    w_[i] = fixed[i] ? 0.0 : r[i] / m[i / 3];
    d_[i] = 0, d_prev_[i] = 0;
  }
  double t_prev = 1, t_cur = 1;  // T_{m-1}(delta), T_m(delta); T_{-1} is not used
  for (int s = 0; s < p_; ++s) {
#pragma omp parallel for schedule(static) if (nf >= 20000)
    for (long k = 0; k < nf; ++k) {
      const std::size_t i = fine_dofs_[std::size_t(k)];
      zf_[i] = t_cur * u[i] + d_[i];
    }
#pragma omp parallel for schedule(static) if (ns >= 20000)
    for (long k = 0; k < ns; ++k) y_[sub_dofs_[std::size_t(k)]] = 0;
    box_.subtract_internal_force(touch_fine_, zf_.data(), nullptr, y_.data());
    const double c = 2 * lts_delta_ * lts_alpha_;
#pragma omp parallel for schedule(static) if (ns >= 20000)
    for (long k = 0; k < ns; ++k) {
      const std::size_t i = sub_dofs_[std::size_t(k)];
      const double acc = fixed[i] ? 0.0 : t_cur * w_[i] + y_[i] / m[i / 3];
      const double dn = s == 0 ? 0.5 * c * acc : 2 * lts_delta_ * d_[i] - d_prev_[i] + c * acc;
      d_prev_[i] = d_[i], d_[i] = dn;
    }
    if (box_.halo()) box_.halo()->update_ghosts(d_.data(), sub_halo_);
    const double t_next = s == 0 ? lts_delta_ : 2 * lts_delta_ * t_cur - t_prev;
    t_prev = t_cur, t_cur = t_next;
  }
  const double scale = 2 / (dt_ * dt_ * t_cur);  // t_cur = T_p(delta)
#pragma omp parallel for schedule(static) if (ns >= 20000)
  for (long k = 0; k < ns; ++k) {
    const std::size_t i = sub_dofs_[std::size_t(k)];
    r[i] = fixed[i] ? 0.0 : m[i / 3] * scale * d_[i];
  }
}

double ExplicitStepper::lts_operator_eigenvalue(int iterations) {
  // The LTS scheme is u_{n+1} - 2 u_n + u_{n-1} = -dt^2 A_p u_n with A_p M-symmetric (Diaz and Grote 2009,
  // section 3); its largest eigenvalue by power iteration in the M inner product.
  const std::size_t n = box_.n_dofs();
  const auto& m = mass_;
  const auto& fixed = box_.constrained();
  std::vector<double> r(n), xg(n);
  const auto product = [&](const std::vector<double>& x, std::vector<double>& y) {  // y = A_p x
    xg = x;
    if (box_.halo()) box_.halo()->update_ghosts(xg.data());  // a slab's ghosts from their owners
    for (std::size_t i = 0; i < n; ++i) uc_[i] = xg[i];
    for (std::size_t i : fine_dofs_) uc_[i] = 0;
    std::fill(r.begin(), r.end(), 0.0);
    box_.subtract_internal_force(uc_.data(), nullptr, r.data());
    fine_substeps(xg.data(), r);  // r = M a = -M A_p x
    for (std::size_t i = 0; i < n; ++i) y[i] = fixed[i] ? 0.0 : -r[i] / m[i / 3];
  };
  return fem::power_iteration_largest(start_vector(box_, 54321), iterations, product, {}, plane_ordered_dot(box_, &m));
}

void ExplicitStepper::update(std::size_t n) {
  // r_ holds the forces of step n except the dashpots, which are centred (a_, b_).
  const double e = relax_;
  const bool band = tau_ > 0;
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad) if (n >= 100000)
  for (std::size_t i = 0; i < n; ++i) {
    v_[i] = a_[i] * v_prev_[i] + b_[i] * r_[i];
    u_prev_[i] = u_[i];
    u_[i] += dt_ * v_[i];
    if (band) {  // the first stage from w = 2 w1 - w2: one array less to carry
      const double w1 = e * 0.5 * (vf_[i] + w2_[i]) + (1 - e) * v_[i];
      w2_[i] = e * w2_[i] + (1 - e) * w1;
      vf_[i] = 2 * w1 - w2_[i];
    }
    bad |= !std::isfinite(v_[i]);
  }
  t_ += dt_;
  non_finite_ = bad != 0;
}

void ExplicitStepper::step(const std::vector<std::pair<std::size_t, double>>& f_ext) {
  const std::size_t n = u_.size();
  const auto& kb = box_.boundary_spring_n_m();
  std::swap(v_prev_, v_);  // v_prev_ = v_{n-1/2}
  const bool lts = !fine_dofs_.empty();
  // The coarse step sees u with its fine DOFs zeroed; the substeps add the fine part (see the header).
#pragma omp parallel if (n >= 100000)
  {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      r_[i] = 0;
      if (lts) uc_[i] = u_[i];
    }
    if (lts) {
      const long nf = long(fine_dofs_.size());
#pragma omp for schedule(static)
      for (long k = 0; k < nf; ++k) uc_[fine_dofs_[std::size_t(k)]] = 0;
    }
  }
  for (const auto& [i, f] : f_ext) r_[i] += f;
  const double* damped_velocity = tau_ > 0 ? vf_.data() : v_prev_.data();  // beta K acts on it
  if (lts) {
    box_.subtract_internal_force(uc_.data(), damped_velocity, r_.data());
#pragma omp parallel for schedule(static) if (n >= 100000)
    for (std::size_t i = 0; i < n; ++i) r_[i] -= kb[i] * u_[i];
    fine_substeps(u_.data(), r_);
  } else {
    box_.subtract_internal_force(u_.data(), damped_velocity, r_.data());
#pragma omp parallel for schedule(static) if (n >= 100000)
    for (std::size_t i = 0; i < n; ++i) r_[i] -= kb[i] * u_[i];
  }
  // With local time stepping the layer reads u with the fine DOFs zeroed, as the coarse step's stiffness does:
  // its correction acts at the coarse step, and on the fine DOFs' motion, whose modes the substeps hold near
  // their stability limit, any coarse-step stiffness grows without bound. The fine DOFs in the layer keep the
  // layer's mass scale and damping e1 M, and the forces of the stretched soil around them: a damped,
  // unstretched road there.
  if (box_.pml())
    box_.pml()->add_forces(box_, fine_dofs_.empty() ? u_.data() : uc_.data(),
                           box_.has_damping() ? damped_velocity : nullptr, pml_, r_.data());
  update(n);
  if (const Halo* halo = box_.halo()) {  // a slab's ghosts from their owners (slab_partition.hpp)
    halo->update_ghosts(u_.data());
    if (tau_ > 0) {
      // The elements read the damped velocity (the stages' output); the velocity itself only where receivers
      // read it, in the owned elements: their one ghost plane is the upper one.
      halo->update_ghosts(vf_.data());
      halo->update_ghosts(v_.data(), v_halo_);
    } else {
      halo->update_ghosts(v_.data());
    }
  }
  ++steps_;
  if (non_finite_) report_non_finite(f_ext);
}

std::string ExplicitStepper::dof_position(std::size_t dof) const {
  const BoxGrid& g = box_.grid();
  const std::size_t node = dof / 3, ix = node % g.nxn(), iy = (node / g.nxn()) % g.nyn(), iz = node / (g.nxn() * g.nyn());
  const auto xs = node_coordinates(g.x_m, box_.gll()), ys = node_coordinates(g.y_m, box_.gll()),
             zs = node_coordinates(g.z_m, box_.gll());
  return fmt::format("node at x = {:.3f}, y = {:.3f}, z = {:.3f} m, {} direction", xs[ix], ys[iy], zs[iz], "xyz"[dof % 3]);
}

void ExplicitStepper::report_non_finite(const std::vector<std::pair<std::size_t, double>>& f_ext) const {
  // The time and step are those of the step just taken (its loads act at t - dt).
  for (const auto& [i, f] : f_ext)
    if (!std::isfinite(f))
      throw std::runtime_error(fmt::format(
          "the ground motion became non-finite at t = {:.6g} s (step {}): the load on the {} is {} at t = {:.6g} s; "
          "check the force file",
          t_, steps_, dof_position(i), f, t_ - dt_));
  std::size_t first = 0;
  while (first < v_.size() && std::isfinite(v_[first])) ++first;
  throw std::runtime_error(fmt::format(
      "the ground motion became non-finite at t = {:.6g} s (step {}), first at the {}: the explicit step {:.4g} s is "
      "unstable for this model (stable estimate {:.4g} s){}; give a smaller --dt-s",
      t_, steps_, dof_position(first), dt_, dt_stable_,
      p_ > 1 ? fmt::format(", the road's elements taking {} substeps", p_) : std::string()));
}

void ExplicitStepper::write_state(CheckpointWriter& w) const {
  w.put(t_), w.put(std::uint64_t(steps_));
  w.put(std::span<const double>(u_)), w.put(std::span<const double>(u_prev_));
  w.put(std::span<const double>(v_)), w.put(std::span<const double>(v_prev_));
  w.put(std::span<const double>(vf_)), w.put(std::span<const double>(w2_));
  if (box_.pml()) PerfectlyMatchedLayer::write_state(pml_, w);
}

void ExplicitStepper::read_state(CheckpointReader& r) {
  t_ = r.get_double(), steps_ = std::size_t(r.get_u64());
  r.get_into(u_), r.get_into(u_prev_), r.get_into(v_), r.get_into(v_prev_), r.get_into(vf_);
  r.get_into(w2_);
  if (box_.pml()) PerfectlyMatchedLayer::read_state(pml_, r);
}

double ExplicitStepper::energy_j() const {
  const std::size_t n = u_.size();
  std::vector<double> vc(n), ku(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) vc[i] = 0.5 * (v_[i] + v_prev_[i]);
  box_.subtract_internal_force(u_prev_.data(), nullptr, ku.data());
  double e = 0;
  const auto& m = box_.node_mass_kg();
  const Halo* halo = box_.halo();
  for (std::size_t i = 0; i < n; ++i)
    if (!box_.constrained()[i] && (!halo || halo->owns_dof(i)))
      e += 0.5 * m[i / 3] * vc[i] * vc[i] - 0.5 * u_prev_[i] * ku[i];
  return halo ? halo->sum(e) : e;
}

}  // namespace roadvib::sem
