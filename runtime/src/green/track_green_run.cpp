// One Green's-function run: the unit impulse on a patch, the surface grid along x, block-mean recording.
#include "roadvib/green/track_green_run.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/green/pulse.hpp"
#include "roadvib/sem/moving_load.hpp"

namespace roadvib::green {

TrackGreen run_track_green(const sem::GroundModel& model, const TrackGreenRun& spec, std::ostream& log) {
  const sem::ElasticBox& box = model.box;
  const sem::BoxGrid& g = box.grid();
  require(spec.x_max_m > 0, "--green-x-max-m", fmt::format("must be > 0, got {:g}", spec.x_max_m));
  require(spec.duration_s > 0, "--green-duration-s", fmt::format("must be > 0, got {:g}", spec.duration_s));
  require(spec.pulse.half_length_s > 0, "pulse", "not designed (design_pulse)");
  require(!spec.receiver_distance_m.empty(), "--receivers-m", "at least one receiver");
  // The recording points: the edges from -x_max to x_max about the edge at x = 0 (rounded out to an edge);
  // the elements between them must be one lattice (sem::GroundModelSpec::x_lattice_origin_m).
  const double tol = 1e-9 * (g.x_m.back() - g.x_m.front());
  const auto it0 = std::find_if(g.x_m.begin(), g.x_m.end(), [&](double x) { return std::abs(x) <= tol; });
  if (it0 == g.x_m.end()) throw std::invalid_argument("run_track_green: the model has no element edge at x = 0");
  const auto e0 = std::size_t(it0 - g.x_m.begin());
  const auto it1 = std::find_if(it0, g.x_m.end(), [&](double x) { return x >= spec.x_max_m - tol; });
  require(it1 != g.x_m.end(), "--green-x-max-m",
          fmt::format("{:g} m lies beyond the model (x up to {:g} m)", spec.x_max_m, g.x_m.back()));
  const auto E = std::size_t(it1 - it0);
  require(e0 >= E, "--green-x-max-m", fmt::format("{:g} m lies beyond the model (x down to {:g} m)", spec.x_max_m, g.x_m.front()));
  const double h = g.x_m[e0 + 1] - g.x_m[e0];
  for (std::size_t e = e0 - E; e < e0 + E; ++e)
    if (std::abs(g.x_m[e + 1] - g.x_m[e] - h) > 1e-9 * h)
      throw std::invalid_argument("run_track_green: the elements along x between -x_max and x_max are not one lattice");
  TrackGreen out;
  out.order = g.order;
  const auto N = std::size_t(g.order);
  set_lattice(out, h, E, box.gll().x);
  const std::size_t n_classes = out.n_classes();
  out.track_y_m = spec.track_y_m, out.twin_track_y_m = spec.twin_track_y_m, out.patch_length_m = spec.patch_length_m, out.patch_width_m = spec.patch_width_m;
  out.receiver_distance_m = spec.receiver_distance_m;
  out.duration_s = spec.duration_s, out.fmax_hz = spec.fmax_hz;
  out.version = ROADVIB_VERSION;

  // The patches' lateral extents (one newton on each), on the road strip when there is one.
  const double hw = 0.5 * spec.patch_width_m;
  std::vector<double> centres{spec.track_y_m};
  if (out.paired()) {
    require(std::abs(spec.twin_track_y_m - spec.track_y_m) >= spec.patch_width_m, "wheel track",
            fmt::format("the twin patch at y = {:g} m overlaps the patch at y = {:g} m (width {:g} m)",
                        spec.twin_track_y_m, spec.track_y_m, spec.patch_width_m));
    centres.push_back(spec.twin_track_y_m);
  }
  for (double yc : centres)
    if (model.road_y_max_m > model.road_y_min_m)
      require(yc - hw >= model.road_y_min_m - 1e-9 && yc + hw <= model.road_y_max_m + 1e-9, "wheel track",
              fmt::format("the patch at y = {:g}..{:g} m leaves the road strip y = {:g}..{:g} m", yc - hw, yc + hw,
                          model.road_y_min_m, model.road_y_max_m));

  // Sampling: block means of k steps, dt_G = k dt; the pulse's centre on a block start, lag0 blocks in.
  sem::GroundRunCase rc = spec.run;
  require(rc.steps.dt_s > 0, "run_track_green", "the steps must be planned (plan_ground_steps)");
  const double dt = rc.steps.dt_s;
  const auto k = std::max<std::size_t>(1, std::size_t(std::lround(spec.output_dt_s / dt)));
  const double dt_g = double(k) * dt;
  out.dt_s = dt_g, out.step_dt_s = dt;
  out.lag0 = std::size_t(std::ceil(spec.pulse.half_length_s / dt_g - 1e-9));
  const double t_centre = double(out.lag0) * dt_g;
  out.n_t = out.lag0 + std::size_t(std::ceil(spec.duration_s / dt_g - 1e-9)) + 1;
  out.pulse = spec.pulse;
  // Unit area over the steps at which the stepper applies it: sum p(t_n) dt = 1.
  const auto half_steps = long(std::ceil(spec.pulse.half_length_s / dt));
  double area = 0;
  for (long s = -half_steps; s <= half_steps; ++s) area += pulse_value(spec.pulse, double(s) * dt) * dt;

  rc.receivers.clear();
  for (double d : spec.receiver_distance_m)
    for (double x : out.x_m) rc.receivers.push_back({fmt::format("d{:g}m_x{:g}m", d, x), {x, -d, model.surface_z_m(-d)}});
  for (double d : spec.receiver_distance_m) out.receiver_z_m.push_back(model.surface_z_m(-d));
  rc.duration_s = double(out.n_t * k - 1) * dt;  // n_t whole blocks of k steps (run_ground_loaded: duration / dt + 1 steps)
  rc.ramp_s = 0, rc.t_begin_s = 0, rc.record_block = int(k), rc.snapshot_every = 0;
  const std::string what = out.paired() ? fmt::format("the tracks y = {:g} and {:g} m loaded together", spec.track_y_m,
                                                      spec.twin_track_y_m)
                                        : fmt::format("the track y = {:g} m", spec.track_y_m);
  log << fmt::format("Green's functions of {}: band-limited impulse (flat within {:g} to {:g} Hz, "
                     "stop from {:g} Hz, {:g} s long) on the nodes of {} load classes (x = {:.3f}..{:.3f} m in an "
                     "element of {:.3f} m), recorded at {} element edges along x = -{:g}..{:g} m on {} receiver lines, "
                     "{:g} s after its centre, sampled every {:g} s\n",
                     what, spec.pulse.ripple, spec.pulse.f_pass_hz, spec.pulse.f_stop_hz, 2 * spec.pulse.half_length_s,
                     n_classes, out.load_x_m.front(), out.load_x_m.back(), h, out.x_m.size(), out.x_max_m,
                     out.x_max_m, spec.receiver_distance_m.size(), spec.duration_s, dt_g);
  const std::size_t nx = out.x_m.size(), nr = out.n_receivers();
  out.data.assign(n_classes * nr * nx * kGreenComponents * out.n_t, 0.0f);
  std::vector<sem::CheckpointPolicy> finished;
  for (std::size_t a = 0; a < n_classes; ++a) {
    // One unit line load (the patches' lateral shape) on the surface nodes of class a at x = load_x_m[a].
    std::vector<std::pair<std::size_t, double>> unit;
    for (double yc : centres) sem::add_node_line_forces(box, e0 * N + a, yc - hw, yc + hw, 1.0, unit);
    sem::GroundRunCase run = rc;
    if (spec.run.checkpoint.enabled()) {
      // One checkpoint per class, each kept to the end of the last class (a resume skips the finished ones).
      const auto& f = spec.run.checkpoint.file;
      run.checkpoint.file = f.parent_path() / fmt::format("{}-class{}{}", f.stem().string(), a, f.extension().string());
      run.checkpoint.key += fmt::format("load_class = {}\n", a);
      run.checkpoint.keep_final = true;
      finished.push_back(run.checkpoint);
    }
    run.label = fmt::format("{} (load class {}/{})", spec.run.label, a + 1, n_classes);
    const auto res = sem::run_ground_loaded(
        model,
        [&](double t, std::vector<std::pair<std::size_t, double>>& f) {
          const double p = pulse_value(spec.pulse, t - t_centre) / area;
          if (p == 0) return;
          for (const auto& [dof, v] : unit) f.emplace_back(dof, p * v);
        },
        run, log);
    const auto& rec = res.recorder;
    require(rec.t_s().size() >= out.n_t, "run_track_green", "fewer samples than planned");
    for (std::size_t r = 0; r < nr; ++r)
      for (std::size_t i = 0; i < nx; ++i)
        for (std::size_t c = 0; c < kGreenComponents; ++c) {
          const auto& s = rec.series(r * nx + i, int(c));
          float* dst = out.series(a, r, i, c);
          for (std::size_t q = 0; q < out.n_t; ++q) dst[q] = float(s[q]);
        }
  }
  for (const auto& p : finished) sem::remove_checkpoint(p);
  return out;
}

}  // namespace roadvib::green
