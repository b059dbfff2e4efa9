// The ground stage's processes: one, or the ranks of an MPI run (mpirun -np N ground_response ...), each of
// which steps its slab of the box (runtime sem/slab_partition.hpp) while rank 0 writes the outputs. A build
// without MPI always has one.
#pragma once

#include "roadvib/sem/ground_model.hpp"

namespace roadvib::stages {

int ground_rank();   ///< this process's rank (0 on one process)
int ground_ranks();  ///< the number of processes (1 without MPI or without a parallel launcher)
/// The slabs' exchange for sem::build_ground_model: null on one process.
sem::HaloFactory ground_halo_factory();

}  // namespace roadvib::stages
