// The ground stage's processes: one, or the ranks of an MPI run (mpirun -np N ground_response ..., or the
// whole-run `validation`), each of which steps its slab of the box (runtime sem/slab_partition.hpp) while
// rank 0 writes the outputs. A build without MPI always has one.
#pragma once

#include <memory>
#include <string>

#include "roadvib/sem/ground_model.hpp"

namespace roadvib::stages {

int ground_rank();   ///< this process's rank (0 on one process)
int ground_ranks();  ///< the number of processes (1 without MPI or without a parallel launcher)
/// The slabs' exchange for sem::build_ground_model: null on one process.
sem::HaloFactory ground_halo_factory();

/// InputError("mpirun -np") when there are several processes, for a program that runs on one (each process
/// would run all of it into the same folders); `instead` says what to use.
void require_one_process(const std::string& program, const std::string& instead);
/// Returns when every rank has called it (at once on one process).
void ranks_barrier();
/// Rank 0's text on every rank (returns `text` on one process).
std::string broadcast_text(const std::string& text);

/// A program's MPI for its lifetime: started only under a parallel launcher (a plain start pays nothing for
/// it), with the stdout of the ranks above 0 silenced (rank 0 reports for all).
class ProcessRanks {
 public:
  ProcessRanks(int& argc, char**& argv);
  ~ProcessRanks();
  ProcessRanks(const ProcessRanks&) = delete;
  ProcessRanks& operator=(const ProcessRanks&) = delete;
  /// The program's exit status `rc`; a rank that failed (rc != 0) first stops every rank, which would wait
  /// at the next exchange otherwise (its error is printed before).
  int finish(const std::string& program, int rc);

 private:
  struct Session;
  std::unique_ptr<Session> session_;
};

}  // namespace roadvib::stages
