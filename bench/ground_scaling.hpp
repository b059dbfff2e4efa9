// bench_ground_response --scaling: the ground step of the paper's model on 1 process with 1 thread, on 2 MPI
// ranks with 1 thread each, and on 1 process with 2 threads (ground_response started as a program, under
// mpirun for the ranks), with the time per step of each, the speed-ups and parallel efficiencies, whether the
// 2-rank receivers equal the 1-process ones byte for byte, the halo's measured exchange time, and the
// weak-scaling estimate from it.
#pragma once

#include <filesystem>

namespace roadvib::bench {

/// Runs the three cases on the forces file into dir/{ranks1_threads1, ranks2_threads1, ranks1_threads2}
/// (logs in dir/scaling.log); returns 0 when all ran and the receivers agree, 2 otherwise.
int ground_scaling(const std::filesystem::path& dir, const std::filesystem::path& forces, double fmax_hz, double duration_s);

}  // namespace roadvib::bench
