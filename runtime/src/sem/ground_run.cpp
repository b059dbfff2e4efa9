// The ground step for moving tyre loads on the spectral-element box (see the header).
#include "roadvib/sem/ground_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <functional>
#include <numbers>
#include <optional>

#include "roadvib/common/error.hpp"
#include "roadvib/common/interrupt.hpp"
#include "roadvib/common/text_key.hpp"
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

namespace {

namespace fs = std::filesystem;

/// Where a checkpoint keeps the snapshot files written up to it: FILE.snapshots/ (hard links where the file
/// system allows, so that keeping them costs no copy).
fs::path snapshot_store(const fs::path& file) {
  fs::path p = file;
  p += ".snapshots";
  return p;
}

void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (fs::exists(to, ec)) return;
  fs::create_directories(to.parent_path(), ec);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

/// What the stepping loop carries besides the stepper: the next step, the records, the open block of the
/// block means, how many of the snapshots written the checkpoint store already holds.
struct LoopState {
  std::size_t next_step = 0;
  std::vector<double> block_sum;
  double block_t = 0;
  std::size_t snapshots_kept = 0;
};

void write_checkpoint(const CheckpointPolicy& cp, LoopState& ls, std::size_t n_steps, double dt,
                      const ExplicitStepper* stepper, const ground::ReceiverRecorder& rec, const BoxSnapshots* snaps,
                      OutputDir* dir) {
  // Only the snapshots written since the last checkpoint are linked: the store keeps the earlier ones.
  // Split over processes, rank 0 writes the snapshots and keeps them (the others have no output folder).
  if (snaps && dir) {
    const auto& written = snaps->written();
    for (; ls.snapshots_kept < written.size(); ++ls.snapshots_kept)
      for (const auto& file : snaps->files(ls.snapshots_kept))
        link_or_copy(dir->file(file), snapshot_store(cp.file) / file);
  }
  CheckpointWriter w(cp.file);
  w.put(cp.key);
  w.put(std::uint64_t(ls.next_step)), w.put(std::uint64_t(n_steps)), w.put(dt);
  w.put(std::uint64_t(stepper ? 1 : 0));
  if (stepper) stepper->write_state(w);
  w.put(std::span<const double>(rec.t_s()));
  w.put(std::uint64_t(rec.data().size()));
  for (const auto& d : rec.data()) w.put(std::span<const double>(d));
  w.put(std::span<const double>(ls.block_sum)), w.put(ls.block_t);
  w.put(std::uint64_t(snaps ? snaps->calls() : 0));
  w.put(std::uint64_t(snaps ? snaps->written().size() : 0));
  if (snaps)
    for (const auto& [t, file] : snaps->written()) w.put(t), w.put(file);
  w.commit();
}

/// Restores a checkpoint of this run; returns the loop's state (next_step = n_steps: the run was complete).
LoopState read_checkpoint(const CheckpointPolicy& cp, std::size_t n_steps, double dt, ExplicitStepper& stepper,
                          ground::ReceiverRecorder& rec, BoxSnapshots* snaps, OutputDir* dir) {
  const std::string item = "--resume";
  CheckpointReader r(cp.file, item);
  const std::string key = r.get_text();
  if (key != cp.key)
    throw InputError(item, fmt::format("the checkpoint {} is of another run (its case differs: {}); resume with the "
                                       "command that made it, or remove the checkpoint",
                                       cp.file.string(), first_difference(key, cp.key)));
  LoopState ls;
  ls.next_step = std::size_t(r.get_u64());
  const auto n = std::size_t(r.get_u64());
  const double dt_c = r.get_double();
  if (n != n_steps || dt_c != dt || ls.next_step > n)
    r.damaged(fmt::format("{} steps of {:.6g} s (at step {}) where this run has {} of {:.6g} s", n, dt_c, ls.next_step,
                          n_steps, dt));
  if (r.get_u64() != 0)
    stepper.read_state(r);
  else if (ls.next_step != n)
    r.damaged("no stepper state before the run's end");
  auto t = r.get_doubles();
  const auto n_series = std::size_t(r.get_u64());
  if (n_series != rec.data().size())
    r.damaged(fmt::format("{} recorded series where this run has {}", n_series, rec.data().size()));
  std::vector<std::vector<double>> data(n_series);
  for (auto& d : data) d = r.get_doubles(t.size());
  ls.block_sum = r.get_doubles(), ls.block_t = r.get_double();
  const long calls = long(r.get_u64());
  const auto n_snaps = std::size_t(r.get_u64());
  if (n_snaps > 0 && !snaps) r.damaged("snapshots where this run writes none");
  std::vector<std::pair<double, std::string>> written(n_snaps);
  for (auto& [tt, file] : written) tt = r.get_double(), file = r.get_text();
  r.verify();
  rec.restore(std::move(t), std::move(data));
  if (snaps) {
    snaps->resume(calls, written);
    for (std::size_t k = 0; dir && k < written.size(); ++k)  // split over processes: rank 0 keeps them
      for (const auto& file : snaps->files(k)) {
        const fs::path kept = snapshot_store(cp.file) / file;
        std::error_code ec;
        if (!fs::exists(kept, ec)) r.damaged("the snapshot it kept, " + kept.string() + ", is missing");
        const fs::path staged = dir->file(file);
        fs::remove(staged, ec);
        link_or_copy(kept, staged);
      }
    ls.snapshots_kept = written.size();
  }
  return ls;
}

/// The whole box's nodal forces as the slab's: each on the slab's copy of its node, none where the node is
/// not in the slab (a ghost copy's force is harmless: the ghost's state comes from its owner).
void to_slab(const Halo& halo, std::vector<std::pair<std::size_t, double>>& f) {
  std::size_t k = 0;
  for (const auto& [dof, F] : f)
    if (std::size_t node = 0; halo.local_node(dof / 3, node)) f[k++] = {3 * node + dof % 3, F};
  f.resize(k);
}

/// "slab R of N: element columns a..b of n (x a..b m), K nodes; halo: H values per exchange" and the ranks' range.
std::string slab_report(const Halo& halo, const ElasticBox& box) {
  const SlabLayout& s = halo.layout();
  const BoxGrid& w = halo.global_grid();
  const double nodes = double(box.grid().n_nodes());
  return fmt::format("slab {} of {}: element columns {}..{} of {} (x {:.2f}..{:.2f} m), {} nodes with its ghosts (largest "
                     "slab {}); the halo sends {} values per exchange over all ranks\n",
                     s.rank + 1, s.ranks, s.e_begin, s.e_end - 1, w.nex(), w.x_m[s.e_begin], w.x_m[s.e_end],
                     box.grid().n_nodes(), std::size_t(halo.max(nodes)), halo.values_sent_per_update());
}

}  // namespace

