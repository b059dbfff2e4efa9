// Time estimate of a spectral-element box run from a short timing of its own kernel (see box_time.hpp).
// The step timed here is ExplicitStepper::step itself, on a stepper built without its stability checks.
#include "roadvib/sem/box_time.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "roadvib/sem/explicit_stepper.hpp"

namespace roadvib::sem {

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
  cost.n_dofs = box.n_dofs();
  const bool lts = std::any_of(fine_element.begin(), fine_element.end(), [](auto f) { return f != 0; });
  LocalTimeStepping plan;
  plan.fine_element = fine_element;
  plan.substeps = std::max(1, substeps);
  cost.substeps = lts ? plan.substeps : 1;
  // The stepper itself, unchecked (no eigenvalue estimate), with the run's step: zero motion, whose values do
  // not change the time. Any positive time constant keeps the low-passed velocity of band-limited damping.
  const double dt = 1e-4;
  ExplicitStepper stepper = ExplicitStepper::unchecked(box, dt, lts ? &plan : nullptr, band_limited ? 10 * dt : 0);
  const std::vector<std::pair<std::size_t, double>> no_load;
  const auto step = [&] { stepper.step(no_load); };
  // Several steps over a fifth of a second at least: their median is little disturbed by other load.
  cost.step_s = seconds_per_call(step, 5, 0.2);
  std::vector<double> r(cost.n_dofs, 0.0);
  cost.product_s = seconds_per_call(
      [&] { box.subtract_internal_force(stepper.u().data(), stepper.v_half_prev().data(), r.data()); }, 3, 0.0);
  if (lts) {
    // The local time stepping operator's power iteration: one step's products per iteration.
    cost.setup_products = kStabilityIterations;
  } else {
    // Without local time stepping the constructor estimates the damped elements' own eigenvalue when only
    // some regions are damped (stable_step_s).
    double beta = 0;
    bool all_damped = true;
    for (const auto& mat : box.regions()) beta = std::max(beta, mat.beta_s), all_damped = all_damped && mat.beta_s > 0;
    if (beta > 0 && !all_damped) cost.setup_products = kStabilityIterations;
  }
  return cost;
}

void add_box_time(Estimate& e, const BoxStepCost& cost, std::size_t n_steps, std::size_t runs) {
  e.add_time("setup", double(runs) * cost.setup_products * cost.step_s);
  e.add_time("stepping", double(runs) * double(n_steps) * cost.step_s);
  e.basis = cost.basis();
}

}  // namespace roadvib::sem
