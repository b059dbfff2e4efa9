// bench_vehicle: wall time and steps per second of the vehicle step, 5 s at 30 km/h over the validation
// plateau at dt = 1e-4 s, for each model and tyre model: the planar reference truck (target: < 0.1 s with
// point-follower tyres) and the 3D two-axle truck and passenger car (target: < 0.2 s each).
// Usage: bench_vehicle [repeats=5] [MODEL:TYRE ...]; prints the best of the repeats.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "registry.hpp"
#include "roadvib/vehicle/vehicle_case.hpp"

using namespace roadvib;

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 5;
  std::vector<std::pair<std::string, std::string>> runs = {{"truck_2d", "point"}, {"truck_2d", "disc"},
                                                           {"truck_2d", "cam"},   {"truck_3d", "point"},
                                                           {"truck_3d", "disc"},  {"car_3d", "point"},
                                                           {"car_3d", "disc"}};
  if (argc > 2) {
    runs.clear();
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      const auto colon = a.find(':');
      runs.emplace_back(a.substr(0, colon), colon == std::string::npos ? "point" : a.substr(colon + 1));
    }
  }
  std::printf("%-10s %-6s %6s %6s %10s %12s %14s %10s %10s\n", "model", "tyre", "dof", "wheels", "steps", "wall_s",
              "steps_per_s", "newton", "jacobians");
  for (const auto& [model_name, tyre] : runs) {
    double best = 1e300, setup_best = 1e300;
    vehicle::RunResult keep;
    int dof = 0;
    for (int r = 0; r < repeats; ++r) {
      auto t0 = std::chrono::steady_clock::now();
      vehicle::VehicleCase c;
      c.model = model_name;
      c.tyre = tyre;
      c.duration_s = 5.0;
      c.dt_s = 1e-4;
      c.output_dt_s = 5e-4;  // the runtime's default output step (2 kHz)
      c.x0_m = -5.0;
      c.progress = false;
      auto model = models::make_model(c.model);
      dof = model->n_free();
      auto pv = vehicle::prepare_vehicle(*model, c);
      auto t1 = std::chrono::steady_clock::now();
      auto res = vehicle::run_vehicle(*pv.system, pv.run);
      auto t2 = std::chrono::steady_clock::now();
      double run_s = std::chrono::duration<double>(t2 - t1).count();
      double setup_s = std::chrono::duration<double>(t1 - t0).count();
      if (run_s < best) best = run_s, keep = std::move(res);
      setup_best = std::min(setup_best, setup_s);
    }
    std::printf("%-10s %-6s %6d %6zu %10ld %12.4f %14.0f %10ld %10ld   (setup incl. envelope tables %.4f s)\n",
                model_name.c_str(), tyre.c_str(), dof, keep.wheels.wheels.size(), keep.steps, best, keep.steps / best,
                keep.newton_iterations, keep.jacobians, setup_best);
  }
  return 0;
}
