// The ground step's scaling over MPI ranks and OpenMP threads (see ground_scaling.hpp).
#include "ground_scaling.hpp"

#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace roadvib::bench {

namespace fs = std::filesystem;

#ifdef ROADVIB_MPIEXEC
namespace {

struct Case {
  const char* name;
  int ranks, threads;
  double steps = 0, stepping_s = 0, halo_s = 0, dofs = 0;
  bool ok = false;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace
#endif

int ground_scaling(const fs::path& dir, const fs::path& forces, double fmax, double duration) {
#ifndef ROADVIB_MPIEXEC
  (void)dir, (void)forces, (void)fmax, (void)duration;
  std::fprintf(stderr, "bench_ground_response --scaling: this build has no MPI\n");
  return 2;
#else
  const fs::path exe = fs::path(ROADVIB_EXAMPLES_DIR) / "ground_response";
  const fs::path log = dir / "scaling.log";
  Case cases[] = {{"ranks1_threads1", 1, 1}, {"ranks2_threads1", 2, 1}, {"ranks1_threads2", 1, 2}};
  for (auto& c : cases) {
    const fs::path out = dir / c.name;
    const std::string args = fmt::format("--forces '{}' --fmax-hz {} --duration-s {} --snapshot-every 0 --out '{}'",
                                         forces.string(), fmax, duration, out.string());
    const std::string launch = c.ranks > 1 ? fmt::format("'{}' -np {} --oversubscribe ", ROADVIB_MPIEXEC, c.ranks) : "";
    const std::string cmd = fmt::format("OMP_NUM_THREADS={} OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                                        "{}'{}' {} >> '{}' 2>&1",
                                        c.threads, launch, exe.string(), args, log.string());
    std::printf("running %s: %d rank(s) x %d thread(s) (log %s)\n", c.name, c.ranks, c.threads, log.c_str());
    std::fflush(stdout);
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "bench_ground_response --scaling: %s failed (see %s)\n", c.name, log.c_str());
      continue;
    }
    std::ifstream in(out / "run.json");
    const auto j = nlohmann::json::parse(in);
    c.steps = j.at("steps").get<double>(), c.stepping_s = j.at("stepping_s").get<double>();
    c.halo_s = j.value("halo_s", 0.0), c.dofs = j.at("dofs").get<double>();
    c.ok = true;
  }
  const Case &one = cases[0], &two = cases[1], &thr = cases[2];
  if (!one.ok || !two.ok || !thr.ok) return 2;
  auto per_step_ms = [](const Case& c) { return 1e3 * c.stepping_s / c.steps; };
  const bool equal = read_file(dir / one.name / "receivers.csv") == read_file(dir / two.name / "receivers.csv");
  std::printf("\nbench_ground_response --scaling: paper's ground model, f_max %g Hz, %.0f DOF, %.0f steps\n", fmax, one.dofs,
              one.steps);
  std::printf("  %-28s %12s %10s %11s\n", "case", "ms per step", "speed-up", "efficiency");
  for (const Case* c : {&one, &two, &thr}) {
    const double s = one.stepping_s / c->stepping_s;
    std::printf("  %-28s %12.2f %10.2f %10.0f %%\n", fmt::format("{} rank(s) x {} thread(s)", c->ranks, c->threads).c_str(),
                per_step_ms(*c), s, 100 * s / (c->ranks * c->threads));
  }
  const double target = 1.8, s2 = one.stepping_s / two.stepping_s;
  std::printf("  2 ranks against 1: %.2fx (target %.1fx: %s); receivers.csv of 2 ranks %s the 1-process run's\n", s2, target,
              s2 >= target ? "met" : "MISSED", equal ? "equal byte for byte to" : "DIFFER from");
  // Weak scaling along x: each rank keeps its slab and the box grows along the road, so an interior rank
  // exchanges the same planes with two neighbours whatever the number of ranks. From the 2-rank run: the
  // compute per step of one slab and the exchange per step with one neighbour (waiting included).
  const double t_compute = (two.stepping_s - two.halo_s) / two.steps, t_exchange = two.halo_s / two.steps;
  const double e_weak = t_compute / (t_compute + 2 * t_exchange);
  std::printf("  halo: %.3f ms per step with one neighbour (%.1f %% of the 2-rank step); weak scaling along x to 64 ranks "
              "(two neighbours each, the same exchange per neighbour): efficiency ~%.0f %%\n",
              1e3 * t_exchange, 100 * t_exchange / (two.stepping_s / two.steps), 100 * e_weak);
  return equal ? 0 : 2;
#endif
}

}  // namespace roadvib::bench
