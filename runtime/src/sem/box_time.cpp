// Time estimate of a spectral-element box run from a short timing of its own kernel (see box_time.hpp).
// The passes timed here are those of ExplicitStepper::step on arrays of the model's size.
#include "roadvib/sem/box_time.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace roadvib::sem {

namespace {

/// The power iterations of ExplicitStepper's stability checks (explicit_stepper.cpp).
constexpr int kStepperPowerIterations = 60;

/// The GLL nodes of element e (grid numbering), as ExplicitStepper visits them.
template <class Fn>
void for_element_nodes(const BoxGrid& g, std::size_t e, Fn&& fn) {
  const std::size_t N = std::size_t(g.order);
  const std::size_t ex = e % g.nex(), ey = (e / g.nex()) % g.ney(), ez = e / (g.nex() * g.ney());
  for (std::size_t c = 0; c <= N; ++c)
    for (std::size_t b = 0; b <= N; ++b)
      for (std::size_t a = 0; a <= N; ++a) fn(g.node(ex * N + a, ey * N + b, ez * N + c));
}

}  // namespace

std::string BoxStepCost::basis() const {
  const double per = step_s / double(std::max<std::size_t>(n_dofs, 1));
  std::string s = fmt::format("{:.3g} ns per DOF-step ({:.3g} ms per step, of which the stiffness product {:.3g} ms", 1e9 * per,
                              1e3 * step_s, 1e3 * product_s);
  if (substeps > 1) s += fmt::format(", with {} road substeps", substeps);
  return s + "), timed on this model";
}