void remove_checkpoint(const CheckpointPolicy& policy) {
  if (!policy.enabled()) return;
  std::error_code ec;
  fs::remove(policy.file, ec);
  fs::remove_all(snapshot_store(policy.file), ec);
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
  // One process's slab of a box split over processes (slab_partition.hpp): the counts are the whole box's,
  // the loads (the whole box's DOFs) go to the slab's copies of their nodes, each receiver is recorded by
  // the rank that owns it and broadcast from there at the end.
  const Halo* halo = box.halo();
  const BoxGrid& whole = halo ? halo->global_grid() : g;
  res.n_elements = whole.n_elements(), res.n_nodes = whole.n_nodes(), res.n_dofs = 3 * whole.n_nodes();
  for (std::size_t e = 0; e < g.n_elements(); ++e)
    if (!halo || halo->layout().owns_plane((e % g.nex()) * std::size_t(g.order)))  // an owned element column
      res.n_void += box.is_void(e), res.n_layered += box.is_layered(e);
  if (halo)
    res.n_void = std::size_t(halo->sum(double(res.n_void))), res.n_layered = std::size_t(halo->sum(double(res.n_layered)));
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
                     g.order, res.n_elements - res.n_void, whole.nex(), whole.ney(), whole.nez(), res.n_void, res.n_layered,
                     res.n_nodes,
                     res.n_dofs, dt, stepper.stable_dt(), n_steps, c.duration_s,
                     stepper.substeps() > 1 || !st.fine_element.empty()
                         ? fmt::format("; local time stepping: the road's elements take {} substeps (LTS stability ratio {:.2f})",
                                       stepper.substeps(), stepper.lts_stability_ratio())
                         : std::string());
  if (halo) log << slab_report(*halo, box);
  log.flush();  // the stepping starts: a log that is a file shows how the model was set up
  std::optional<BoxSnapshots> snaps;
  if ((dir || halo) && c.snapshot_every > 0) snaps.emplace(box, dir, BoxSnapshots::Part::surface, c.snapshot_every, "surface");
  require(c.record_block >= 1, "record_block", "must be at least 1");
  const auto block = std::size_t(c.record_block);
  const CheckpointPolicy& cp = c.checkpoint;
  LoopState ls;
  std::error_code ec;
  if (cp.enabled() && cp.resume && fs::exists(cp.file, ec)) {
    ls = read_checkpoint(cp, n_steps, dt, stepper, res.recorder, snaps ? &*snaps : nullptr, dir);
    res.resumed_step = ls.next_step;
    log << fmt::format("resumed from the checkpoint {} at step {} of {} (t = {:.4f} s)\n", cp.file.string(), ls.next_step,
                       n_steps, double(ls.next_step) * dt);
  } else if (cp.enabled() && cp.resume) {
    log << fmt::format("no checkpoint of this run in {}: it starts from the beginning\n", cp.file.parent_path().string());
  }
  // Split over processes, every rank resumes from the same step (or none does): its own file of one stop.
  if (halo && cp.enabled() && cp.resume && halo->max(double(ls.next_step)) != -halo->max(-double(ls.next_step)))
    throw InputError("--resume", fmt::format("the ranks' checkpoints in {} are not of one stop (this rank's resumes at "
                                             "step {}): resume needs every rank's file of the same interrupted run",
                                             cp.file.parent_path().string(), ls.next_step));
  std::vector<double>& block_sum = ls.block_sum;
  double& block_t = ls.block_t;
  using Clock = std::chrono::steady_clock;
  auto last_checkpoint = Clock::now();
  const auto checkpoint = [&](std::size_t next, bool with_state) {
    const Stopwatch sw;
    ls.next_step = next;
    write_checkpoint(cp, ls, n_steps, dt, with_state ? &stepper : nullptr, res.recorder, snaps ? &*snaps : nullptr, dir);
    ++res.checkpoints;
    std::error_code e;
    const auto bytes = fs::file_size(cp.file, e);
    log << fmt::format("checkpoint: step {} of {} (t = {:.4f} s) in {} ({:.1f} MB, {:.2f} s)\n", next, n_steps,
                       double(next) * dt, cp.file.string(), e ? 0.0 : double(bytes) / 1e6, sw.seconds());
    last_checkpoint = Clock::now();
  };
  res.setup_s = setup.seconds();
  const Stopwatch stepping;
  Progress progress(c.label + ": stepping", c.progress);
  progress.start_at(double(ls.next_step) / double(n_steps));
  std::vector<std::pair<std::size_t, double>> f;
  std::vector<double> state;
  for (std::size_t s = ls.next_step; s < n_steps; ++s) {
    f.clear();
    const double t = stepper.t();
    try {
      load(t, f);
    } catch (const Interrupted&) {
      // A load that stops the run (an interrupt seen while reading it): the state after the last whole step.
      if (cp.enabled()) checkpoint(s, true);
      throw;
    }
    if (halo) to_slab(*halo, f);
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
    bool due = cp.enabled() && cp.every_s > 0 &&
               std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= cp.every_s;
    if (halo && cp.enabled() && cp.every_s > 0) due = halo->max(due ? 1.0 : 0.0) > 0;  // all ranks at one step
    if (due) checkpoint(s + 1, true);
    if (halo) {
      // Split over processes, the ranks stop together: at the first step after which any of them has seen
      // a signal (each writes its checkpoint of that step).
      if (const int sig = int(halo->max(double(interrupt_signal()))); sig != 0) {
        if (cp.enabled()) checkpoint(s + 1, true);
        halo->barrier();  // every rank's checkpoint is written before any of them stops
        throw Interrupted(sig);
      }
    }
    try {
      progress.update(double(s + 1) / double(n_steps));
    } catch (const Interrupted&) {
      // The state after this whole step: a resumed run continues with the next one.
      if (halo) continue;  // the ranks' common check above stops them at the next step
      if (cp.enabled()) checkpoint(s + 1, true);
      throw;
    }
  }
  progress.finish();
  if (halo) {  // each receiver's records from the rank that owns it (the others recorded zeros)
    const auto& located = res.recorder.receivers();
    const std::size_t nt = res.recorder.t_s().size(), nc = ground::kReceiverComponents;
    std::vector<std::vector<double>> data = res.recorder.data();
    std::vector<double> series(nc * nt);
    for (std::size_t r = 0; r < located.size(); ++r) {
      std::size_t ex = 0;
      double xi = 0;
      locate_1d(whole.x_m, located[r].position_m[0], ex, xi);
      for (std::size_t k = 0; k < nc; ++k) std::copy(data[nc * r + k].begin(), data[nc * r + k].end(), series.begin() + long(k * nt));
      halo->broadcast(series, halo->column_owner(ex));
      for (std::size_t k = 0; k < nc; ++k)
        data[nc * r + k].assign(series.begin() + long(k * nt), series.begin() + long((k + 1) * nt));
    }
    res.recorder.restore(res.recorder.t_s(), std::move(data));
  }
  if (cp.enabled()) checkpoint(n_steps, false);
  if (snaps) snaps->finish();
  res.stepping_s = stepping.seconds();
  res.peak_rss_mb = roadvib::peak_rss_mb();
  log << fmt::format("setup {:.2f} s, stepping {:.2f} s ({:.3g} ms per step), peak memory {:.0f} MB\n", res.setup_s,
                     res.stepping_s, 1e3 * res.stepping_s / double(n_steps), res.peak_rss_mb);
  if (halo) {
    // The halo's share of the run: the slowest rank's exchanges (their waiting included).
    res.halo_updates = halo->updates(), res.halo_s = halo->max(halo->update_seconds());
    log << fmt::format("halo: {} exchanges of the ghost planes, {:.2f} s on the slowest rank ({:.3g} ms each)\n",
                       res.halo_updates, res.halo_s, 1e3 * res.halo_s / double(std::max<std::size_t>(1, res.halo_updates)));
  }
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
