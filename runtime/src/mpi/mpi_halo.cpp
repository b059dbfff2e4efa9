// MPI transport of the slabs' halo and reductions (see mpi_halo.hpp).
#include "roadvib/mpi/mpi_halo.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace roadvib::mpi {

bool launched_in_parallel() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

int world_rank() {
  int init = 0, rank = 0;
  MPI_Initialized(&init);
  if (init) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int world_size() {
  int init = 0, size = 1;
  MPI_Initialized(&init);
  if (init) MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

Session::Session(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

void abort_all(const std::string& message, int code) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::fprintf(stderr, "rank %d: %s\n", rank, message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return
}

namespace {
sem::SlabLayout layout_of(MPI_Comm comm, const sem::BoxGrid& g) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  return sem::slab_layout(g.nex(), g.order, rank, size);
}
}  // namespace

MpiHalo::MpiHalo(MPI_Comm comm, const sem::BoxGrid& global) : Halo(layout_of(comm, global), global), comm_(comm) {}

void MpiHalo::broadcast(std::vector<double>& x, int root) const {
  MPI_Bcast(x.data(), int(x.size()), MPI_DOUBLE, root, comm_);
}

void MpiHalo::sum_in_place(std::vector<double>& x) const {
  MPI_Allreduce(MPI_IN_PLACE, x.data(), int(x.size()), MPI_DOUBLE, MPI_SUM, comm_);
}

void MpiHalo::exchange(const std::vector<double>& to_lower, const std::vector<double>& to_upper,
                       std::vector<double>& from_lower, std::vector<double>& from_upper) const {
  const int rank = layout().rank;
  MPI_Request req[4];
  int n = 0;
  constexpr int kUp = 1, kDown = 2;  // tags: the direction of travel
  if (rank > 0) {
    MPI_Irecv(from_lower.data(), int(from_lower.size()), MPI_DOUBLE, rank - 1, kUp, comm_, &req[n++]);
    MPI_Isend(to_lower.data(), int(to_lower.size()), MPI_DOUBLE, rank - 1, kDown, comm_, &req[n++]);
  }
  if (rank + 1 < layout().ranks) {
    MPI_Irecv(from_upper.data(), int(from_upper.size()), MPI_DOUBLE, rank + 1, kDown, comm_, &req[n++]);
    MPI_Isend(to_upper.data(), int(to_upper.size()), MPI_DOUBLE, rank + 1, kUp, comm_, &req[n++]);
  }
  MPI_Waitall(n, req, MPI_STATUSES_IGNORE);
}

double MpiHalo::sum(double x) const {
  double s = 0;
  MPI_Allreduce(&x, &s, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return s;
}

double MpiHalo::max(double x) const {
  double s = 0;
  MPI_Allreduce(&x, &s, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return s;
}

std::vector<std::vector<double>> MpiHalo::gather(const std::vector<double>& x, int root) const {
  const int ranks = layout().ranks, n = int(x.size());
  const bool is_root = layout().rank == root;
  std::vector<int> counts(is_root ? std::size_t(ranks) : 0), offsets;
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, root, comm_);
  std::vector<double> all;
  if (is_root) {
    offsets.assign(std::size_t(ranks), 0);
    for (int r = 1; r < ranks; ++r) offsets[std::size_t(r)] = offsets[std::size_t(r - 1)] + counts[std::size_t(r - 1)];
    all.resize(std::size_t(offsets.back() + counts.back()));
  }
  MPI_Gatherv(x.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, root, comm_);
  std::vector<std::vector<double>> out;
  if (is_root)
    for (int r = 0; r < ranks; ++r) {
      const auto* p = all.data() + offsets[std::size_t(r)];
      out.emplace_back(p, p + counts[std::size_t(r)]);
    }
  return out;
}

void MpiHalo::scan(const std::vector<std::uint64_t>& mine, std::vector<std::uint64_t>& below,
                   std::vector<std::uint64_t>& total) const {
  below.assign(mine.size(), 0), total.assign(mine.size(), 0);
  const int n = int(mine.size());
  MPI_Exscan(mine.data(), below.data(), n, MPI_UINT64_T, MPI_SUM, comm_);
  if (layout().rank == 0) below.assign(mine.size(), 0);  // MPI_Exscan leaves rank 0's result undefined
  MPI_Allreduce(mine.data(), total.data(), n, MPI_UINT64_T, MPI_SUM, comm_);
}

}  // namespace roadvib::mpi
