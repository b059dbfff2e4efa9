// What a vehicle-step run will take, from its sizes and a short timing of the system's own evaluation (see
// vehicle_run.hpp).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/resources.hpp"
#include "roadvib/vehicle/vehicle_run.hpp"

namespace roadvib::vehicle {

namespace {
// Per integration step, as this integrator's Newton iterations run on the shipped models: evaluations of the
// residual and of the Jacobians with it.
constexpr double kResidualsPerStep = 1.7, kJacobiansPerStep = 0.7;
// The outputs: a value of a CSV table written, s; the plot (gnuplot, three panels) and the other files, s;
// the tables' memory beside their values (the plot's copies of the series), the process's base, MB.
constexpr double kSecondsPerValue = 0.25e-6;
constexpr double kPlotSeconds = 0.15;
constexpr double kTableCopies = 1.5;
constexpr double kBaseMb = 5;
}  // namespace

Estimate estimate_vehicle_run(VehicleSystem& sys, const RunOptions& opt) {
  const auto rows = double(std::lround(opt.duration_s / opt.output_dt_s) + 1);
  const double steps = std::ceil(opt.duration_s / opt.integrator.dt_s);
  const WheelLayout L = opt.wheels.wheels.empty() ? wheel_layout(sys.model(), std::nullopt) : opt.wheels;
  const int na = sys.n_all(), ni = na - sys.n_free();
  const double columns = 1 + 6.0 * L.n_axles + 7.0 * double(L.wheels.size()) + 1 + 2.0 * na + ni;
  // The system evaluated at rest at the start (the run sets its own state from the static equilibrium on).
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys.n_free());
  sys.set_state(opt.t0_s, zero, zero, zero);
  Evaluation ev;
  const double residual = seconds_per_call([&] { sys.evaluate(false, ev); }, 20, 0.002);
  const double jacobian = seconds_per_call([&] { sys.evaluate(true, ev); }, 20, 0.002);
  const double per_step = kResidualsPerStep * residual + kJacobiansPerStep * jacobian;
  Estimate e;
  // The base: the program and what the process holds now (earlier stages of a whole run).
  e.add_memory("tables", kTableCopies * rows * columns * 8 / (1024.0 * 1024.0)).add_memory("base", std::max(kBaseMb, rss_mb()));
  e.add_time("integration", steps * per_step).add_time("outputs", rows * columns * kSecondsPerValue + kPlotSeconds);
  e.basis = fmt::format("{:.0f} steps at {:.3g} us (the model's evaluation timed), {:.0f} output rows of {:.0f} columns",
                        steps, 1e6 * per_step, rows, columns);
  return e;
}

}  // namespace roadvib::vehicle
