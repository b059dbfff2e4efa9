// Leapfrog with centred dashpot blocks on curved spectral elements, its stable step, and the receivers'
// location and recording (curved_stepper.hpp).
#include "roadvib/curved_sem/curved_stepper.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/fem/largest_eigenvalue.hpp"
#include "roadvib/fem/stable_step.hpp"
#include "roadvib/sem/explicit_stepper.hpp"

namespace roadvib::curved_sem {

namespace {

/// omega_max^2 of M^-1 K over the elements of `subset`: power iteration on the symmetric S = M^-1/2 K M^-1/2 (the
/// same spectrum), zero on the constrained DOFs.
double subset_max_eigenvalue(const CurvedElastic& model, const std::vector<std::vector<std::uint32_t>>& subset, int iterations) {
  const std::size_t n = model.n_dofs();
  const auto& m = model.node_mass_kg();
  const auto& fixed = model.constrained();
  std::vector<double> z(n);
  const auto product = [&](const std::vector<double>& x, std::vector<double>& y) {
    for (std::size_t i = 0; i < n; ++i) z[i] = fixed[i] ? 0.0 : x[i] / std::sqrt(m[i / 3]);
    std::fill(y.begin(), y.end(), 0.0);
    model.subtract_internal_force(subset, z.data(), nullptr, y.data());
    for (std::size_t i = 0; i < n; ++i) y[i] = fixed[i] ? 0.0 : -y[i] / std::sqrt(m[i / 3]);
  };
  return fem::power_iteration_largest(fem::start_vector(n, 12345, &fixed), iterations, product);
}

}  // namespace

double max_eigenvalue(const CurvedElastic& model, int iterations) {
  return subset_max_eigenvalue(model, model.colours(), iterations);
}

double stable_step_s(const CurvedElastic& model, double lambda_max, double tau_s) {
  const double w = std::sqrt(lambda_max);
  if (!model.has_damping()) return 2 / w;
  if (tau_s > 0) return 2 / (w * std::sqrt(1 + model.beta_max_s() / tau_s));
  return fem::lagged_damping_limit_s(w, model.beta_max_s() * w / 2);
}

sem::LtsPlan plan_local_time_stepping(const CurvedElastic& model, const std::vector<std::uint8_t>& fine, double safety,
                                      double dt_s, double lambda_max, double tau_s) {
  std::vector<std::uint8_t> coarse(fine.size());
  for (std::size_t e = 0; e < fine.size(); ++e) coarse[e] = !fine[e];
  const double lambda_c = subset_max_eigenvalue(model, model.colour_subset(coarse), 60);  // the coarse elements alone
  auto plan = sem::lts_plan(stable_step_s(model, 1.05 * lambda_c, tau_s), 2 / std::sqrt(1.05 * lambda_max), safety, dt_s);
  for (auto f : fine) plan.n_fine_elements += f;
  return plan;
}

CurvedStepper::CurvedStepper(const CurvedElastic& model, double dt_s, double lambda_max, double tau_s)
    : model_(model), dt_(dt_s), dt_stable_(stable_step_s(model, 1.05 * lambda_max, tau_s)) {
  require(dt_s > 0 && dt_s <= dt_stable_, "--dt-s",
          fmt::format("the explicit step {:.4g} s is above the stable limit {:.4g} s of this mesh and damping", dt_s,
                      dt_stable_));
  init(tau_s);
}

CurvedStepper::CurvedStepper(const CurvedElastic& model, double dt_s, double tau_s, const std::vector<std::uint8_t>& fine,
                             int substeps)
    : model_(model), dt_(dt_s), dt_stable_(0), p_(substeps) {
  require(dt_s > 0, "--dt-s", "must be positive");
  init(tau_s);
  const std::size_t n = model.n_dofs(), nn = model.mesh().nodes.size(), ppe = model.mesh().points_per_element();
  std::vector<std::uint8_t> fine_node(nn, 0), sub_node(nn, 0), touch(model.n_elements(), 0);
  for (std::size_t e = 0; e < model.n_elements(); ++e) {
    if (!fine[e]) continue;
    require(model.beta_s(e) == 0, "local time stepping", "the fine elements (the road) must be undamped");
    for (std::size_t q = 0; q < ppe; ++q) fine_node[model.mesh().element(e)[q]] = 1;
  }
  for (std::size_t e = 0; e < model.n_elements(); ++e) {
    for (std::size_t q = 0; q < ppe; ++q) touch[e] = touch[e] || fine_node[model.mesh().element(e)[q]];
    if (touch[e])
      for (std::size_t q = 0; q < ppe; ++q) sub_node[model.mesh().element(e)[q]] = 1;
  }
  touch_fine_ = model.colour_subset(touch);
  for (std::size_t nd = 0; nd < nn; ++nd)
    for (std::size_t c = 0; c < 3; ++c) {
      if (fine_node[nd]) fine_dofs_.push_back(3 * nd + c);
      if (sub_node[nd]) sub_dofs_.push_back(3 * nd + c);
    }
  uc_.assign(n, 0), zf_.assign(n, 0), y_.assign(n, 0), d_.assign(n, 0), d_prev_.assign(n, 0), wl_.assign(n, 0);
  const auto ch = sem::lts_chebyshev(p_, sem::kLtsNu);
  lts_delta_ = ch.delta, lts_alpha_ = dt_ * dt_ / (2 * ch.slope);
  // Stability of the whole scheme: dt^2 lambda(A_p) / 4 < 1, and the coarse elements' damped bound.
  const double lambda_lts = 1.05 * std::abs(lts_operator_eigenvalue(60));
  const double ratio = dt_ * dt_ * lambda_lts / 4;
  dt_stable_ = dt_ / std::sqrt(ratio);  // where the ratio would reach 1 at these substeps (indicative)
  require(ratio < 1, "--dt-s",
          fmt::format("the explicit step {:.4g} s with {} substeps is unstable (dt^2 lambda / 4 of the local time stepping "
                      "operator {:.3g}, must stay below 1)", dt_s, p_, ratio));
}

void CurvedStepper::init(double tau_s) {
  if (tau_s > 0 && model_.has_damping()) decay_ = std::exp(-dt_ / (2 * tau_s));
  const auto& model = model_;
  const std::size_t n = model.n_dofs();
  u_.assign(n, 0.0), u_prev_ = v_ = v_prev_ = r_ = u_;
  if (decay_ > 0) w1_ = w2_ = w_ = u_;
  a_.assign(n, 0.0), b_.assign(n, 0.0);
  const auto& m = model.node_mass_kg();
  const auto& layer = model.layer_damping_n_s_m();
  for (std::size_t i = 0; i < n; ++i) {
    if (model.constrained()[i]) continue;  // a = b = 0 keeps v = 0
    const double c = layer.empty() ? 0.0 : layer[i / 3], den = m[i / 3] + 0.5 * dt_ * c;
    a_[i] = (m[i / 3] - 0.5 * dt_ * c) / den, b_[i] = dt_ / den;
  }
  const auto& blocks = model.dashpot_blocks();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const auto& b = blocks[k];
    Eigen::Matrix3d C;
    C << b[0], b[3], b[5], b[3], b[1], b[4], b[5], b[4], b[2];
    const std::size_t node = model.dashpot_nodes()[k];
    if (!layer.empty()) C += layer[node] * Eigen::Matrix3d::Identity();
    Eigen::Matrix3d L = C / 2, Rm = -C / 2;
    for (int c = 0; c < 3; ++c) {
      L(c, c) += m[node] / dt_, Rm(c, c) += m[node] / dt_;
    }
    // A constrained component stays zero: its row and column leave the solve (an identity row, zero right side).
    for (int c = 0; c < 3; ++c)
      if (model.constrained()[3 * node + std::size_t(c)]) {
        L.row(c).setZero(), L.col(c).setZero(), L(c, c) = 1;
        Rm.row(c).setZero(), Rm.col(c).setZero();
      }
    const Eigen::Matrix3d Li = L.inverse();
    std::array<double, 9> li, rm;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) li[std::size_t(3 * r + c)] = Li(r, c), rm[std::size_t(3 * r + c)] = Rm(r, c);
    lhs_inv_.push_back(li), rhs_.push_back(rm);
  }
}

