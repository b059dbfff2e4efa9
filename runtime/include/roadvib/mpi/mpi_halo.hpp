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

/// Prints "rank R: message" to stderr and stops every rank (MPI_Abort with code 1): a rank's failure ends
/// the run instead of leaving the others waiting at the next exchange.
[[noreturn]] void abort_all(const std::string& message);

class MpiHalo final : public sem::Halo {
 public:
  MpiHalo(MPI_Comm comm, sem::SlabLayout layout, std::size_t nyn, std::size_t nzn);
  double sum(double x) const override;
  double max(double x) const override;
  void scan(const std::vector<std::uint64_t>& mine, std::vector<std::uint64_t>& below,
            std::vector<std::uint64_t>& total) const override;

 private:
  void exchange(const std::vector<double>& to_lower, const std::vector<double>& to_upper, std::vector<double>& from_lower,
                std::vector<double>& from_upper) const override;
  MPI_Comm comm_;
};

}  // namespace roadvib::mpi
