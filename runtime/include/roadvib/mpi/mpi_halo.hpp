// The slabs' exchange over MPI (Open MPI): ghost node planes with the two neighbouring ranks by non-blocking
// point-to-point messages, and the reductions of the stepper's stability estimates. Built only where MPI is
// found (ROADVIB_HAS_MPI); the rest of the project knows the exchange as sem::Halo.
#pragma once

#include <mpi.h>

#include <string>

#include "roadvib/sem/slab_partition.hpp"

namespace roadvib::mpi {

/// MPI_Init_thread (funneled: only the main thread calls MPI; OpenMP threads work between calls) and
/// MPI_Finalize.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

/// Whether a parallel launcher (mpirun or mpiexec of Open MPI, or a PMI launcher such as srun) started this
/// process: the programs initialise MPI only then, so that a plain start pays nothing for it.
bool launched_in_parallel();

/// Rank and size of MPI_COMM_WORLD; 0 and 1 where MPI is not initialised.
int world_rank();
int world_size();

/// Prints "rank R: message" to stderr and stops every rank (MPI_Abort with `code`): a rank's failure ends
/// the run instead of leaving the others waiting at the next exchange.
[[noreturn]] void abort_all(const std::string& message, int code = 1);

class MpiHalo final : public sem::Halo {
 public:
  /// This rank's slab (of the ranks of comm) of the box of grid `global`.
  MpiHalo(MPI_Comm comm, const sem::BoxGrid& global);
  double sum(double x) const override;
  void sum_in_place(std::vector<double>& x) const override;
  void broadcast(std::vector<double>& x, int root) const override;
  double max(double x) const override;
  std::vector<std::vector<double>> gather(const std::vector<double>& x, int root) const override;
  void scan(const std::vector<std::uint64_t>& mine, std::vector<std::uint64_t>& below,
            std::vector<std::uint64_t>& total) const override;

 private:
  void exchange(const std::vector<double>& to_lower, const std::vector<double>& to_upper, std::vector<double>& from_lower,
                std::vector<double>& from_upper) const override;
  MPI_Comm comm_;
};

}  // namespace roadvib::mpi