void CurvedStepper::step(const std::vector<std::pair<std::size_t, double>>& f_ext) {
  const std::size_t n = u_.size();
  std::fill(r_.begin(), r_.end(), 0.0);
  for (const auto& [dof, F] : f_ext) r_[dof] += F;
  if (decay_ > 0)
    for (std::size_t i = 0; i < n; ++i) w_[i] = 2 * w1_[i] - w2_[i];
  const bool lts = !fine_dofs_.empty();
  if (lts) {
    uc_ = u_;
    for (std::size_t i : fine_dofs_) uc_[i] = 0;
  }
  model_.subtract_internal_force(lts ? uc_.data() : u_.data(), !model_.has_damping() ? nullptr : decay_ > 0 ? w_.data() : v_.data(),
                                 r_.data());
  const auto& springs = model_.spring_blocks();
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const std::size_t d = 3 * std::size_t(model_.dashpot_nodes()[k]);
    const auto& b = springs[k];
    const double* x = u_.data() + d;
    r_[d] -= b[0] * x[0] + b[3] * x[1] + b[5] * x[2];
    r_[d + 1] -= b[3] * x[0] + b[1] * x[1] + b[4] * x[2];
    r_[d + 2] -= b[5] * x[0] + b[4] * x[1] + b[2] * x[2];
  }
  if (lts) fine_substeps(u_.data(), r_);
  v_prev_ = v_;
  u_prev_ = u_;
  // Nodes without dashpots: v += dt / m r; the dashpot nodes are solved afterwards from the old velocity.
  for (std::size_t i = 0; i < n; ++i) v_[i] = a_[i] * v_[i] + b_[i] * r_[i];
  const auto& nodes = model_.dashpot_nodes();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const std::size_t d = 3 * std::size_t(nodes[k]);
    const auto& R = rhs_[k];
    const auto& L = lhs_inv_[k];
    double b[3];
    for (int r = 0; r < 3; ++r) {
      b[r] = r_[d + std::size_t(r)] * (model_.constrained()[d + std::size_t(r)] ? 0.0 : 1.0);
      for (int c = 0; c < 3; ++c) b[r] += R[std::size_t(3 * r + c)] * v_prev_[d + std::size_t(c)];
    }
    for (int r = 0; r < 3; ++r)
      v_[d + std::size_t(r)] = L[std::size_t(3 * r)] * b[0] + L[std::size_t(3 * r + 1)] * b[1] + L[std::size_t(3 * r + 2)] * b[2];
  }
  for (std::size_t i = 0; i < n; ++i) u_[i] += dt_ * v_[i];
  if (decay_ > 0)
    for (std::size_t i = 0; i < n; ++i) {
      w1_[i] = decay_ * w1_[i] + (1 - decay_) * v_[i];
      w2_[i] = decay_ * w2_[i] + (1 - decay_) * w1_[i];
    }
  t_ += dt_;
}

