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
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "ground_stage.hpp"
#include "bench_stages.hpp"
#include "ground_scaling.hpp"
#include "vehicle_stage.hpp"

int main(int argc, char** argv) {
  using namespace roadvib;
  CLI::App app{"bench_ground_response: the paper's ground model at 50 Hz under the truck's loads"};
  std::string out = "/tmp/roadvib_bench_ground";
  double fmax = 50, duration = 0, speed = 30;
  bool no_lts = false, scaling = false;
  app.add_option("--out", out, "work directory (overwritten)");
  app.add_option("--fmax-hz", fmax, "resolution target, Hz (50)");
  app.add_option("--speed-kmh", speed, "truck speed, km/h (30)");
  app.add_option("--duration-s", duration, "ground run length, s (0: ground_response's default window)");
  app.add_flag("--no-lts", no_lts, "no local time stepping: the whole model at the asphalt's explicit step");
  app.add_flag("--scaling", scaling,
               "1 process x 1 thread, 2 MPI ranks x 1 thread, 1 process x 2 threads (ground_response under mpirun)");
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
  return time_ok && mem_ok ? 0 : 2;
}
