// bench_ground_response: the ground-step benchmark. The paper's ground model (layered soil and road with the
// representative data of the validation case, receivers every metre from 0 to 24 m) under the truck's tyre loads
// over the 1.7 m x 54 mm plateau at 30 km/h, for the time the truck needs to cross the plateau plus the
// waves' travel past 24 m (ground_response's default window), at f_max = 50 Hz. Calls the two stages
// (stages/vehicle, stages/ground) as the pipeline does, and prints, from the ground stage's run.json and the
// stage call's measurement (time, each stage's own peak resident size): DOFs, factor nonzeros (none: explicit, diagonal mass, matrix-free
// stiffness), peak memory, time step and road substeps, time per step, setup, stepping and total wall
// time, whether the resolution check passes, and the verdict against the target (10 min, 8 GiB on 2 cores).
//
//   ./build/default/bench/bench_ground_response                  # 50 Hz, local time stepping (default)
//   ./build/default/bench/bench_ground_response --fmax-hz 25     # a quicker look
//   ./build/default/bench/bench_ground_response --no-lts --duration-s 0.05   # the asphalt's step everywhere
//   ./build/default/bench/bench_ground_response --scaling --duration-s 0.3    # 1 and 2 MPI ranks, 2 threads
//   ./build/default/bench/bench_ground_response --fmax-hz 25 --hemisphere     # then the hexahedral hemisphere on the
//                                                # same forces (its elements at the box's size), PPV side by side
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "ground_stage.hpp"
#include "roadvib/common/csv.hpp"
#ifdef ROADVIB_BENCH_HEMISPHERE
#include "roadvib/mesh/hex_hemisphere.hpp"
#endif
#include "bench_stages.hpp"
#include "ground_scaling.hpp"
#include "vehicle_stage.hpp"