void CurvedStepper::fine_substeps(const double* u, std::vector<double>& r) {
  // The box's stabilised LF-LTS in the increment d = z - u_n (sem/explicit_stepper.cpp, fine_substeps):
  //   d_1 = delta alpha g,  d_{m+1} = 2 delta d_m - d_{m-1} + 2 delta alpha (T_m(delta) g - B d_m),
  //   a_n = 2 d_p / (dt^2 T_p(delta)),  B = M^-1 K P,  g = w - B u_n,  w = M^-1 r.
  const auto& m = model_.node_mass_kg();
  const auto& fixed = model_.constrained();
  for (std::size_t i : sub_dofs_) wl_[i] = fixed[i] ? 0.0 : r[i] / m[i / 3], d_[i] = 0, d_prev_[i] = 0;
  double t_prev = 1, t_cur = 1;  // T_{m-1}(delta), T_m(delta)
  for (int s = 0; s < p_; ++s) {
    for (std::size_t i : fine_dofs_) zf_[i] = t_cur * u[i] + d_[i];
    for (std::size_t i : sub_dofs_) y_[i] = 0;
    model_.subtract_internal_force(touch_fine_, zf_.data(), nullptr, y_.data());
    const double c = 2 * lts_delta_ * lts_alpha_;
    for (std::size_t i : sub_dofs_) {
      const double acc = fixed[i] ? 0.0 : t_cur * wl_[i] + y_[i] / m[i / 3];
      const double dn = s == 0 ? 0.5 * c * acc : 2 * lts_delta_ * d_[i] - d_prev_[i] + c * acc;
      d_prev_[i] = d_[i], d_[i] = dn;
    }
    const double t_next = s == 0 ? lts_delta_ : 2 * lts_delta_ * t_cur - t_prev;
    t_prev = t_cur, t_cur = t_next;
  }
  const double scale = 2 / (dt_ * dt_ * t_cur);
  for (std::size_t i : sub_dofs_) r[i] = fixed[i] ? 0.0 : m[i / 3] * scale * d_[i];
}

double CurvedStepper::lts_operator_eigenvalue(int iterations) {
  // u_{n+1} - 2 u_n + u_{n-1} = -dt^2 A_p u_n, A_p M-symmetric: its largest eigenvalue by power iteration.
  const std::size_t n = model_.n_dofs();
  const auto& m = model_.node_mass_kg();
  const auto& fixed = model_.constrained();
  std::vector<double> r(n);
  const auto product = [&](const std::vector<double>& x, std::vector<double>& y) {
    uc_ = x;
    for (std::size_t i : fine_dofs_) uc_[i] = 0;
    std::fill(r.begin(), r.end(), 0.0);
    model_.subtract_internal_force(uc_.data(), nullptr, r.data());
    fine_substeps(x.data(), r);
    for (std::size_t i = 0; i < n; ++i) y[i] = fixed[i] ? 0.0 : -r[i] / m[i / 3];
  };
  std::vector<double> weights(n);
  for (std::size_t i = 0; i < n; ++i) weights[i] = m[i / 3];
  return fem::power_iteration_largest(fem::start_vector(n, 54321, &fixed), iterations, product, weights);
}

