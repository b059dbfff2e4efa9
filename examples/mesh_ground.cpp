// mesh_ground: builds the paper's hemispherical ground model (section 3, Figs. 2 and 4; the representative
// data of the validation case) and writes DIR/ground.vtu, DIR/mesh_report.json and DIR/case.toml (the
// resolved [mesh] inputs) through OutputDir. Before meshing it prints the estimate of the element counts, the
// memory and the time, and refuses a mesh that would not fit in memory.
//   ./build/default/examples/mesh_ground --out results/mesh
//   ./build/default/examples/mesh_ground --case mesher/cases/paper_default.toml --radius-m 35 --out results/r35
//   ./build/default/examples/mesh_ground --elements hexahedral --out results/hex   # for ground_response --mesh
// With --elements hexahedral it builds the hexahedral hemisphere instead (mesh/hex_hemisphere.hpp: curved
// 27-node hexahedra over a rectilinear core holding the road, the soil's interfaces as element faces) and writes
// DIR/hex_mesh.json (what ground_response --mesh DIR reads), DIR/hex_mesh.vtu and DIR/case.toml.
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
#include "roadvib/common/resources.hpp"
#include "roadvib/mesh/ground_mesh.hpp"
#include "roadvib/mesh/hex_hemisphere.hpp"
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
  std::string elements = "tetrahedral";
  double hex_size = 2.2, hex_radius = 0, hex_core_depth = 0;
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
        app.add_option("--elements", elements, "tetrahedral (CGAL tetrahedra, prism shell, tied road) | hexahedral (curved "
                       "hexahedra for the spectral elements of ground_response --mesh)");
        app.add_option("--hex-size-m", hex_size, "hexahedral: element edge in the core, m (2.2: order 5, 6 GLL intervals per "
                       "shear wavelength of 130 m/s at 50 Hz)");
        app.add_option("--hex-radius-m", hex_radius, "hexahedral: radius of the sphere, m (0: twice --receiver-max-distance-m)");
        app.add_option("--hex-core-depth-m", hex_core_depth, "hexahedral: depth of the rectilinear core, m (0: its half-width)");
      },
      [&] {
        if (receiver_max) spec.receiver_max_distance_m = *receiver_max;
        if (no_road) spec.road = false;
        require(elements == "tetrahedral" || elements == "hexahedral", "--elements",
                "must be tetrahedral or hexahedral, got '" + elements + "'");
        const mesh::GroundMeshSpec resolved = mesh::resolved(spec);  // validate before creating the output directory
        if (elements == "hexahedral") {
          require(hex_size > 0, "--hex-size-m", "must be positive");
          require(hex_radius >= 0, "--hex-radius-m", "must be >= 0 (0: twice the farthest receiver)");
          mesh::HexHemisphereSpec hs;
          try {
            hs = mesh::hex_spec_from(resolved, hex_radius, hex_size);
            hs.core_depth_m = hex_core_depth;
            hs = mesh::resolved(hs);
          } catch (const std::invalid_argument& e) {
            throw InputError("--hex-radius-m/--hex-size-m/--hex-core-depth-m", e.what());
          }
          std::fprintf(stderr, "mesh_ground: the case uses representative data (validation case), not the measured site\n");
          const Stopwatch clock;
          const mesh::HexHemisphere m = mesh::build_hex_hemisphere(hs);
          OutputDir dir(out);
          mesh::write_hex_json(dir.file("hex_mesh.json"), m);
          mesh::write_hex_vtu(dir.file("hex_mesh.vtu"), m);
          std::ofstream(dir.file("case.toml")) << "# mesh_ground " << ROADVIB_VERSION << ": the resolved inputs\n"
                                               << "elements = \"hexahedral\"\nhex_size_m = " << hex_size
                                               << "\nhex_radius_m = " << hs.radius_m << "\n" << schema.to_toml("mesh");
          dir.commit();
          std::printf("mesh_ground: hexahedral hemisphere R = %g m, core %g x %g x %g m, %zu elements (27-node), %zu nodes, "
                      "road %s, %.2f s -> %s\n",
                      hs.radius_m, 2 * hs.core_x_m, 2 * hs.core_m, hs.core_m, m.elements.size(), m.nodes.size(),
                      m.has_road() ? "on the core" : "none", clock.seconds(), dir.dir().c_str());
          return 0;
        }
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
