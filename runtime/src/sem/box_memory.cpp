// Memory estimate of a spectral-element box run from its sizes (see box_memory.hpp).
#include "roadvib/sem/box_memory.hpp"

#include <fmt/format.h>

namespace roadvib::sem {

BoxMemoryEstimate estimate_box_memory(std::size_t n_nodes, std::size_t n_steps, std::size_t n_receivers, bool band_limited,
                                      bool lts, std::size_t pml_values) {
  constexpr double MB = 1024.0 * 1024.0;
  const double dofs = 3.0 * double(n_nodes);
  BoxMemoryEstimate e;
  // ElasticBox: mass per node; dashpot, spring, layer damping per DOF (doubles); constraints (bytes).
  e.model_mb = (8.0 * double(n_nodes) + dofs * (3 * 8.0 + 1)) / MB;
  // ExplicitStepper: 7 doubles per DOF, + the damping's two low-pass stages, + (with LTS) up to 6 work arrays on the
  // fine part, bounded here by the whole model.
  e.stepper_mb = (dofs * 8.0 * (7 + (band_limited ? 2 : 0) + (lts ? 1 : 0)) + 8.0 * double(pml_values)) / MB;
  e.records_mb = double(n_steps) * (9.0 * double(n_receivers) + 1) * 8.0 / MB;
  e.base_mb = 12;  // the program, its libraries and the OpenMP runtime
  return e;
}

namespace {
std::string parts(const BoxMemoryEstimate& e) {
  return fmt::format("model {:.0f}, stepping {:.0f}, records {:.0f}, base {:.0f} MB", e.model_mb, e.stepper_mb, e.records_mb,
                     e.base_mb);
}
}  // namespace

Estimate to_estimate(const BoxMemoryEstimate& e) {
  Estimate out;
  out.add_memory("model", e.model_mb).add_memory("stepping", e.stepper_mb).add_memory("records", e.records_mb);
  out.add_memory("base", e.base_mb);
  return out;
}

void require_memory(const BoxMemoryEstimate& e, const std::string& option, const std::string& reduce) {
  roadvib::require_memory(to_estimate(e), option, reduce);
}

std::string format_memory_estimate(const BoxMemoryEstimate& e) {
  return fmt::format("memory estimate: {:.0f} MB ({})", e.total_mb(), parts(e));
}

}  // namespace roadvib::sem
