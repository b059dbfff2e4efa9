// The ground step for moving tyre loads on the spectral-element box (see the header).
#include "roadvib/sem/ground_run.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <numbers>
#include <optional>

#include "roadvib/common/error.hpp"
#include "roadvib/common/progress.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/sem/box_snapshots.hpp"
#include "roadvib/sem/explicit_stepper.hpp"

namespace roadvib::sem {

GroundSteps plan_ground_steps(const GroundModel& model, double dt_s, bool local_time_stepping, double cutoff_hz) {
  GroundSteps st;
  const ElasticBox& box = model.box;
  require(cutoff_hz >= 0, "--damping-cutoff-hz", "must not be negative");
  st.damping_tau_s = cutoff_hz > 0 ? 1 / (2 * std::numbers::pi * cutoff_hz) : 0;
  st.lambda_max = max_eigenvalue(box);
  const bool road = std::any_of(model.road_element.begin(), model.road_element.end(), [](auto f) { return f != 0; });
  if (local_time_stepping && road) {
    const auto plan = plan_local_time_stepping(box, model.road_element, 0.9, dt_s, st.lambda_max, st.damping_tau_s);
    st.dt_s = plan.dt_s, st.substeps = plan.substeps, st.stable_dt_s = plan.coarse_stable_dt_s;
    st.fine_element = model.road_element;
  } else {
    st.stable_dt_s = stable_step_s(box, 1.05 * st.lambda_max, st.damping_tau_s);
    st.dt_s = dt_s > 0 ? dt_s : 0.9 * st.stable_dt_s;
  }
  return st;
}

GroundRunResult run_ground_loaded(const GroundModel& model,
                                  const std::function<void(double, std::vector<std::pair<std::size_t, double>>&)>& load,
                                  const GroundRunCase& c, std::ostream& log, OutputDir* dir) {
  const Stopwatch setup;
  require(c.duration_s > 0, "--duration-s", "must be positive");
  require(c.ramp_s >= 0, "--ramp-s", "must not be negative");
  GroundRunResult res;
  const ElasticBox& box = model.box;
  const BoxGrid& g = box.grid();
  res.n_elements = g.n_elements(), res.n_nodes = g.n_nodes(), res.n_dofs = box.n_dofs();
  for (std::size_t e = 0; e < g.n_elements(); ++e) res.n_void += box.is_void(e), res.n_layered += box.is_layered(e);
  const GroundSteps st =
      c.steps.dt_s > 0 ? c.steps : plan_ground_steps(model, c.dt_s, c.local_time_stepping, c.damping_cutoff_hz);
  const double dt = st.dt_s;
  std::optional<ExplicitStepper> stepper_store;
  if (st.fine_element.empty())
    stepper_store.emplace(box, dt, st.lambda_max, st.damping_tau_s);
  else
    stepper_store.emplace(box, dt, LocalTimeStepping{st.fine_element, st.substeps, st.stable_dt_s}, st.damping_tau_s);
  ExplicitStepper& stepper = *stepper_store;
  res.dt_s = dt, res.stable_dt_s = stepper.stable_dt(), res.substeps = stepper.substeps();
  std::vector<ground::Receiver> recs;
  for (const auto& [name, p] : c.receivers) recs.push_back(locate_receiver(box, name, p));
  res.recorder = ground::ReceiverRecorder(std::move(recs));
  const auto n_steps = static_cast<std::size_t>(std::ceil(c.duration_s / dt - 1e-9)) + 1;
  res.n_steps = n_steps;
  log << fmt::format("ground model: order {}, {} elements ({} x {} x {}; {} void, {} with road layers inside), {} nodes, "
                     "{} DOF; dt = {:.4g} s (stable {:.4g} s), {} steps over {:.3f} s{}\n",
                     g.order, res.n_elements - res.n_void, g.nex(), g.ney(), g.nez(), res.n_void, res.n_layered, res.n_nodes,
                     res.n_dofs, dt, stepper.stable_dt(), n_steps, c.duration_s,
                     stepper.substeps() > 1 || !st.fine_element.empty()
                         ? fmt::format("; local time stepping: the road's elements take {} substeps (LTS stability ratio {:.2f})",
                                       stepper.substeps(), stepper.lts_stability_ratio())
                         : std::string());
  std::optional<BoxSnapshots> snaps;
  if (dir && c.snapshot_every > 0) snaps.emplace(box, *dir, BoxSnapshots::Part::surface, c.snapshot_every, "surface");
  res.setup_s = setup.seconds();
  const Stopwatch stepping;
  Progress progress(c.label + ": stepping", c.progress);
  std::vector<std::pair<std::size_t, double>> f;
  require(c.record_block >= 1, "record_block", "must be at least 1");
  const auto block = std::size_t(c.record_block);
  std::vector<double> state, block_sum;
  double block_t = 0;
  for (std::size_t s = 0; s < n_steps; ++s) {
    f.clear();
    const double t = stepper.t();
    load(t, f);
    if (c.ramp_s > 0 && t < c.ramp_s) {
      const double w = 0.5 * (1 - std::cos(std::numbers::pi * t / c.ramp_s));  // raised cosine switch-on
      for (auto& p : f) p.second *= w;
    }
    stepper.step(f);
    if (block == 1) {
      record_step(res.recorder, stepper);
    } else {
      // Block means, summed in step order as receivers.csv's decimation sums them.
      step_state(res.recorder.receivers(), stepper, state);
      if (s % block == 0) block_sum.assign(state.size(), 0.0), block_t = 0;
      for (std::size_t i = 0; i < state.size(); ++i) block_sum[i] += state[i];
      block_t += stepper.t() - stepper.dt();
      if (s % block == block - 1) {
        for (double& x : block_sum) x /= double(block);
        res.recorder.record(block_t / double(block), block_sum);
      }
    }
    if (snaps) snaps->record(stepper);
    progress.update(double(s + 1) / double(n_steps));
  }
  progress.finish();
  if (snaps) snaps->finish();
  res.stepping_s = stepping.seconds();
  res.peak_rss_mb = roadvib::peak_rss_mb();
  log << fmt::format("setup {:.2f} s, stepping {:.2f} s ({:.3g} ms per step), peak memory {:.0f} MB\n", res.setup_s,
                     res.stepping_s, 1e3 * res.stepping_s / double(n_steps), res.peak_rss_mb);
  return res;
}

GroundRunResult run_ground(const GroundModel& model, const MovingTyreLoads& loads, const GroundRunCase& c, std::ostream& log,
                           OutputDir* dir) {
  loads.validate(c.t_begin_s, c.t_begin_s + c.duration_s);
  auto res = run_ground_loaded(
      model, [&](double t, std::vector<std::pair<std::size_t, double>>& out) { loads.nodal_forces(c.t_begin_s + t, out); }, c,
      log, dir);
  return res;
}

}  // namespace roadvib::sem
