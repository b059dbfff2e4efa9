// The ground stage's processes over MPI where the build has it (see process_ranks.hpp).
#include "process_ranks.hpp"

#ifdef ROADVIB_HAS_MPI
#include "roadvib/mpi/mpi_halo.hpp"
#endif

namespace roadvib::stages {

#ifdef ROADVIB_HAS_MPI
int ground_rank() { return mpi::world_rank(); }
int ground_ranks() { return mpi::world_size(); }
sem::HaloFactory ground_halo_factory() {
  if (ground_ranks() == 1) return nullptr;
  return [](const sem::BoxGrid& whole) { return std::make_shared<mpi::MpiHalo>(MPI_COMM_WORLD, whole); };
}
#else
int ground_rank() { return 0; }
int ground_ranks() { return 1; }
sem::HaloFactory ground_halo_factory() { return nullptr; }
#endif

}  // namespace roadvib::stages
