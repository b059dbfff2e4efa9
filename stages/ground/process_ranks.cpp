// The ground stage's processes over MPI where the build has it (see process_ranks.hpp).
#include "process_ranks.hpp"

#include <cstdio>
#include <fmt/format.h>
#include <optional>
#include <stdexcept>

#include "roadvib/common/error.hpp"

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
void ranks_barrier() {
  if (ground_ranks() > 1) MPI_Barrier(MPI_COMM_WORLD);
}
std::string broadcast_text(const std::string& text) {
  if (ground_ranks() == 1) return text;
  unsigned long long n = text.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  std::string out = ground_rank() == 0 ? text : std::string(n, '\0');
  MPI_Bcast(out.data(), int(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
}

struct ProcessRanks::Session {
  std::optional<mpi::Session> mpi;
};

ProcessRanks::ProcessRanks(int& argc, char**& argv) : session_(std::make_unique<Session>()) {
  if (!mpi::launched_in_parallel()) return;
  session_->mpi.emplace(argc, argv);
  if (session_->mpi->rank() > 0 && !std::freopen("/dev/null", "w", stdout))
    throw std::runtime_error("cannot silence the standard output of a rank above 0");
}

int ProcessRanks::finish(const std::string& program, int rc) {
  if (session_->mpi && session_->mpi->size() > 1 && rc != 0)
    mpi::abort_all(program + " stopped (exit code " + std::to_string(rc) + ")", rc);
  return rc;
}
#else
int ground_rank() { return 0; }
int ground_ranks() { return 1; }
sem::HaloFactory ground_halo_factory() { return nullptr; }
void ranks_barrier() {}
std::string broadcast_text(const std::string& text) { return text; }

struct ProcessRanks::Session {};
ProcessRanks::ProcessRanks(int&, char**&) : session_(std::make_unique<Session>()) {}
int ProcessRanks::finish(const std::string&, int rc) { return rc; }
#endif

void require_one_process(const std::string& program, const std::string& instead) {
  if (ground_ranks() > 1)
    throw InputError("mpirun -np", fmt::format("{} runs on one process, not on {}: {}", program, ground_ranks(), instead));
}

ProcessRanks::~ProcessRanks() = default;

}  // namespace roadvib::stages
