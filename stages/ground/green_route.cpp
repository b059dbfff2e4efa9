// The ground stage's Green's-function route: the wheel tracks, the impulse runs' box and key, the cache,
// the convolution and the run's files (see the header).
#include "green_route.hpp"

#include "ground_checkpoint.hpp"
#include "green_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <tuple>

#include "roadvib/common/csv.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/ground/layer.hpp"
#include "roadvib/green/convolution.hpp"
#include "roadvib/green/green_cache.hpp"
#include "roadvib/green/green_store.hpp"
#include "roadvib/green/pulse.hpp"
#include "roadvib/green/track_green_run.hpp"

namespace roadvib::stages {

namespace fs = std::filesystem;

namespace {

constexpr double kTrackTolerance_m = 1e-3;

/// The key text of one entry: every input its functions depend on, one "name = value" per line; the
/// track's own lines last (so that the other entries of the same ground differ in those lines only).
std::string key_text(const GroundCase& c, const GroundSetup& s, const sem::GroundModelSpec& ms, bool springs,
                     const green::PulseSpec& pulse, const green::TrackPlace& place) {
  auto num = [](double v) { return fmt::format("{:.17g}", v); };
  std::string receivers;
  for (double d : s.distances_m) {
    if (!receivers.empty()) receivers += ',';
    receivers += num(d);
  }
  std::string k;
  k += "format = roadvib-green-2\n";
  k += fmt::format("roadvib = {}\n", ROADVIB_VERSION);
  k += "soil = " + soil_layers_text(c.soil) + "\n";
  k += "road = " + road_layers_text(c.road) + "\n";
  k += "eta_frequency_hz = " + num(c.eta_f) + "\n";
  k += "road_width_m = " + num(c.road_width) + "\nroad_axis_y_m = " + num(c.road_axis) + "\n";
  k += "patch_m = " + num(c.patch_l) + " x " + num(c.patch_w) + "\n";
  k += "fmax_hz = " + num(c.fmax) + "\norder = " + std::to_string(c.order) + "\npoints_per_wavelength = " + num(c.ppw) +
       "\nsize_m = " + num(c.size) + "\ndt_s = " + num(c.dt) + "\n";
  // Band-limited damping through two low-pass stages (ExplicitStepper): entries of the one-stage form are not used.
  k += "damping = " + c.damping + " " + num(s.damping_cutoff_hz) + (s.damping_cutoff_hz > 0 ? " two_stage" : "") +
       "\nlocal_time_stepping = " + (c.lts ? "1" : "0") + "\n";
  k += "margin_m = " + num(s.border.margin_m) + "\nbox_y_m = " + num(ms.y_min_m) + " " + num(ms.y_max_m) + "\ndepth_m = " +
       num(ms.depth_m) + "\n";
  k += "absorbing_layer = " + num(ms.absorbing_layer_m) + " " + num(ms.absorbing_amplitude) + " " +
       num(ms.absorbing_growth) + "\n";
  if (ms.absorbing_kind == sem::AbsorbingLayer::Kind::pml)  // keys of sponge runs as before
    k += "absorbing_kind = pml " + num(ms.pml_alpha_per_s) + " " + num(ms.pml_kappa_max) + " d0_from_soil_cp\n";
  k += std::string("viscous_springs = ") + (springs ? "1" : "0") + "\n";
  k += "receivers_m = " + receivers + "\nreceiver_output_dt_s = " + num(c.output_dt) + "\n";
  k += "pulse = " + num(pulse.f_pass_hz) + " " + num(pulse.f_stop_hz) + " " + num(pulse.ripple) + "\n";
  k += "track_y_m = " + num(place.y_m) + "\n";
  if (place.paired()) k += "twin_track_y_m = " + num(place.twin_y_m) + "\n";
  return k;
}

/// The key without its track lines (the ground the entries share).
std::string ground_part(const std::string& key) { return key.substr(0, key.rfind("\ntrack_y_m = ") + 1); }

/// "y = 1 m" or, for a paired entry, "y = -1 and 1 m (loaded together)".
std::string place_text(const green::TrackPlace& p) {
  return p.paired() ? fmt::format("y = {:g} and {:g} m (loaded together)", p.y_m, p.twin_y_m) : fmt::format("y = {:g} m", p.y_m);
}

/// The entries of this ground already in the cache folder, "y = -1, 1, -1 & 1 m" (none: "none").
std::string tracks_in_cache(const fs::path& dir, const std::string& key) {
  std::vector<std::pair<double, double>> ys;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const auto name = e.path().filename().string();
    if (name.rfind("green-", 0) != 0 || e.path().extension() != ".h5") continue;
    try {
      const auto h = green::read_track_green_header(e.path());
      if (ground_part(h.key_text) == ground_part(key) && green::key_hash(h.key_text) == h.key_hash)
        ys.emplace_back(h.track_y_m, h.twin_track_y_m);
    } catch (const InputError&) {
    }
  }
  auto order = [](const std::pair<double, double>& p) {
    return std::make_tuple(p.first, std::isnan(p.second) ? 0 : 1, std::isnan(p.second) ? 0.0 : p.second);
  };
  std::sort(ys.begin(), ys.end(), [&](const auto& a, const auto& b) { return order(a) < order(b); });
  if (ys.empty()) return "none";
  std::string out;
  for (const auto& [y, twin] : ys) {
    out += out.empty() ? "y = " : ", ";
    out += std::isnan(twin) ? fmt::format("{:g}", y) : fmt::format("{:g} & {:g}", y, twin);
  }
  return out + " m";
}

/// True when the wheels run on the two tracks in pairs, one on each, with the same x and force histories
/// (a planar vehicle: each axle's two wheels, written with the same force or halved from a per-axle file).
bool wheels_in_equal_pairs(const sem::WheelForces& f, const std::vector<double>& tracks) {
  if (tracks.size() != 2) return false;
  std::vector<std::size_t> on[2];
  for (std::size_t j = 0; j < f.n_wheels(); ++j) {
    const double y = f.wheels[j].y_m.empty() ? 0.0 : f.wheels[j].y_m.front();
    on[std::abs(y - tracks[0]) <= std::abs(y - tracks[1]) ? 0 : 1].push_back(j);
  }
  if (on[0].size() != on[1].size()) return false;
  std::vector<bool> used(f.n_wheels(), false);
  for (std::size_t a : on[0]) {
    const auto& wa = f.wheels[a];
    const auto twin = std::find_if(on[1].begin(), on[1].end(), [&](std::size_t b) {
      const auto& wb = f.wheels[b];
      return !used[b] && wa.x_m == wb.x_m && wa.F_N == wb.F_N && wa.F_dynamic_N == wb.F_dynamic_N;
    });
    if (twin == on[1].end()) return false;
    used[*twin] = true;
  }
  return true;
}

}  // namespace

