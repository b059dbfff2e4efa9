// What a spectral-element box run will take in memory, from its sizes before the stepper allocates: the
// box's per-node and per-DOF arrays (mass; dashpots, springs, layer damping, constraints), the stepper's
// per-DOF state (u_n, u_{n-1}, v_{n+1/2}, v_{n-1/2}, the force, two update factors; the damped velocity and
// the second low-pass stage of band-limited damping; the local time stepping's work arrays), the receivers'
// records (9 components and the time per receiver and step, doubles), a perfectly matched layer's memory variables and the program's own base. Checked against the measured peak by a test.
#pragma once

#include <cstddef>
#include <string>

#include "roadvib/common/estimate.hpp"

namespace roadvib::sem {

struct BoxMemoryEstimate {
  double model_mb = 0, stepper_mb = 0, records_mb = 0, base_mb = 0;
  double total_mb() const { return model_mb + stepper_mb + records_mb + base_mb; }
};

/// pml_values: the perfectly matched layer's stored values per run (PerfectlyMatchedLayer::n_memory_values; 0: none).
BoxMemoryEstimate estimate_box_memory(std::size_t n_nodes, std::size_t n_steps, std::size_t n_receivers, bool band_limited,
                                      bool local_time_stepping, std::size_t pml_values = 0);

/// The memory parts of a run's estimate: model, stepping, records, base (MB).
Estimate to_estimate(const BoxMemoryEstimate& e);

/// InputError(option) when the estimate exceeds 90 % of the memory available now, with both figures and
/// `reduce` (what the user can change: e.g. "a lower --fmax-hz or a larger --size-m"); roadvib::require_memory.
void require_memory(const BoxMemoryEstimate& e, const std::string& option, const std::string& reduce);

/// "memory estimate: 123 MB (model 40, stepping 70, records 3, base 10 MB)".
std::string format_memory_estimate(const BoxMemoryEstimate& e);

}  // namespace roadvib::sem