BoxStepCost time_box_step(const ElasticBox& box, const std::vector<std::uint8_t>& fine_element, int substeps,
                          bool band_limited) {
  BoxStepCost cost;
  const BoxGrid& g = box.grid();
  const std::size_t n = box.n_dofs();
  cost.n_dofs = n;
  const bool lts = std::any_of(fine_element.begin(), fine_element.end(), [](auto f) { return f != 0; });
  const int p = lts ? std::max(1, substeps) : 1;
  cost.substeps = p;
  const auto& m = box.node_mass_kg();
  const auto& fixed = box.constrained();
  const auto& kb = box.boundary_spring_n_m();
  // The stepper's own arrays, no more: u_n, u_{n-1}, v_{n+1/2}, v_{n-1/2}, the force, the two update factors;
  // the low-passed velocity; with local time stepping the coarse u, the fine state, the product, the
  // increments and the coarse acceleration. Zero motion: the values do not change the time.
  std::vector<double> u(n, 0.0), up(n, 0.0), v(n, 0.0), vp(n, 0.0), r(n, 0.0), a(n, 1.0), b(n, 1e-9);
  std::vector<double> vf(band_limited ? n : 0, 0.0);
  std::vector<double> uc(lts ? n : 0, 0.0), zf(uc), y(uc), d(uc), dp(uc), w(uc);
  // The local time stepping's sets (ExplicitStepper's): the fine DOFs, the elements that touch one, their DOFs.
  std::vector<std::size_t> fine_dofs, sub_dofs;
  ElementSet touch_set;
  if (lts) {
    std::vector<std::uint8_t> fine_node(g.n_nodes(), 0), touch(g.n_elements(), 0), sub_node(g.n_nodes(), 0);
    for (std::size_t el = 0; el < g.n_elements(); ++el)
      if (!box.is_void(el) && fine_element[el]) for_element_nodes(g, el, [&](std::size_t nd) { fine_node[nd] = 1; });
    for (std::size_t el = 0; el < g.n_elements(); ++el) {
      if (box.is_void(el)) continue;
      for_element_nodes(g, el, [&](std::size_t nd) { touch[el] = touch[el] || fine_node[nd]; });
      if (touch[el]) for_element_nodes(g, el, [&](std::size_t nd) { sub_node[nd] = 1; });
    }
    touch_set = box.element_set(touch);
    for (std::size_t nd = 0; nd < g.n_nodes(); ++nd)
      for (int c = 0; c < 3; ++c) {
        if (fine_node[nd]) fine_dofs.push_back(ElasticBox::dof(nd, c));
        if (sub_node[nd]) sub_dofs.push_back(ElasticBox::dof(nd, c));
      }
  }
  const double dt = 1e-4, e = 0.5, delta = 1.01, alpha = 1e-9;
  const long ns = long(sub_dofs.size()), nf = long(fine_dofs.size());
  // The fine substeps of one step (ExplicitStepper::fine_substeps).
  const auto substep_passes = [&] {
#pragma omp parallel for schedule(static) if (ns >= 20000)
    for (long k = 0; k < ns; ++k) {
      const std::size_t i = sub_dofs[std::size_t(k)];
      w[i] = fixed[i] ? 0.0 : r[i] / m[i / 3];
      d[i] = 0, dp[i] = 0;
    }
    for (int s = 0; s < p; ++s) {
#pragma omp parallel for schedule(static) if (nf >= 20000)
      for (long k = 0; k < nf; ++k) {
        const std::size_t i = fine_dofs[std::size_t(k)];
        zf[i] = delta * u[i] + d[i];
      }
#pragma omp parallel for schedule(static) if (ns >= 20000)
      for (long k = 0; k < ns; ++k) y[sub_dofs[std::size_t(k)]] = 0;
      box.subtract_internal_force(touch_set, zf.data(), nullptr, y.data());
#pragma omp parallel for schedule(static) if (ns >= 20000)
      for (long k = 0; k < ns; ++k) {
        const std::size_t i = sub_dofs[std::size_t(k)];
        const double acc = fixed[i] ? 0.0 : delta * w[i] + y[i] / m[i / 3];
        const double dn = 2 * delta * d[i] - dp[i] + alpha * acc;
        dp[i] = d[i], d[i] = dn;
      }
    }
#pragma omp parallel for schedule(static) if (ns >= 20000)
    for (long k = 0; k < ns; ++k) {
      const std::size_t i = sub_dofs[std::size_t(k)];
      r[i] = fixed[i] ? 0.0 : m[i / 3] * alpha * d[i];
    }
  };
  // One step (ExplicitStepper::step).
  const double* damped_velocity = band_limited ? vf.data() : vp.data();
  const auto step = [&] {
    std::swap(vp, v);
    std::fill(r.begin(), r.end(), 0.0);
    if (lts) {
      std::copy(u.begin(), u.end(), uc.begin());
      for (std::size_t i : fine_dofs) uc[i] = 0;
      box.subtract_internal_force(uc.data(), damped_velocity, r.data());
    } else {
      box.subtract_internal_force(u.data(), damped_velocity, r.data());
    }
    if (kb.size() == n) {
#pragma omp parallel for schedule(static) if (n >= 100000)
      for (std::size_t i = 0; i < n; ++i) r[i] -= kb[i] * u[i];
    }
    if (lts) substep_passes();
#pragma omp parallel for schedule(static) if (n >= 100000)
    for (std::size_t i = 0; i < n; ++i) {
      v[i] = a[i] * vp[i] + b[i] * r[i];
      up[i] = u[i];
      u[i] += dt * v[i];
      if (band_limited) vf[i] = e * vf[i] + (1 - e) * v[i];
    }
  };
  // Several steps over a fifth of a second at least: their median is little disturbed by other load.
  cost.step_s = seconds_per_call(step, 5, 0.2);
  cost.product_s = seconds_per_call([&] { box.subtract_internal_force(u.data(), damped_velocity, r.data()); }, 3, 0.0);
  if (lts) {
    // The local time stepping operator's power iteration: one step's products per iteration.
    cost.setup_products = kStepperPowerIterations;
  } else {
    // Without local time stepping the constructor estimates the damped elements' own eigenvalue when only
    // some regions are damped (stable_step_s).
    double beta = 0;
    bool all_damped = true;
    for (const auto& mat : box.regions()) beta = std::max(beta, mat.beta_s), all_damped = all_damped && mat.beta_s > 0;
    if (beta > 0 && !all_damped) cost.setup_products = kStepperPowerIterations;
  }
  return cost;
}

void add_box_time(Estimate& e, const BoxStepCost& cost, std::size_t n_steps, std::size_t runs) {
  e.add_time("setup", double(runs) * cost.setup_products * cost.step_s);
  e.add_time("stepping", double(runs) * double(n_steps) * cost.step_s);
  e.basis = cost.basis();
}

}  // namespace roadvib::sem
