// bench_mesh_ground: meshes the paper's default model (R = 30 m, 1 m / 0.3 m tetrahedra, 0.8 m prism
// shell, 40 m road) and prints wall time, peak resident memory and mesh figures (target: < 30 s and
// < 2 GiB on 2 cores). --parallel uses CGAL's Parallel_tag (TBB); run it as its own process,
// since the peak memory is the process's.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <sys/resource.h>
#include <thread>

#include "roadvib/mesh/ground_mesh.hpp"
#include "roadvib/mesh/mesh_quality.hpp"

int main(int argc, char** argv) {
  using namespace roadvib::mesh;
  CLI::App app{"bench_mesh_ground: time and peak memory of meshing the default ground model"};
  bool parallel = false, no_perturb = false;
  int order = 1;
  double time_limit = 0;
  app.add_flag("--parallel", parallel, "CGAL Parallel_tag with TBB");
  app.add_flag("--no-perturb", no_perturb, "exudation only (no sliver perturbation)");
  app.add_option("--optimise-time-limit-s", time_limit, "time limit of perturbation and of exudation (0: none)");
  app.add_option("--order", order, "1 or 2");
  CLI11_PARSE(app, argc, argv);
  GroundMeshSpec spec;
  spec.parallel = parallel;
  spec.order = order;
  spec.perturb = !no_perturb;
  spec.optimise_time_limit_s = time_limit;
  const GroundMesh m = build_ground_mesh(spec, true);
  const MeshStats st = mesh_stats(m);
  std::printf("bench_mesh_ground: %s, order %d, perturbation %s, %u hardware threads\n",
              parallel ? "parallel (TBB)" : "sequential", order, no_perturb ? "off" : "on", std::thread::hardware_concurrency());
  std::printf("  nodes %zu, tet %zu, wedge %zu, hex %zu\n", m.nodes.size(), m.tet4.size() + m.tet10.size(),
              m.wedge6.size() + m.wedge15.size(), m.hex8.size());
  std::printf("  volume %.3f m^3 (soil exact %.3f + road), min dihedral interior %.2f deg, shell %.2f deg\n",
              st.volume_m3.at("total"), 2.0 / 3.0 * 3.141592653589793 * 27000.0, st.min_dihedral_deg, st.min_dihedral_shell_deg);
  for (const auto& [name, e] : st.median_edge_m) std::printf("  median edge %-16s %.3f m\n", name.c_str(), e);
  for (const auto& [name, f] : st.refined_edge_fraction)
    std::printf("  refined region %-14s %.4f of its edges <= 1.2 x target\n", name.c_str(), f);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const double cpu = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  std::printf("  process CPU time %.2f s (meshing and statistics; wall time depends on the load of the machine)\n", cpu);
  std::printf("  meshing time %.2f s, peak memory %.0f MB (targets < 30 s, < 2048 MB)\n", m.seconds, m.peak_memory_mb);
  return 0;
}
