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

namespace roadvib::curved_sem {

double max_eigenvalue(const CurvedElastic& model, int iterations) {
  const std::size_t n = model.n_dofs();
  const auto& m = model.node_mass_kg();
  const auto& fixed = model.constrained();
  std::vector<double> z(n);
  // The symmetric S = M^-1/2 K M^-1/2 (the spectrum of M^-1 K), zero on the constrained DOFs.
  const auto product = [&](const std::vector<double>& x, std::vector<double>& y) {
    for (std::size_t i = 0; i < n; ++i) z[i] = fixed[i] ? 0.0 : x[i] / std::sqrt(m[i / 3]);
    std::fill(y.begin(), y.end(), 0.0);
    model.subtract_internal_force(z.data(), nullptr, y.data());
    for (std::size_t i = 0; i < n; ++i) y[i] = fixed[i] ? 0.0 : -y[i] / std::sqrt(m[i / 3]);
  };
  return fem::power_iteration_largest(fem::start_vector(n, 12345, &fixed), iterations, product);
}

double stable_step_s(const CurvedElastic& model, double lambda_max) {
  const double w = std::sqrt(lambda_max);
  return model.has_damping() ? fem::lagged_damping_limit_s(w, model.beta_max_s() * w / 2) : 2 / w;
}

CurvedStepper::CurvedStepper(const CurvedElastic& model, double dt_s, double lambda_max)
    : model_(model), dt_(dt_s), dt_stable_(stable_step_s(model, 1.05 * lambda_max)) {
  require(dt_s > 0 && dt_s <= dt_stable_, "--dt-s",
          fmt::format("the explicit step {:.4g} s is above the stable limit {:.4g} s of this mesh and damping", dt_s,
                      dt_stable_));
  const std::size_t n = model.n_dofs();
  u_.assign(n, 0.0), u_prev_ = v_ = v_prev_ = r_ = u_;
  inv_m_dt_.resize(n);
  const auto& m = model.node_mass_kg();
  for (std::size_t i = 0; i < n; ++i) inv_m_dt_[i] = model.constrained()[i] ? 0.0 : dt_ / m[i / 3];
  const auto& blocks = model.dashpot_blocks();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const auto& b = blocks[k];
    Eigen::Matrix3d C;
    C << b[0], b[3], b[5], b[3], b[1], b[4], b[5], b[4], b[2];
    const std::size_t node = model.dashpot_nodes()[k];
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
  model_.subtract_internal_force(u_.data(), model_.has_damping() ? v_.data() : nullptr, r_.data());
  v_prev_ = v_;
  u_prev_ = u_;
  // Nodes without dashpots: v += dt / m r; the dashpot nodes are solved afterwards from the old velocity.
  for (std::size_t i = 0; i < n; ++i) v_[i] += inv_m_dt_[i] * r_[i];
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
  t_ += dt_;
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
