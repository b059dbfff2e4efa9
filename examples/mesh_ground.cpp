// mesh_ground: builds the paper's hemispherical ground model (section 3, Figs. 2 and 4; the representative
// data of the validation case) and writes DIR/ground.vtu, DIR/mesh_report.json and DIR/case.toml (the
// resolved [mesh] inputs) through OutputDir. Before meshing it prints the estimate of the element counts, the
// memory and the time, and refuses a mesh that would not fit in memory.
//   ./build/default/examples/mesh_ground --out results/mesh
//   ./build/default/examples/mesh_ground --case mesher/cases/paper_default.toml --radius-m 35 --out results/r35
// Inputs: the [mesh] section of a TOML case file (--case), then command-line options over it (every key of
// the mesher's schema, mesher/src/spec_schema.cpp, is an option).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <optional>

#include "roadvib/common/error.hpp"
#include "roadvib/common/estimate.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/common/program.hpp"
#include "roadvib/mesh/ground_mesh.hpp"
#include "roadvib/mesh/mesh_estimate.hpp"
#include "roadvib/mesh/mesh_io.hpp"
#include "roadvib/mesh/mesh_quality.hpp"

int main(int argc, char** argv) {
  using namespace roadvib;
  mesh::GroundMeshSpec spec;
  Schema schema("mesh_ground", "mesh");
  mesh::mesh_schema(schema, spec);
  std::string out;
  std::optional<double> receiver_max;
  bool no_road = false, quiet = false;
  return stage_main(
      "mesh_ground",
      "mesh_ground: the layered soil hemisphere (CGAL tetrahedra, prism shell with infinite-element ring)\n"
      "with the road of hexahedra tied on top; writes DIR/ground.vtu and DIR/mesh_report.json.\n"
      "Defaults: the paper's model with the representative data of the validation case.",
      argc, argv, schema,
      [&](CLI::App& app) {
        app.add_option("--out", out, "output directory")->required();
        app.add_option("--receiver-max-m", receiver_max, "same as --receiver-max-distance-m");
        app.add_flag("--no-road", no_road, "soil only (same as --road=false)");
        app.add_flag("--quiet", quiet, "no stage lines");
      },
      [&] {
        if (receiver_max) spec.receiver_max_distance_m = *receiver_max;
        if (no_road) spec.road = false;
        const mesh::GroundMeshSpec resolved = mesh::resolved(spec);  // validate before creating the output directory
        // The element counts from the sizes, the memory and time of the meshing: refused before CGAL runs when
        // it would not fit, naming the size that makes most of the elements.
        const mesh::MeshEstimate estimate = mesh::estimate_mesh(resolved);
        std::printf("%s\n", format_estimate(estimate.resources).c_str());
        std::fflush(stdout);
        mesh::require_mesh_fits(estimate, mesh::finest_size_option(resolved),
                                mesh::coarser_mesh_advice(resolved));
        std::fprintf(stderr, "mesh_ground: the case uses representative data (validation case), not the measured site\n");
        const mesh::GroundMesh m = mesh::build_ground_mesh(spec, !quiet);
        OutputDir dir(out);
        const mesh::MeshStats st = mesh::mesh_stats(m);
        mesh::write_vtu(dir.file("ground.vtu"), m);
        mesh::write_report_json(dir.file("mesh_report.json"), m, st, &estimate);
        std::ofstream(dir.file("case.toml")) << "# mesh_ground " << ROADVIB_VERSION << ": the resolved inputs\n"
                                             << schema.to_toml("mesh");
        dir.commit();
        std::printf("mesh_ground: %zu nodes, %zu elements, volume %.4f m^3, min dihedral %.2f deg, %.1f s, %.0f MB -> %s\n",
                    m.nodes.size(), m.n_elements(), st.volume_m3.at("total"), st.min_dihedral_deg, m.seconds,
                    m.peak_memory_mb, dir.dir().c_str());
        return 0;
      },
      "mesh");
}
