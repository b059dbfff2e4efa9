// What a spectral-element box run will take in time, from its sizes and a short timing of its own kernel on
// the model once it is built (before the stepper allocates): one step of ExplicitStepper (the stiffness
// product over every element, the per-DOF passes of the leapfrog update, and with local time stepping p
// products over the elements that touch the road's DOFs with their passes), done a few times by a stepper
// built without its stability checks, and timed. That step's time times the number of steps is the stepping
// time; the stepper's own setup (the power iterations of its stability checks) is counted in steps of the
// same work.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "roadvib/common/estimate.hpp"
#include "roadvib/sem/elastic_box.hpp"

namespace roadvib::sem {

struct BoxStepCost {
  std::size_t n_dofs = 0;
  double step_s = 0;          ///< one step (ExplicitStepper::step's passes and products), s
  double product_s = 0;       ///< of which one stiffness product over every solid element, s
  int substeps = 1;           ///< p of the local time stepping (1 without)
  /// Steps' worth of work the stepper's constructor still does (the power iterations of its stability checks).
  double setup_products = 0;
  /// "31 ns per DOF-step (2.9 ms per step, of which the stiffness product 1.2 ms, with 7 road substeps), timed on
  /// this model".
  std::string basis() const;
};

/// Times one step on `box` by ExplicitStepper::unchecked (its arrays are released here, before the run's
/// stepper allocates: the peak memory is not raised). fine_element: the local time stepping's fine elements
/// (empty: none) with `substeps`; band_limited: the stepper keeps the damping's two low-pass stages.
BoxStepCost time_box_step(const ElasticBox& box, const std::vector<std::uint8_t>& fine_element = {}, int substeps = 1,
                          bool band_limited = false);

/// The estimate of a run of `runs` runs of `n_steps` steps each with these costs: the parts "setup" (the
/// steppers' constructors) and "stepping"; `basis` from the cost.
void add_box_time(Estimate& e, const BoxStepCost& cost, std::size_t n_steps, std::size_t runs = 1);

}  // namespace roadvib::sem
