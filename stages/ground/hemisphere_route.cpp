// The ground stage on the hexahedral hemisphere: the mesh read and checked against the case, the model, the
// loads mapped from the core's top grid to the mesh's nodes, the stepping and the run's files.
#include "hemisphere_route.hpp"

#include "roadvib/common/error.hpp"

#ifdef ROADVIB_HAS_CURVED_SEM

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "roadvib/common/interrupt.hpp"
#include "roadvib/common/point_index.hpp"
#include "roadvib/common/progress.hpp"
#include "roadvib/curved_sem/curved_stepper.hpp"
#include "roadvib/ground/layer_text.hpp"
#include "roadvib/mesh/hex_hemisphere.hpp"

namespace roadvib::stages {

namespace {

std::string receiver_label(double d) { return fmt::format("d{:g}m", d + 0.0); }

/// InputError("--mesh") unless the mesh's layers and road are the case's.
void check_mesh_against_case(const mesh::HexHemisphere& m, const GroundCase& c, const GroundSetup& s, const std::string& file) {
  require(!m.spec.quarter, "--mesh", file + " is a quarter model (symmetry planes), the wheels need the whole hemisphere");
  const double tol = 1e-6 * m.spec.radius_m;
  for (double z : ground::interface_z(s.model.soil)) {
    bool found = false;
    for (double e : m.core_z_m) found = found || std::abs(e - z) < tol;
    require(found, "--mesh",
            fmt::format("{}: the soil interface at z = {:g} m of --soil is not an element face of the mesh (its core's "
                        "faces lie at z = {}); mesh with the case's layer depths (mesh_ground --layer-depths-m)",
                        file, z, fmt::join(m.core_z_m, ", ")));
  }
  const bool road = !s.model.road.empty();
  require(road == m.has_road(), "--mesh",
          fmt::format("{} {}, the case {} (--road)", file, m.has_road() ? "has a road" : "has no road", road ? "has one" : "none"));
  if (!road) return;
  double thick = 0;
  for (const auto& l : s.model.road) thick += l.thickness_m;
  require(std::abs(thick - m.road_top_z_m()) < 1e-9 && std::abs(c.road_width - m.spec.road_width_m) < 1e-9 &&
              std::abs(c.road_axis - m.spec.road_axis_y_m) < 1e-9,
          "--mesh",
          fmt::format("{}: its road ({:g} m thick, {:g} m wide, axis at y = {:g} m) is not the case's ({:g} m, {:g} m, {:g} m)",
                      file, m.road_top_z_m(), m.spec.road_width_m, m.spec.road_axis_y_m, thick, c.road_width, c.road_axis));
}

}  // namespace

void run_hemisphere_route(const GroundCase& c, const GroundSetup& s) {
  const std::filesystem::path file = std::filesystem::path(c.mesh) / "hex_mesh.json";
  mesh::HexHemisphere m;
  try {
    m = mesh::read_hex_json(file);
  } catch (const std::invalid_argument& e) {
    throw InputError("--mesh", e.what());
  }
  check_mesh_against_case(m, c, s, file.string());
  const auto& soil = s.model.soil;
  const auto& road = s.model.road;
  std::vector<fem::Material> regions;
  for (const auto& l : soil) regions.push_back(l.material);
  for (const auto& l : road) regions.push_back(l.material);
  const double top = m.road_top_z_m();
  // The region of a point: the soil layer at z <= 0, the road layer at its depth below the road's top above.
  const auto region_at = [&](const std::array<double, 3>& x) -> std::uint16_t {
    if (x[2] <= 0 || road.empty()) return static_cast<std::uint16_t>(ground::layer_at(soil, x[2]));
    double depth = top - x[2], acc = 0;
    for (std::size_t i = 0; i < road.size(); ++i) {
      acc += road[i].thickness_m;
      if (depth < acc || i + 1 == road.size()) return static_cast<std::uint16_t>(soil.size() + i);
    }
    return static_cast<std::uint16_t>(soil.size() + road.size() - 1);
  };
  const Stopwatch setup;
  curved_sem::CurvedElastic model(m, c.order, regions, region_at);
  if (s.load_part == sem::LoadPart::total && c.springs) model.set_boundary_springs();
  // An absorbing layer inside the sphere, a thickness in m: a sponge (the box's mass-proportional damping; the
  // perfectly matched layer is the box's only). "auto" and "none": the dashpots alone. A sponge that fits between
  // the receivers and the sphere is thin for its damping and reflects: on the road-less case at 25 Hz a 12 m sponge
  // of round trip 0.1 took the worst L2 error against the layered reference from 30 % to 64 %.
  double r_far = 0;
  for (double d : s.distances_m) r_far = std::max(r_far, std::hypot(d, c.receiver_x));
  const double layer_m = ground::absorbing_layer_thickness(c.absorbing_layer, "--absorbing-layer-m", 0.0);
  require(layer_m < m.spec.radius_m - r_far + 1e-9, "--absorbing-layer-m",
          fmt::format("{:g} m reaches the farthest receiver ({:g} m from the centre, the sphere at {:g} m)", layer_m, r_far,
                      m.spec.radius_m));
  sem::AbsorbingLayer sponge;
  sponge.thickness_m = layer_m, sponge.round_trip_amplitude = c.absorbing_amplitude.value_or(kSpongeAmplitude);
  if (layer_m > 0) model.add_absorbing_layer(sponge);
  // The loads: the box's tyre patches and their consistent nodal forces on a one-element box over the core's
  // top grid (the same GLL points in x and y), each top node then mapped to the mesh's node at the top.
  sem::BoxGrid g;
  g.order = c.order, g.x_m = m.core_x_m, g.y_m = m.core_y_m, g.z_m = {-1.0, 0.0};
  const sem::ElasticBox thin(g, {soil.front().material}, std::vector<std::uint16_t>(g.n_elements(), 0));
  sem::MovingLoadOptions lo;
  lo.patch_length_m = c.patch_l, lo.patch_width_m = c.patch_w, lo.y_path_m = 0, lo.x_shift_m = c.x_shift, lo.load = s.load_part;
  if (!road.empty()) lo.y_road_min_m = m.road_y_min_m(), lo.y_road_max_m = m.road_y_max_m();
  const sem::MovingTyreLoads loads(thin, s.forces, lo);
  loads.validate(s.t0_s, s.t0_s + s.duration_s);  // before the output directory exists
  PointIndex nodes(1e-9 * m.spec.radius_m);
  for (const auto& p : model.mesh().nodes) nodes.insert(p);
  const auto xs = sem::node_coordinates(g.x_m, thin.gll()), ys = sem::node_coordinates(g.y_m, thin.gll());
  const double tol = 1e-9 * m.spec.radius_m;
  const auto on_road = [&](double x, double y) {
    return !road.empty() && std::abs(x) <= 0.5 * m.spec.road_length_m + tol && y >= m.road_y_min_m() - tol &&
           y <= m.road_y_max_m() + tol;
  };
  std::vector<std::uint32_t> top_node(g.nxn() * g.nyn());
  for (std::size_t iy = 0; iy < g.nyn(); ++iy)
    for (std::size_t ix = 0; ix < g.nxn(); ++ix) {
      const auto id = nodes.find({xs[ix], ys[iy], on_road(xs[ix], ys[iy]) ? top : 0.0});
      if (id == PointIndex::kNone) throw std::logic_error("hemisphere route: a top node of the core is not in the mesh");
      top_node[ix + g.nxn() * iy] = id;
    }
  const auto thin_top = g.nzn() - 1;
  std::vector<std::pair<std::string, std::array<double, 3>>> receivers;
  for (double d : s.distances_m)
    receivers.push_back({receiver_label(d), {c.receiver_x, -d, on_road(c.receiver_x, -d) ? top : 0.0}});
  std::vector<ground::Receiver> located;
  for (const auto& [name, p] : receivers) located.push_back(curved_sem::locate_receiver(m, model, name, p));
  // Steps: the band-limited damping's low-pass tau = 1 / (2 pi f_c), or Kelvin-Voigt.
  const double tau = s.damping_cutoff_hz > 0 ? 1 / (2 * std::numbers::pi * s.damping_cutoff_hz) : 0.0;
  const double lambda = curved_sem::max_eigenvalue(model);
  // With a road, its stiff elements take substeps (local time stepping) unless --lts is off.
  std::vector<std::uint8_t> fine(model.n_elements(), 0);
  for (std::size_t e = 0; e < fine.size(); ++e) fine[e] = m.block[e] == 6;
  const bool lts = c.lts && m.has_road();
  const auto plan = lts ? curved_sem::plan_local_time_stepping(model, fine, 0.9, c.dt, lambda, tau) : sem::LtsPlan{};
  const double dt = lts ? plan.dt_s : c.dt > 0 ? c.dt : 0.9 * curved_sem::stable_step_s(model, 1.05 * lambda, tau);
  curved_sem::CurvedStepper stepper = lts ? curved_sem::CurvedStepper(model, dt, tau, fine, plan.substeps)
                                          : curved_sem::CurvedStepper(model, dt, lambda, tau);
  const auto n_steps = static_cast<std::size_t>(std::ceil(s.duration_s / dt - 1e-9)) + 1;
  // The estimate: the model and state now, the stepping from three timed stiffness products.
  ModelReport report;
  {
    std::vector<double> z(model.n_dofs(), 0.0), f(model.n_dofs(), 0.0);
    const Stopwatch kernel;
    for (int k = 0; k < 3; ++k) model.subtract_internal_force(z.data(), nullptr, f.data());
    const double per_step = kernel.seconds() / 3;
    report.estimate.add_memory("model and state", rss_mb() - s.rss_start_mb);
    report.estimate.add_memory("records", double(n_steps) * double(receivers.size()) * 9 * 8 / 1e6);
    report.estimate.add_time("setup so far", s.clock.seconds());
    report.estimate.add_time("stepping", per_step * double(n_steps));
    report.estimate.basis = fmt::format("{:.3g} ms per step, the stiffness product timed on this model", 1e3 * per_step);
  }
  const double lambda_s = ground::slowest_shear_speed(soil) / c.fmax;
  report.resolution.push_back(fmt::format(
      "resolution at f_max {:g} Hz (hexahedral hemisphere, order {}): lambda_S {:.3g} m in the slowest soil layer; "
      "element edges {:.3g} to {:.3g} m, {:.1f} GLL intervals per shear wavelength at the largest (at the sphere), "
      "{:.1f} in the core (target 5)",
      c.fmax, c.order, lambda_s, model.min_edge_m(), model.max_edge_m(), c.order * lambda_s / model.max_edge_m(),
      c.order * lambda_s / m.spec.size_m));
  for (const auto& l : report.resolution) std::printf("%s\n", l.c_str());
  OutputDir dir(c.out);
  dir.keep(c.forces, "--forces");
  print_representative_data_notice();
  std::printf("loads: %s force of %s from %s, t = %.3f..%.3f s, load path x = %.2f..%.2f m; hexahedral hemisphere %s: "
              "R = %g m, core %g x %g x %g m\n",
              sem::to_string(s.load_part), s.wheels.c_str(), c.forces.c_str(), s.t0_s, s.t0_s + s.duration_s, s.x_lo_m,
              s.x_hi_m, file.c_str(), m.spec.radius_m, 2 * m.spec.core_x_m, 2 * m.spec.core_m, m.spec.core_m);
  std::printf("model: order %d, %zu curved elements, %zu nodes, %zu DOF; dt = %.4g s (stable %.4g s), %zu steps, "
              "%d road substeps; dashpots%s on the sphere, %s\n",
              c.order, model.n_elements(), model.mesh().nodes.size(), model.n_dofs(), dt, stepper.stable_dt(), n_steps,
              stepper.substeps(), model.spring_blocks().empty() ? "" : " and springs",
              layer_m > 0 ? fmt::format("a sponge of {:.3g} m inside it (round trip {:g})", layer_m, sponge.round_trip_amplitude).c_str()
                          : "no absorbing layer");
  std::printf("%s\n", format_estimate(report.estimate).c_str());
  std::fflush(stdout);
  ground::ReceiverRecorder recorder(std::move(located));
  Progress progress("ground_response: stepping", true);
  std::vector<std::pair<std::size_t, double>> thin_f, f;
  const double setup_s = setup.seconds();
  const Stopwatch stepping;
  for (std::size_t k = 0; k < n_steps; ++k) {
    throw_if_interrupted();
    const double t = stepper.t();
    thin_f.clear(), f.clear();
    loads.nodal_forces(s.t0_s + t, thin_f);
    const double w = c.ramp > 0 && t < c.ramp ? 0.5 * (1 - std::cos(std::numbers::pi * t / c.ramp)) : 1.0;  // switch-on
    for (const auto& [dof, F] : thin_f) {
      const std::size_t node = dof / 3, ix = node % g.nxn(), iy = (node / g.nxn()) % g.nyn();
      if ((node / (g.nxn() * g.nyn())) != thin_top) throw std::logic_error("hemisphere route: a load below the top");
      f.emplace_back(3 * std::size_t(top_node[ix + g.nxn() * iy]) + dof % 3, w * F);
    }
    stepper.step(f);
    curved_sem::record_step(recorder, stepper);
    progress.update(double(k + 1) / double(n_steps));
  }
  progress.finish();
  const double stepping_s = stepping.seconds();
  // receivers.csv in the force file's time, decimated to output_dt by block means, as the box's run writes it.
  const auto blk = c.output_dt > 0 ? std::max<std::size_t>(1, std::size_t(std::lround(c.output_dt / dt))) : 1;
  write_csv(dir.file("receivers.csv"), decimated_receivers(recorder, dt, c.output_dt, s.t0_s));
  nlohmann::json j;
  j["method"] = "direct", j["route"] = "hemisphere", j["mesh"] = file.string();
  j["dt_s"] = dt, j["stable_dt_s"] = stepper.stable_dt(), j["road_substeps"] = stepper.substeps();
  j["elements"] = model.n_elements(), j["nodes"] = model.mesh().nodes.size(), j["dofs"] = model.n_dofs(), j["steps"] = n_steps;
  j["radius_m"] = m.spec.radius_m, j["absorbing_layer_m"] = layer_m;
  j["setup_s"] = setup_s, j["stepping_s"] = stepping_s, j["peak_memory_mb"] = peak_rss_mb();
  j["output_dt_s"] = double(blk) * dt, j["processes"] = 1;
  write_run_files(dir, c, s, report, j);
  dir.commit();
  std::printf("stepping %.1f s (%.3g ms per step); wrote %s (and resolution.txt, case.toml, run.json)\n", stepping_s,
              1e3 * stepping_s / double(n_steps), dir.final_path("receivers.csv").c_str());
}

}  // namespace roadvib::stages

#else

namespace roadvib::stages {

void run_hemisphere_route(const GroundCase&, const GroundSetup&) {
  throw InputError("--mesh", "this build has no mesher (ROADVIB_BUILD_MESHER=OFF): the hexahedral hemisphere route is "
                             "not available; leave --mesh out for the spectral-element box");
}

}  // namespace roadvib::stages

#endif
