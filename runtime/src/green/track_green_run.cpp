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
  // The recording grid: the elements from the edge at x = 0 to the first edge at or beyond x_max.
  const double tol = 1e-9 * (g.x_m.back() - g.x_m.front());
  const auto e0 = std::find_if(g.x_m.begin(), g.x_m.end(), [&](double x) { return std::abs(x) <= tol; });
  if (e0 == g.x_m.end()) throw std::invalid_argument("run_track_green: the model has no element edge at x = 0");
  const auto e1 = std::find_if(e0, g.x_m.end(), [&](double x) { return x >= spec.x_max_m - tol; });
  require(e1 != g.x_m.end(), "--green-x-max-m",
          fmt::format("{:g} m lies beyond the model (x up to {:g} m)", spec.x_max_m, g.x_m.back()));
  TrackGreen out;
  out.x_edges_m.assign(e0, e1 + 1);
  out.x_edges_m.front() = 0.0;
  out.x_m = sem::node_coordinates(out.x_edges_m, box.gll());
  out.order = g.order;
  out.track_y_m = spec.track_y_m, out.twin_track_y_m = spec.twin_track_y_m, out.patch_length_m = spec.patch_length_m, out.patch_width_m = spec.patch_width_m;
  out.receiver_distance_m = spec.receiver_distance_m;
  out.x_max_m = out.x_edges_m.back(), out.duration_s = spec.duration_s, out.fmax_hz = spec.fmax_hz;
  out.version = ROADVIB_VERSION;

  // The unit load's nodal forces (one newton on each patch), on the road strip when there is one.
  const double hl = 0.5 * spec.patch_length_m, hw = 0.5 * spec.patch_width_m;
  std::vector<double> centres{spec.track_y_m};
  if (out.paired()) {
    require(std::abs(spec.twin_track_y_m - spec.track_y_m) >= spec.patch_width_m, "wheel track",
            fmt::format("the twin patch at y = {:g} m overlaps the patch at y = {:g} m (width {:g} m)",
                        spec.twin_track_y_m, spec.track_y_m, spec.patch_width_m));
    centres.push_back(spec.twin_track_y_m);
  }
  std::vector<std::pair<std::size_t, double>> unit;
  for (double yc : centres) {
    const double y0 = yc - hw, y1 = yc + hw;
    if (model.road_y_max_m > model.road_y_min_m)
      require(y0 >= model.road_y_min_m - 1e-9 && y1 <= model.road_y_max_m + 1e-9, "wheel track",
              fmt::format("the patch at y = {:g}..{:g} m leaves the road strip y = {:g}..{:g} m", y0, y1,
                          model.road_y_min_m, model.road_y_max_m));
    sem::add_patch_forces(box, spec.load_x_m - hl, spec.load_x_m + hl, y0, y1, 1.0, unit);
  }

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
                     "stop from {:g} Hz, {:g} s long) at x = 0, recorded at {} points along x = 0..{:g} m on {} "
                     "receiver lines, {:g} s after its centre, sampled every {:g} s\n",
                     what, spec.pulse.ripple, spec.pulse.f_pass_hz, spec.pulse.f_stop_hz,
                     2 * spec.pulse.half_length_s, out.x_m.size(), out.x_max_m, spec.receiver_distance_m.size(),
                     spec.duration_s, dt_g);
  const auto res = sem::run_ground_loaded(
      model,
      [&](double t, std::vector<std::pair<std::size_t, double>>& f) {
        const double p = pulse_value(spec.pulse, t - t_centre) / area;
        if (p == 0) return;
        for (const auto& [dof, v] : unit) f.emplace_back(dof, p * v);
      },
      rc, log);
  const auto& rec = res.recorder;
  require(rec.t_s().size() >= out.n_t, "run_track_green", "fewer samples than planned");
  const std::size_t nx = out.x_m.size(), nr = out.n_receivers();
  out.data.assign(nr * nx * kGreenComponents * out.n_t, 0.0f);
  for (std::size_t r = 0; r < nr; ++r)
    for (std::size_t i = 0; i < nx; ++i)
      for (std::size_t c = 0; c < kGreenComponents; ++c) {
        const auto& s = rec.series(r * nx + i, int(c));
        float* dst = out.series(r, i, c);
        for (std::size_t q = 0; q < out.n_t; ++q) dst[q] = float(s[q]);
      }
  return out;
}

}  // namespace roadvib::green