double CurvedStepper::energy_j() const {
  const auto& m = model_.node_mass_kg();
  double kin = 0;
  for (std::size_t i = 0; i < v_.size(); ++i) kin += 0.5 * m[i / 3] * v_[i] * v_prev_[i];
  std::vector<double> ku(u_.size(), 0.0);
  model_.subtract_internal_force(u_prev_.data(), nullptr, ku.data());
  double pot = 0;
  for (std::size_t i = 0; i < u_.size(); ++i) pot -= 0.5 * u_prev_[i] * ku[i];
  return kin + pot;
}

ground::Receiver locate_receiver(const mesh::HexHemisphere& m, const CurvedElastic& model, std::string name,
                                 const std::array<double, 3>& p) {
  const auto& g = model.mesh();
  const std::size_t n = std::size_t(g.order) + 1;
  double best_out = 1e300;
  std::size_t best_e = 0;
  std::array<double, 3> best_xi{};
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (auto id : m.elements[e])
      for (int d = 0; d < 3; ++d)
        lo[std::size_t(d)] = std::min(lo[std::size_t(d)], m.nodes[id][std::size_t(d)]),
        hi[std::size_t(d)] = std::max(hi[std::size_t(d)], m.nodes[id][std::size_t(d)]);
    const double pad = 1e-6 * m.spec.radius_m + 0.05 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    bool inside = true;
    for (int d = 0; d < 3; ++d) inside = inside && p[std::size_t(d)] >= lo[std::size_t(d)] - pad && p[std::size_t(d)] <= hi[std::size_t(d)] + pad;
    if (!inside) continue;
    // Newton on x(xi) = p from the centre.
    std::array<double, 3> xi{0, 0, 0}, x;
    std::array<std::array<double, 3>, 3> J;
    for (int it = 0; it < 30; ++it) {
      quadratic_map(m, e, xi, x, J);
      Eigen::Matrix3d A;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) A(r, c) = J[std::size_t(r)][std::size_t(c)];
      const Eigen::Vector3d dx = A.lu().solve(Eigen::Vector3d(p[0] - x[0], p[1] - x[1], p[2] - x[2]));
      for (int d = 0; d < 3; ++d) xi[std::size_t(d)] = std::clamp(xi[std::size_t(d)] + dx[d], -1.5, 1.5);
      if (dx.norm() < 1e-13) break;
    }
    const double out = std::max({std::abs(xi[0]), std::abs(xi[1]), std::abs(xi[2])});
    if (out < best_out) best_out = out, best_e = e, best_xi = xi;
  }
  if (!(best_out <= 1 + 1e-8))
    throw InputError("receiver " + name, fmt::format("({:g}, {:g}, {:g}) m lies outside the hemisphere of radius {:g} m",
                                                     p[0], p[1], p[2], m.spec.radius_m));
  ground::Receiver r{std::move(name), p, {}};
  std::array<double, 3> xi;
  for (int d = 0; d < 3; ++d) xi[std::size_t(d)] = std::clamp(best_xi[std::size_t(d)], -1.0, 1.0);
  const auto la = sem::lagrange_basis(g.gll, xi[0]), lb = sem::lagrange_basis(g.gll, xi[1]),
             lc = sem::lagrange_basis(g.gll, xi[2]);
  const std::uint32_t* nodes = g.element(best_e);
  for (std::size_t c = 0; c < n; ++c)
    for (std::size_t b = 0; b < n; ++b)
      for (std::size_t a = 0; a < n; ++a) {
        const double w = la[a] * lb[b] * lc[c];
        if (std::abs(w) > 1e-14) r.weights.emplace_back(nodes[a + n * (b + n * c)], w);
      }
  return r;
}

void record_step(ground::ReceiverRecorder& recorder, const CurvedStepper& s) {
  std::vector<double> state(ground::kReceiverComponents * recorder.receivers().size(), 0.0);
  const auto &u = s.u_prev(), &v0 = s.v_half_prev(), &v1 = s.v_half();
  for (std::size_t r = 0; r < recorder.receivers().size(); ++r) {
    double* out = state.data() + ground::kReceiverComponents * r;
    for (const auto& [node, w] : recorder.receivers()[r].weights)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = 3 * node + std::size_t(c);
        out[c] += w * u[i];
        out[3 + c] += w * 0.5 * (v0[i] + v1[i]);
        out[6 + c] += w * (v1[i] - v0[i]) / s.dt();
      }
  }
  recorder.record(s.t() - s.dt(), state);
}

}  // namespace roadvib::curved_sem