int main(int argc, char** argv) {
  using namespace roadvib;
  CLI::App app{"bench_ground_response: the paper's ground model at 50 Hz under the truck's loads"};
  std::string out = "/tmp/roadvib_bench_ground";
  double fmax = 50, duration = 0, speed = 30;
  bool no_lts = false, scaling = false, hemisphere = false;
  double hemisphere_radius = 36, hemisphere_road = 40;
  app.add_option("--out", out, "work directory (overwritten)");
  app.add_option("--fmax-hz", fmax, "resolution target, Hz (50)");
  app.add_option("--speed-kmh", speed, "truck speed, km/h (30)");
  app.add_option("--duration-s", duration, "ground run length, s (0: ground_response's default window)");
  app.add_flag("--no-lts", no_lts, "no local time stepping: the whole model at the asphalt's explicit step");
  app.add_flag("--scaling", scaling,
               "1 process x 1 thread, 2 MPI ranks x 1 thread, 1 process x 2 threads (ground_response under mpirun)");
  app.add_flag("--hemisphere", hemisphere,
               "then the same forces on the hexahedral hemisphere (ground_response --mesh; elements of the box's size)");
  app.add_option("--hemisphere-radius-m", hemisphere_radius, "the hemisphere's radius, m (36)");
  app.add_option("--hemisphere-road-length-m", hemisphere_road, "the hemisphere's road length, m (40, the paper's)");
  CLI11_PARSE(app, argc, argv);

  const bench::BenchStages work(out);
  const auto& dir = work.dir();
  auto stage = [&](const std::string& name, const std::function<void()>& body) { return work.run(name, body); };
  stages::VehicleStageCase vc;
  vc.vehicle.speed_kmh = speed, vc.out = (dir / "vehicle").string();
  const auto veh = stage("truck_over_bump", [&] { stages::run_vehicle_stage(vc); });
  std::printf("\n");
  if (scaling) return bench::ground_scaling(dir, dir / "vehicle" / "contact_forces.csv", fmax, duration);
  stages::GroundCase gc;
  gc.forces = (dir / "vehicle" / "contact_forces.csv").string(), gc.fmax = fmax, gc.receivers = "0:24";
  gc.snapshot_every = 0, gc.out = (dir / "ground").string(), gc.duration = duration, gc.lts = !no_lts;
  const auto gr = stage("ground_response", [&] { stages::run_ground_stage(gc); });
  std::printf("\n");
  std::ifstream in(dir / "ground" / "run.json");
  const auto j = nlohmann::json::parse(in);
  const double steps = j.at("steps").get<double>(), stepping = j.at("stepping_s").get<double>();
  const auto warnings = j.at("warnings");
  std::printf("\nbench_ground_response: paper's ground model, truck at %g km/h over the plateau, f_max %g Hz%s\n", speed,
              fmax, no_lts ? " (no local time stepping)" : "");
  std::printf("  elements %d, nodes %d, DOFs %d\n", j.at("elements").get<int>(), j.at("nodes").get<int>(),
              j.at("dofs").get<int>());
  std::printf("  factor nonzeros: none (explicit spectral elements: diagonal mass, matrix-free stiffness)\n");
  std::printf("  dt %.4g s (stable %.4g s), road substeps %d, steps %.0f over %.3f s\n", j.at("dt_s").get<double>(),
              j.at("stable_dt_s").get<double>(), j.value("road_substeps", 1), steps, j.at("duration_s").get<double>());
  std::printf("  time per step %.2f ms; setup %.1f s, stepping %.1f s\n", 1e3 * stepping / steps, j.at("setup_s").get<double>(),
              stepping);
  std::printf("  wall: vehicle step %.1f s, ground step %.1f s (peak %.0f MB), total %.1f s\n", veh.seconds, gr.seconds,
              gr.peak_memory_mb, veh.seconds + gr.seconds);
  std::printf("  resolution check at %g Hz: %s\n", fmax,
              warnings.empty() ? "passes" : fmt::format("{} warnings (see {})", warnings.size(),
                                                        (dir / "ground" / "resolution.txt").string()).c_str());
  const double total = veh.seconds + gr.seconds;
  const bool time_ok = total <= 600, mem_ok = gr.peak_memory_mb <= 8192;
  std::printf("  target (10 min, 8 GiB on 2 cores): time %s (%.0f%% of 600 s), memory %s (%.0f%% of 8 GiB); the limiting "
              "figure is %s\n",
              time_ok ? "met" : "MISSED", 100 * total / 600, mem_ok ? "met" : "MISSED", 100 * gr.peak_memory_mb / 8192,
              total / 600 >= gr.peak_memory_mb / 8192 ? "the wall time" : "the memory");
#ifdef ROADVIB_BENCH_HEMISPHERE
  if (hemisphere) {
    // The mesher's hexahedral hemisphere for the case's soil and road, elements of the box's size, then the ground
    // stage on it with the same forces; the PPV of every component per receiver beside the box's.
    mesh::GroundMeshSpec ms;
    ms.layer_depths_m.clear();
    double depth = 0;
    for (std::size_t i = 0; i + 1 < gc.soil.size(); ++i) ms.layer_depths_m.push_back(depth += gc.soil[i].thickness_m);
    ms.road_layer_thickness_m.clear();
    for (const auto& l : gc.road) ms.road_layer_thickness_m.push_back(l.thickness_m);
    ms.road_width_m = gc.road_width, ms.road_axis_y_m = gc.road_axis, ms.road_length_m = hemisphere_road;
    const double size = gc.size > 0 ? gc.size : gc.order * gc.soil.front().shear_speed() / fmax / gc.ppw;  // the box's
    const auto spec = mesh::resolved(mesh::hex_spec_from(mesh::resolved(ms), hemisphere_radius, size));
    const auto hm = mesh::build_hex_hemisphere(spec);
    std::filesystem::create_directories(dir / "hex_mesh");
    mesh::write_hex_json(dir / "hex_mesh" / "hex_mesh.json", hm);
    stages::GroundCase hc = gc;
    hc.mesh = (dir / "hex_mesh").string(), hc.out = (dir / "ground_hemisphere").string();
    const auto hr = stage("ground_response --mesh", [&] { stages::run_ground_stage(hc); });
    const auto jh = nlohmann::json::parse(std::ifstream(dir / "ground_hemisphere" / "run.json"));
    const auto box = read_csv(dir / "ground" / "receivers.csv"), hem = read_csv(dir / "ground_hemisphere" / "receivers.csv");
    const auto peak = [](const Table& t, const std::string& c) {
      for (std::size_t q = 0; q < t.columns.size(); ++q)
        if (t.columns[q] == c) {
          double m = 0;
          for (double v : t.data[q]) m = std::max(m, std::abs(v));
          return m;
        }
      return 0.0;
    };
    std::printf("\nbench_ground_response --hemisphere: R %g m, %d elements, %d DOFs, dt %.4g s, %d road substeps, stepping "
                "%.1f s (box %.1f s), peak %.0f MB (box %.0f MB)\n",
                spec.radius_m, jh.at("elements").get<int>(), jh.at("dofs").get<int>(), jh.at("dt_s").get<double>(),
                jh.at("road_substeps").get<int>(), jh.at("stepping_s").get<double>(), stepping, hr.peak_memory_mb,
                gr.peak_memory_mb);
    std::printf("  receiver  PPV_z box / hemisphere mm/s (diff)   PPV_y   PPV_x\n");
    double worst = 0;
    for (int d = 0; d <= 24; ++d) {
      std::string line = fmt::format("  d{}m", d);
      for (const char* c : {"vz", "vy", "vx"}) {
        const std::string col = fmt::format("d{}m_{}_m_s", d, c);
        const double b = peak(box, col), h = peak(hem, col);
        line += fmt::format("  {:.4g} / {:.4g} ({:+.1f} %)", 1e3 * b, 1e3 * h, 100 * (h / b - 1));
        if (d >= 2 && std::string(c) == "vz") worst = std::max(worst, std::abs(h / b - 1));
      }
      std::printf("%s\n", line.c_str());
    }
    std::printf("  worst PPV_z difference at 2-24 m: %.1f %% (target 5 %%)\n", 100 * worst);
  }
#else
  if (hemisphere) std::printf("--hemisphere: this build has no mesher (ROADVIB_BUILD_MESHER=OFF)\n");
#endif
  return time_ok && mem_ok ? 0 : 2;
}