void run_green_route(const GroundCase& c, const GroundSetup& s, const fs::path& checkpoints) {
  const auto& forces = s.forces;
  // The wheel tracks: each wheel's y must stay put (a wheel that changes lane needs the moving-load run).
  green::ConvolutionCase cc;
  cc.t_begin_s = s.t0_s, cc.duration_s = s.duration_s, cc.ramp_s = c.ramp, cc.x_shift_m = c.x_shift;
  cc.receiver_x_m = c.receiver_x, cc.load = s.load_part, cc.track_tolerance_m = kTrackTolerance_m;
  for (double d : s.distances_m) cc.receiver_names.push_back(receiver_name(d));
  std::vector<double> tracks;
  for (const auto& [lo, hi] : s.wheel_y_m) {
    if (hi - lo > kTrackTolerance_m) break;  // assign_tracks below names the wheel
    const double y = 0.5 * (lo + hi);
    if (std::none_of(tracks.begin(), tracks.end(), [&](double t) { return std::abs(t - y) <= kTrackTolerance_m; }))
      tracks.push_back(y);
  }
  std::sort(tracks.begin(), tracks.end());
  (void)green::assign_tracks(forces, tracks, cc);
  // How far along x the functions must reach: the farthest patch end from the receiver line during the run
  // (the wheels' x range over the run's samples is the setup's, box frame).
  const double needed = std::max(std::abs(c.receiver_x - s.x_lo_m), std::abs(c.receiver_x - s.x_hi_m)) + 0.5 * c.patch_l;
  const double x_max = c.green_x_max > 0 ? c.green_x_max : std::max(2.0, 2 * std::ceil(needed / 2 + 1e-9));
  require(x_max >= needed - 1e-9, "--green-x-max-m",
          fmt::format("{:g} m is shorter than this run needs: a tyre patch comes {:g} m from the receiver line", x_max, needed));
  // The impulse runs' box: the moving-load run's y range, depth and lattice along x (an element edge at the
  // load's x = 0 as at the receiver line there), symmetric about the load from -(x_max + margin) to x_max +
  // margin, so that the faces lie as far behind the load as ahead of the farthest recorded point (a
  // moving-load run's loads sit between its faces, not next to one).
  sem::GroundModelSpec ms = s.model;
  const double layer = ms.absorbing_layer_m;
  ms.x_min_m = -(x_max + s.border.margin_m + layer), ms.x_max_m = x_max + s.border.margin_m + layer;
  ms.x_lattice_origin_m = 0.0;
  auto model = sem::build_ground_model(ms);
  const bool springs = s.load_part == sem::LoadPart::total && c.springs;
  if (springs) model.box.set_boundary_springs({0.0, 0.0, 0.0});
  const auto steps = sem::plan_ground_steps(model, c.dt, c.lts, s.damping_cutoff_hz);
  const auto pulse = green::design_pulse(c.fmax, kGreenStopOverFmax * c.fmax, 1e-3);
  const double cs_min = ground::slowest_shear_speed(ms.soil);
  double lateral = 0;
  for (double y : tracks)
    for (double d : s.distances_m) lateral = std::max(lateral, std::abs(-d - y));
  // Surface waves travel at ~0.87-0.96 of the shear speed (Rayleigh): 0.85 bounds the slowest.
  const double duration =
      c.green_duration > 0 ? c.green_duration : std::hypot(x_max, lateral) / (0.85 * cs_min) + kGreenSettle_s;

  // The cache: what is there, what must be computed; refusals before anything is written.
  const fs::path cache = c.green_cache.empty() ? green::default_cache_dir() : fs::path(c.green_cache);
  struct Entry {
    green::TrackPlace place;
    std::string key;
    green::CacheLookup lookup;
    bool compute = false;
  };
  auto entry = [&](const green::TrackPlace& place) {
    Entry e{place, key_text(c, s, ms, springs, pulse, place), {}, false};
    e.lookup = green::look_up(cache, e.key, needed, duration);
    e.compute = c.green_compute == "always" || e.lookup.state != green::CacheLookup::State::hit;
    return e;
  };
  // Wheels in pairs with equal forces on two tracks (a planar vehicle): one impulse run with both tracks
  // loaded serves them, unless the two tracks are already stored one by one.
  std::vector<Entry> entries;
  if (wheels_in_equal_pairs(forces, tracks)) {
    Entry pair = entry({tracks[0], tracks[1]});
    Entry lower = entry({tracks[0]}), upper = entry({tracks[1]});
    if (pair.compute && !lower.compute && !upper.compute)
      entries = {std::move(lower), std::move(upper)};
    else
      entries = {std::move(pair)};
  } else {
    for (double y : tracks) entries.push_back(entry({y}));
  }
  for (const auto& e : entries)
    if (e.compute && c.green_compute == "never")
      throw InputError("--green-compute",
                       fmt::format("never: the Green's functions of the track{} {} are not usable in {} ({}; tracks "
                                   "of this ground there: {}): compute them (--green-compute missing)",
                                   e.place.paired() ? "s" : "", place_text(e.place), cache.string(),
                                   e.lookup.state == green::CacheLookup::State::missing ? "no entry" : e.lookup.reason,
                                   tracks_in_cache(cache, e.key)));
  const double dt = steps.dt_s;
  const auto k = std::max<std::size_t>(1, std::size_t(std::lround(c.output_dt > 0 ? c.output_dt / dt : 1.0)));
  const auto& xe = model.box.grid().x_m;
  const auto i0 = std::size_t(std::lower_bound(xe.begin(), xe.end(), -1e-9) - xe.begin());
  const auto i1 = std::size_t(std::lower_bound(xe.begin(), xe.end(), x_max - 1e-9) - xe.begin());
  const std::size_t n_x = green::recorded_edges(i1 - i0);
  const std::size_t n_classes = green::load_classes(c.order);
  const auto n_samples = std::size_t(std::ceil((duration + 2 * pulse.half_length_s) / (double(k) * dt))) + 2;

  OutputDir dir(c.out);
  dir.keep(c.forces, "--forces");
  print_representative_data_notice();
  std::printf("loads: %s force of %s from %s, t = %.3f..%.3f s, load path x = %.2f..%.2f m; Green's functions of %zu "
              "track%s in %zu entr%s (cache %s): impulse box x %.1f..%.1f, y %.1f..%.1f, depth %.1f m, absorbing layer %.1f m\n",
              sem::to_string(s.load_part), s.wheels.c_str(), c.forces.c_str(), s.t0_s, s.t0_s + s.duration_s, s.x_lo_m,
              s.x_hi_m, tracks.size(), tracks.size() == 1 ? "" : "s", entries.size(), entries.size() == 1 ? "y" : "ies",
              cache.string().c_str(), ms.x_min_m, ms.x_max_m,
              ms.y_min_m, ms.y_max_m, ms.depth_m, layer);
  // The estimate: the impulse runs still to compute, the stored functions, the cache and the convolution.
  const auto runs = std::size_t(std::count_if(entries.begin(), entries.end(), [](const Entry& e) { return e.compute; }));
  const std::vector<double> x_edges(xe.begin() + std::ptrdiff_t(i0), xe.begin() + std::ptrdiff_t(i1) + 1);
  std::vector<green::TrackPlace> places;
  for (const auto& e : entries) places.push_back(e.place);
  const Estimate extra = green_estimate(x_edges, c.order, dt, k, pulse.half_length_s, duration, places, runs, forces, cc,
                                        s.distances_m.size(), n_samples);
  const auto report = report_model(c, s, model, steps, n_samples, n_x * s.distances_m.size(), runs * n_classes,
                                   green_run_steps(dt, k, pulse.half_length_s, duration), extra);
  nlohmann::json jt = nlohmann::json::array();
  std::vector<green::TrackGreen> stored;
  stored.reserve(entries.size());
  double green_s = 0;
  for (auto& e : entries) {
    const Stopwatch sw;
    if (e.lookup.state == green::CacheLookup::State::refused)
      std::printf("warning: the cache entry %s is refused: %s; it is recomputed\n", e.lookup.file.string().c_str(),
                  e.lookup.reason.c_str());
    if (e.lookup.state == green::CacheLookup::State::too_small && e.compute)
      std::printf("cache: %s is too small (%s); it is recomputed\n", e.lookup.file.string().c_str(), e.lookup.reason.c_str());
    if (!e.compute) {
      stored.push_back(green::read_track_green(e.lookup.file));
      std::printf("Green's functions of the track%s %s: cached (%s)\n", e.place.paired() ? "s" : "",
                  place_text(e.place).c_str(), e.lookup.file.string().c_str());
    } else {
      green::TrackGreenRun run;
      run.track_y_m = e.place.y_m, run.twin_track_y_m = e.place.twin_y_m, run.patch_length_m = c.patch_l, run.patch_width_m = c.patch_w;
      run.receiver_distance_m = s.distances_m, run.x_max_m = x_max, run.duration_s = duration, run.pulse = pulse;
      run.output_dt_s = c.output_dt > 0 ? c.output_dt : dt, run.fmax_hz = c.fmax;
      run.run.steps = steps, run.run.dt_s = dt, run.run.local_time_stepping = c.lts;
      run.run.damping_cutoff_hz = s.damping_cutoff_hz;
      run.run.label = e.place.paired() ? fmt::format("green: tracks y = {:g}, {:g} m", e.place.y_m, e.place.twin_y_m)
                                       : fmt::format("green: track y = {:g} m", e.place.y_m);
      run.run.checkpoint = track_checkpoint(c, checkpoints, e.key,
                                            fmt::format("x_max_m = {:.17g}\nduration_s = {:.17g}\n", x_max, duration));
      std::fflush(stdout);
      auto g = green::run_track_green(model, run, std::cout);
      g.key_text = e.key, g.key_hash = green::key_hash(e.key);
      green::write_track_green(e.lookup.file, g);
      std::printf("wrote %s\n", e.lookup.file.string().c_str());
      finish_checkpoint(run.run.checkpoint);
      stored.push_back(std::move(g));
    }
    const double secs = sw.seconds();
    green_s += secs;
    nlohmann::json t = {{"y_m", e.place.y_m}, {"file", e.lookup.file.string()}, {"hash", green::key_hash(e.key)},
                        {"computed", e.compute}, {"seconds", secs}};
    if (e.place.paired()) t["twin_y_m"] = e.place.twin_y_m;
    jt.push_back(std::move(t));
  }
  const double above = green::force_energy_above(forces, cc, pulse.f_stop_hz);
  std::printf("forces: %.3g %% of the dynamic force's energy lies above the pulse's stop band %g Hz (left out)\n",
              100 * above, pulse.f_stop_hz);
  const Stopwatch conv;
  std::vector<const green::TrackGreen*> ptrs;
  for (const auto& g : stored) ptrs.push_back(&g);
  const Table table = green::convolve(ptrs, forces, cc);
  const double conv_s = conv.seconds();
  write_csv(dir.file("receivers.csv"), table);
  std::printf("convolution: %.2f s\n", conv_s);
  nlohmann::json j;
  j["method"] = "green";
  j["dt_s"] = dt, j["stable_dt_s"] = steps.stable_dt_s, j["road_substeps"] = steps.substeps;
  j["output_dt_s"] = stored.front().dt_s;
  j["elements"] = model.box.grid().n_elements(), j["nodes"] = model.box.grid().n_nodes(), j["dofs"] = model.box.n_dofs();
  j["peak_memory_mb"] = roadvib::peak_rss_mb();
  j["green"] = {{"cache_dir", cache.string()},
                {"x_max_m", stored.front().x_max_m},
                {"duration_s", stored.front().duration_s},
                {"pulse", {{"f_pass_hz", pulse.f_pass_hz}, {"f_stop_hz", pulse.f_stop_hz}, {"ripple", pulse.ripple},
                           {"length_s", 2 * pulse.half_length_s}}},
                {"tracks", jt},
                {"green_s", green_s},
                {"convolution_s", conv_s},
                {"force_energy_above_f_stop", above}};
  write_run_files(dir, c, s, report, j);
  dir.commit();
  std::printf("wrote %s (and resolution.txt, case.toml, run.json)\n", dir.final_path("receivers.csv").c_str());
}

}  // namespace roadvib::stages
