// Timing of the ground-system assembly (not run by CTest): meshes the point-load model
// (homogeneous half-space "halfspace", no road, as `lamb` does) at a given radius, size and order, then
// assembles K, M, C (ring dashpots on) and prints the unknowns, nonzeros and seconds (wall and process CPU:
// the build machine is shared, so the CPU time is the figure that compares).
//   ground_assembly_timing [radius_m=30] [size_m=0.8] [order=2] [lumped=0]
#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <cstdlib>

#include "roadvib/hemisphere/assembly.hpp"

using namespace roadvib;

int main(int argc, char** argv) {
  const double radius_m = argc > 1 ? std::atof(argv[1]) : 30.0;
  const double size_m = argc > 2 ? std::atof(argv[2]) : 0.8;
  const int order = argc > 3 ? std::atoi(argv[3]) : 2;
  const bool lumped = argc > 4 && std::atoi(argv[4]) != 0;
  mesh::GroundMeshSpec spec;
  spec.radius_m = radius_m;
  spec.layer_depths_m.clear();
  spec.soil_layer_names = {"halfspace"};
  spec.interior_size_m = size_m;
  spec.default_refined_regions = false;
  spec.refined_regions.clear();
  spec.shell_thickness_m = std::min(size_m, 0.1 * radius_m);
  spec.order = order;
  spec.road = false;
  spec.default_points = false;
  spec.points = {{"load", {0, 0, 0}}};
  for (double d : {4.0, 8.0, 12.0, 16.0, 20.0, 24.0})  // as point_load_mesh_spec: receivers and mirror images
    if (d < radius_m - spec.shell_thickness_m) {
      spec.points.push_back({fmt::format("r{:g}m", d), {0, d, 0}});
      spec.points.push_back({fmt::format("mirror_r{:g}m", d), {0, -d, 0}});
    }
  auto t = std::chrono::steady_clock::now();
  const mesh::GroundMesh m = mesh::build_ground_mesh(spec);
  const double mesh_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  hemisphere::RegionMaterials mats;
  mats["halfspace"] = fem::Material::from_speeds("halfspace", 150, 300, 1900, 0, "halfspace");
  t = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  const hemisphere::GroundSystem sys = hemisphere::assemble_ground_system(m, mats, {true, lumped});
  const double assembly_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  const double assembly_cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  fmt::print("radius_m {:g} size_m {:g} order {} nodes {} elements {} mesh_s {:.1f}\n", radius_m, size_m, order,
             m.nodes.size(), m.n_elements(), mesh_s);
  fmt::print("n_dofs {} nnz_K {} nnz_M {} nnz_C {} assembly_s {:.2f} (wall) assembly_cpu_s {:.2f}\n", sys.dofs.n_dofs(),
             sys.K.nonZeros(), sys.M.nonZeros(), sys.C.nonZeros(), assembly_s, assembly_cpu_s);
  return 0;
}
