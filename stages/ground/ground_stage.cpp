// The ground stage: its schema and the moving-load run of the paper's model on the spectral-element box
// (runtime/sem): the moving tyre loads, the stepping and receivers.csv (the shared setup: ground_setup.cpp;
// the Green's-function route: green_route.cpp).
#include "ground_stage.hpp"

#include "ground_checkpoint.hpp"
#include "ground_setup.hpp"
#include "green_route.hpp"
#include "hemisphere_route.hpp"
#include "process_ranks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "roadvib/common/csv.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/interrupt.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/ground/layer_text.hpp"
#include "roadvib/ground/resolution.hpp"
#include "roadvib/sem/box_memory.hpp"
#include "roadvib/sem/box_resolution.hpp"
#include "roadvib/sem/contact_forces.hpp"
#include "roadvib/sem/ground_run.hpp"

namespace roadvib::stages {


std::vector<double> parse_distances(const std::string& text, const std::string& item) {
  std::vector<double> dist;
  const char sep = text.find(':') != std::string::npos ? ':' : ',';
  const auto f = ground::split(text, sep, true);
  if (sep == ':') {
    require(f.size() == 2, item, "a range reads FIRST:LAST (every metre)");
    const double a = parse_number(f[0], item), b = parse_number(f[1], item);
    require(b >= a && b - a <= 1e5, item, "a range FIRST:LAST needs FIRST <= LAST");
    for (double d = a; d <= b + 1e-9; d += 1) dist.push_back(d);
  } else {
    for (const auto& s : f) dist.push_back(parse_number(s, item));
  }
  require(!dist.empty(), item, "at least one receiver");
  for (double& d : dist) d += 0.0;  // -0 + 0 = +0 (IEEE 754 round to nearest): "-0" is the receiver d0m
  std::vector<double> sorted = dist;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  require(twice == sorted.end(), item,
          fmt::format("the distance {:g} m is given twice (one receiver per distance)", twice == sorted.end() ? 0.0 : *twice));
  return dist;
}

std::string receiver_name(double d) { return fmt::format("d{:g}m", d + 0.0); }

void ground_schema(Schema& s, GroundCase& c) {
  s.add_path("forces", c.forces, "contact_forces.csv of the vehicle step (required)", "-");
  s.add_path("mesh", c.mesh, "output directory of mesh_ground --elements hexahedral: run on its hexahedral hemisphere "
             "(curved spectral elements, dashpots and springs on the sphere) instead of the box", "-");
  s.add_path("out", c.out, "output directory (required)", "-");
  s.add_text("receivers_m", "receiver distances from the vehicle's centre line, m (receiver at y = -d: negative d on the "
             "+y side): list \"-8,0,8,16\" or range \"0:24\" (every metre)",
             [&c](const std::string& t, const std::string& item) { (void)parse_distances(t, item), c.receivers = t; },
             [&c] { return c.receivers; }, "receivers.distances_m");
  s.add("receiver_x_m", c.receiver_x, "x of the receiver line (x = 0: the obstacle), m", "receivers.x_m");
  s.add("duration_s", c.duration, "ground run length, s (0: until the rear axle is 3 m past the obstacle + 0.5 s)");
  s.add("t_start_s", c.t_start, "start in the force file's time, s (0: when the front axle is lead_m before the obstacle)");
  s.add("lead_m", c.lead_m, "distance of the front axle before the obstacle at the start, m");
  s.add("fmax_hz", c.fmax, "highest frequency of interest (resolution target), Hz");
  s.add("load", c.load, "total (static + dynamic, as in the paper) | dynamic");
  s.add("ramp_s", c.ramp, "raised-cosine switch-on of the loads, s");
  s.add("viscous_springs", c.springs, "springs of the viscous-spring boundary on the absorbing faces (sustained loads)");
  s.add("damping_model", c.damping,
           "band-limited (beta K on the velocity through a two-stage low-pass at the cut-off, with no first-order phase: the "
           "paper's Kelvin-Voigt damping below it, a 3x larger explicit step) | kelvin-voigt (the paper's beta K at every "
           "frequency)");
  s.add("absorbing_layer_m", c.absorbing_layer,
        "absorbing layer added outside the margins, m | auto (a perfectly matched layer of 2.9 shear wavelengths at "
        "f_max of the slowest soil layer, a sponge of 7.5) | none (the dashpots of the box's faces alone)");
  s.add("absorbing_amplitude", c.absorbing_amplitude,
        "amplitude left after a round trip through the absorbing layer: of the soil's fastest P wave for a perfectly "
        "matched layer, of a shear wave for a sponge (unset: 1e-4 for a perfectly matched layer, 0.1 for a sponge)");
  s.add("absorbing_kind", c.absorbing_kind, "pml (a convolutional perfectly matched layer; with the road's local time "
        "stepping the road's substepped elements inside it are damped, not stretched) | sponge (mass-proportional "
        "damping growing towards the box's faces)");
  s.add("pml_alpha_per_s", c.pml_alpha, "the perfectly matched layer's frequency shift alpha, 1/s (0: 0.4 pi f_max)");
  s.add("pml_kappa", c.pml_kappa, "the perfectly matched layer's real stretch at the box's faces (>= 1)");
  s.add("absorbing_growth", c.absorbing_growth, "element size at the box's faces over the size inside (elements grow through the layer)");
  s.add("method", c.method,
        "direct (the moving-load run) | green (convolution with the Green's functions of the wheel tracks, computed "
        "once per ground and track and cached: the road and soil are invariant along x)");
  s.add_path("green_cache", c.green_cache,
        "folder of the Green's functions' cache (empty: $ROADVIB_GREEN_CACHE, else $XDG_CACHE_HOME/roadvib/green, else "
        "~/.cache/roadvib/green)", "ground.green_cache");
  s.add("green_compute", c.green_compute,
        "missing (compute the tracks the cache lacks) | never (cached tracks only: an error names what is missing) | "
        "always (recompute and replace)");
  s.add("green_x_max_m", c.green_x_max,
        "distance along x from a load to which its Green's functions are recorded, m (0: the run's farthest wheel from "
        "the receiver line, rounded up to 2 m)");
  s.add("green_duration_s", c.green_duration,
        "length of the Green's functions after the impulse, s (0: the slowest surface wave's travel to the farthest "
        "recorded point + 1 s)");
  s.add("checkpoint_every_s", c.checkpoint_every,
        "wall-clock seconds between checkpoints of the ground run (0: none); they go to OUT.checkpoint (or "
        "--checkpoint-dir), are kept when the run is interrupted and removed when it succeeds", "-");
  s.add("resume", c.resume,
        "checkpoint folder of an interrupted run of the same case: the run continues where it stopped (same "
        "receivers.csv as an uninterrupted run)", "-");
  s.add("checkpoint_dir", c.checkpoint_dir, "folder of the checkpoints (empty: OUT.checkpoint beside --out)", "-");
  s.add("damping_cutoff_hz", c.cutoff, "cut-off of the band-limited damping, Hz (0: 8 x f_max)");
  s.add("local_time_stepping", c.lts,
           "substeps for the road's stiff elements (Diaz and Grote 2009); off: the whole model at the asphalt's step");
  s.add("eta_frequency_hz", c.eta_f, "frequency at which beta = eta / (2 pi f) is set (paper eq. 3), Hz", "soil.eta_frequency_hz");
  s.add("road_width_m", c.road_width, "road width, m (representative)", "road.width_m");
  s.add("road_axis_y_m", c.road_axis, "y of the road axis (the truck's axis is y = 0), m (representative)", "road.axis_y_m");
  s.add("patch_length_m", c.patch_l, "tyre contact patch along x, per wheel, m (representative)", "vehicle.patch_length_m");
  s.add("patch_width_m", c.patch_w, "tyre contact patch along y, per wheel, m (representative)", "vehicle.patch_width_m");
  // The whole-run case's vehicle.track_width_m is the vehicle stage's: its contact_forces.csv has per-wheel y.
  s.add("track_width_m", c.track,
        "wheel centre to wheel centre for a per-axle contact_forces.csv (two wheels per axle at -+track/2, half the "
        "force each), m (representative; unset: 2); not with a per-wheel file (its y_wheel{j}_m give each wheel's y)",
        "-");
  s.add("x_shift_m", c.x_shift, "box x = force-file x + x_shift_m (the box's x = 0 is the obstacle)");
  s.add("order", c.order, "spectral-element order");
  s.add("points_per_wavelength", c.ppw, "GLL intervals per shear wavelength at f_max");
  s.add("size_m", c.size, "element edge in x and y, m (0: from the resolution target)");
  s.add("dt_s", c.dt, "time step, s (0: 0.9 of the stable step)");
  s.add("margin_m", c.margin, "box margin around the load path in x, m (unset: 0 inside a perfectly matched layer, else 8)");
  s.add("y_margin_m", c.y_margin,
        "box margin beyond the last receiver and the road edge, m (unset: 0 inside a perfectly matched layer, else 6)");
  s.add("depth_m", c.depth, "box depth, m");
  s.add("output_dt_s", c.output_dt, "sampling of receivers.csv, s: block means of the steps in each interval (a "
                                       "boxcar anti-alias filter); 0: every step");
  s.add("snapshot_every", c.snapshot_every, "surface VTU every N steps (-1: every 0.02 s; 0: none)", "output.snapshot_every");
  s.add_text("soil", "soil layers \"h,cs,cp,rho,eta;...;inf,cs,cp,rho,eta\" [m, m/s, m/s, kg/m^3, -] (representative)",
             [&c](const std::string& t, const std::string& item) { c.soil = parse_soil_layers(t, item); },
             [&c] { return soil_layers_text(c.soil); }, "soil.layers");
  s.add_text("road", "road layers top first \"h,E,nu,rho;...\" [m, Pa, -, kg/m^3] (representative); \"\" for no road",
             [&c](const std::string& t, const std::string& item) { c.road = parse_road_layers(t, item); },
             [&c] { return road_layers_text(c.road); }, "road.layers");
}

namespace {

void run_direct_route(const GroundCase& c, const GroundSetup& s, const std::filesystem::path& checkpoints);

}  // namespace

void run_ground_stage(const GroundCase& c) {
  const std::filesystem::path checkpoints = checkpoint_folder(c);
  const GroundSetup s = prepare_ground(c);
  try {
    if (!c.mesh.empty())
      run_hemisphere_route(c, s);
    else if (c.method == "green")
      run_green_route(c, s, checkpoints);
    else
      run_direct_route(c, s, checkpoints);
  } catch (const Interrupted&) {
    std::error_code ec;
    if (!checkpoints.empty() && std::filesystem::exists(checkpoints, ec))
      std::fprintf(stderr, "ground_response: the checkpoint is kept in %s: resume with the same options and --resume %s\n",
                   checkpoints.c_str(), checkpoints.c_str());
    throw;
  }
}

namespace {

void run_direct_route(const GroundCase& c, const GroundSetup& s, const std::filesystem::path& checkpoints) {
  const auto& forces = s.forces;
  const auto& ms = s.model;
  const double t0 = s.t0_s, dur = s.duration_s;
  // Over MPI (mpirun -np N): this rank's slab of the box; rank 0 writes the outputs (process_ranks.hpp).
  const int ranks = ground_ranks();
  const bool writer = ground_rank() == 0;
  auto model = sem::build_ground_model(ms, ground_halo_factory());
  if (s.load_part == sem::LoadPart::total && c.springs)
    model.box.set_boundary_springs({0.5 * (s.x_lo_m + s.x_hi_m), 0.0, 0.0});
  sem::MovingLoadOptions lo;
  lo.patch_length_m = c.patch_l, lo.patch_width_m = c.patch_w, lo.y_path_m = 0;
  lo.x_shift_m = c.x_shift, lo.load = s.load_part;
  if (!ms.road.empty()) lo.y_road_min_m = model.road_y_min_m, lo.y_road_max_m = model.road_y_max_m;
  const sem::MovingTyreLoads loads(model.box, forces, lo);
  sem::GroundRunCase gc;
  gc.t_begin_s = t0, gc.duration_s = dur, gc.ramp_s = c.ramp, gc.dt_s = c.dt;
  for (double d : s.distances_m) gc.receivers.push_back({receiver_name(d), {c.receiver_x, -d, model.surface_z_m(-d)}});
  loads.validate(t0, t0 + dur);  // before the output directory exists
  for (const auto& [name, p] : gc.receivers) (void)sem::locate_receiver(model.box, name, p);
  std::optional<OutputDir> dir_store;
  if (writer) dir_store.emplace(c.out);
  OutputDir* dir = writer ? &*dir_store : nullptr;
  if (dir) dir->keep(c.forces, "--forces");
  print_representative_data_notice();
  std::printf("loads: %s force of %s from %s, t = %.3f..%.3f s, load path x = %.2f..%.2f m; box x %.1f..%.1f, "
              "y %.1f..%.1f, depth %.1f m, absorbing layer %.1f m\n",
              sem::to_string(s.load_part), s.wheels.c_str(), c.forces.c_str(), t0, t0 + dur, s.x_lo_m, s.x_hi_m,
              ms.x_min_m, ms.x_max_m, ms.y_min_m, ms.y_max_m, ms.depth_m, ms.absorbing_layer_m);
  // Resolution check before stepping.
  gc.local_time_stepping = c.lts;
  gc.damping_cutoff_hz = s.damping_cutoff_hz;
  gc.steps = sem::plan_ground_steps(model, c.dt, c.lts, s.damping_cutoff_hz);
  const double dt = gc.steps.dt_s;
  gc.dt_s = dt;
  const auto report =
      report_model(c, s, model, gc.steps, static_cast<std::size_t>(std::ceil(dur / dt)) + 1, gc.receivers.size());
  gc.snapshot_every = c.snapshot_every >= 0 ? c.snapshot_every : std::max(1, int(std::lround(0.02 / dt)));
  if (ranks > 1)
    std::printf("processes: %d MPI ranks, one slab of the box along x each%s\n", ranks,
                gc.snapshot_every > 0 ? " (surface snapshots: one .vtu piece per rank, a .pvtu per snapshot)" : "");
  gc.progress = writer;
  gc.checkpoint = direct_checkpoint(c, checkpoints);
  std::fflush(stdout);
  auto res = sem::run_ground(model, loads, gc, std::cout, dir);
  // receivers.csv in the force file's time, decimated to output_dt by block means (centred in each block).
  const auto k = c.output_dt > 0 ? std::max<std::size_t>(1, std::size_t(std::lround(c.output_dt / res.dt_s))) : 1;
  const Table table = decimated_receivers(res.recorder, res.dt_s, c.output_dt, t0);
  // Over MPI, rank 0 writes; every rank keeps its checkpoint until rank 0's outputs are committed (a rank 0
  // that fails writing stops all ranks before the barrier, and the run can be resumed).
  const sem::Halo* halo = model.box.halo();
  if (!dir) {
    halo->barrier();  // rank 0's commit
    return finish_checkpoint(gc.checkpoint);
  }
  write_csv(dir->file("receivers.csv"), table);
  nlohmann::json j;
  j["method"] = "direct";
  j["dt_s"] = res.dt_s, j["stable_dt_s"] = res.stable_dt_s;
  j["road_substeps"] = res.substeps;
  j["elements"] = res.n_elements - res.n_void, j["nodes"] = res.n_nodes, j["dofs"] = res.n_dofs, j["steps"] = res.n_steps;
  j["setup_s"] = res.setup_s, j["stepping_s"] = res.stepping_s, j["peak_memory_mb"] = res.peak_rss_mb;
  j["output_dt_s"] = double(k) * res.dt_s;
  j["processes"] = ranks;  // MPI ranks (peak_memory_mb: rank 0's)
  if (ranks > 1) j["halo_exchanges"] = res.halo_updates, j["halo_s"] = res.halo_s;
  if (gc.checkpoint.enabled())
    j["checkpoint"] = {{"file", gc.checkpoint.file.string()}, {"every_s", c.checkpoint_every},
                       {"resumed_at_step", res.resumed_step}, {"written", res.checkpoints}};
  write_run_files(*dir, c, s, report, j);
  dir->commit();
  if (halo) halo->barrier();  // the other ranks wait here for the commit
  finish_checkpoint(gc.checkpoint);
  std::printf("wrote %s (and %sresolution.txt, case.toml, run.json)\n", dir->final_path("receivers.csv").c_str(),
              gc.snapshot_every > 0 ? "surface.pvd, " : "");
}

}  // namespace

}  // namespace roadvib::stages
