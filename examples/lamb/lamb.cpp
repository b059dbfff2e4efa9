// lamb: the ground step's point-load mode, verified on Lamb's problem.
//
// Sample run (the full-size benchmark case):
//   ./build/default/examples/lamb --out results/lamb
// A homogeneous (--cs-m-s --cp-m-s --rho-kg-m3) or layered (--layers) half-space, a downward Ricker force
// at the surface centre, receivers r4m, r8m, ... on the surface along +y. Two methods:
//   --mesh box (default): spectral elements of order 4 on a box with absorbing faces, explicit leapfrog,
//       one quarter modelled by symmetry (runtime/sem): the accurate, fast route;
//   --mesh hemisphere: the mesher's hemisphere of tet10 (or tet4) with the absorbing ring, implicit Newmark
//       (the paper's kind of model; runtime/hemisphere), or with --elements hexahedral the mesher's hexahedral
//       hemisphere of curved spectral elements with dashpots on the sphere, explicit (runtime/curved_sem).
// Writes DIR/receivers.csv (receivers.csv layout), DIR/case.toml (the resolved options), DIR/run.json (sizes,
// time and peak memory beside the estimate made before the run), and for a homogeneous
// undamped run of a point force DIR/lamb_error.csv and DIR/lamb_reference.csv (closed form of Kausel 2013),
// otherwise (layers, damping or --source-radius-m) DIR/layered_error.csv and DIR/layered_reference.csv (layered-soil reference: exact layer
// stiffness matrices, wavenumber integration; tests/reference/layered.hpp).
// Every option can come from a TOML case file (--case FILE): keys are the option names in snake_case.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "lamb_error.hpp"
#include "roadvib/common/csv.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/estimate.hpp"
#include "roadvib/common/program.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/ground/layer_text.hpp"
#include "roadvib/ground/receivers.hpp"
#include "roadvib/curved_sem/point_load.hpp"
#include "roadvib/hemisphere/point_load.hpp"
#include "roadvib/sem/point_load_box.hpp"
#include "roadvib/sem/surface_wave_reflection.hpp"

namespace {

using namespace roadvib;

struct Options {
  double cs = 150, cp = 300, rho = 1900;
  std::string layers, betas, receivers = "4,8,12,16,20,24", out, mesh = "box", symmetry = "quarter";
  std::string absorbing_layer = "auto", absorbing_kind = "sponge";
  double pml_alpha = 0, pml_kappa = sem::kPmlKappaMax;
  double depth = 0, absorbing_amplitude = 0.1, absorbing_growth = sem::kAutoLayerGrowth, source_radius = 0;
  double f0 = 15, t0 = 0, force = 1000, duration = 0, fmax = 0, dt = 0, size = 0, extent = 0, radius = 0, ppw = 6;
  double core = 0, radial_size = 0;
  int order = 0, snapshot_every = 0;
  bool reflection_check = false;
  std::string snapshot_part = "surface", scheme = "implicit", explicit_mass = "auto", elements = "tetrahedral";
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  Schema opts("lamb", "lamb");
  opts.add_path("out", o.out, "output directory (required)");
  opts.add("cs_m_s", o.cs, "shear wave speed of the homogeneous half-space, m/s");
  opts.add("cp_m_s", o.cp, "compression wave speed, m/s");
  opts.add("rho_kg_m3", o.rho, "density, kg/m^3");
  opts.add("layers", o.layers, "\"h1,cs1,cp1,rho1;...;inf,cs,cp,rho\": layers from the surface down [m, m/s, m/s, kg/m^3]");
  opts.add("beta_s", o.betas, "\"b1,b2,...\": stiffness-proportional damping C = beta K per layer, s (0)");
  opts.add("ricker_f0_hz", o.f0, "Ricker centre frequency, Hz");
  opts.add("t0_s", o.t0, "Ricker delay, s (0: 1.5 / f0)");
  opts.add("force_n", o.force, "force amplitude F0, N");
  opts.add("receivers_m", o.receivers, "receiver distances along +y, m");
  opts.add("duration_s", o.duration, "simulated time, s (0: t0 + r_max / (0.9 Cs) + 2 / f0)");
  opts.add("fmax_hz", o.fmax, "highest frequency of interest, the resolution target, Hz (0: 2.5 f0)");
  opts.add("dt_s", o.dt, "time step, s (0: box 0.9 of the stable step; hemisphere 1 / (25 f_max))");
  opts.add("mesh", o.mesh, "box (spectral elements, explicit) | hemisphere (mesher's tets with the ring, implicit)");
  opts.add("order", o.order, "box: spectral-element order 1..8 (4); hemisphere: 1 tet4, 2 tet10 (2)");
  opts.add("size_m", o.size, "element edge, m (0: box order lambda_S(f_max) / points_per_wavelength; hemisphere "
                             "lambda_S / 5 for tet10, / 10 for tet4)");
  opts.add("points_per_wavelength", o.ppw, "box: GLL intervals per shear wavelength at f_max for the default size");
  opts.add("extent_m", o.extent, "box: half-width, m (0: r_max + the absorbing layer)");
  opts.add("depth_m", o.depth, "box: depth, m (0: the half-width)");
  opts.add("absorbing_layer_m", o.absorbing_layer, "box: thickness of the absorbing layer inside the box's faces "
                  "(mass-proportional damping growing towards them), m | auto (7.5 shear wavelengths at f_max of the slowest layer) | none");
  opts.add("absorbing_amplitude", o.absorbing_amplitude, "box: amplitude left after a shear wave's round trip through the absorbing layer");
  opts.add("absorbing_growth", o.absorbing_growth, "box: element size at the box faces over the size inside (the elements grow through the absorbing layer)");
  opts.add("absorbing_kind", o.absorbing_kind, "box: sponge (mass-proportional damping) | pml (a convolutional perfectly "
                  "matched layer; the amplitude is then that of the fastest P wave's round trip: give 1e-3 or less, the sponge's 0.1 "
                  "is weak for it)");
  opts.add("pml_alpha_per_s", o.pml_alpha, "box: the perfectly matched layer's frequency shift alpha, 1/s (0: pi f0)");
  opts.add("pml_kappa", o.pml_kappa, "box: the perfectly matched layer's real stretch at the box's faces (>= 1)");
  opts.add("reflection_check", o.reflection_check, "box: measure the border's reflection of a surface wave first (a plane-strain slab of the same soil, grid and layer; some seconds)");
  opts.add("source_radius_m", o.source_radius, "box: the force spread as a Gaussian pressure F exp(-r^2/a^2) / (pi a^2) of "
                  "this radius a, m (0: a point force); the reference takes the same load");
  opts.add("symmetry", o.symmetry, "box: quarter (symmetry planes x = 0, y = 0) | none");
  opts.add("radius_m", o.radius, "hemisphere: radius, shell included, m (0: 30 m for tetrahedra, 1.5 times the farthest receiver for hexahedra)");
  opts.add("elements", o.elements, "hemisphere: tetrahedral (the mesher's tetrahedra, shell and ring) | hexahedral (curved "
                  "spectral elements of --order (4) on the hexahedral hemisphere, dashpots on the sphere, explicit)");
  opts.add("core_m", o.core, "hemisphere, hexahedral: half-width of the rectilinear core, m (0: radius / 2.5)");
  opts.add("radial_size_m", o.radial_size, "hemisphere, hexahedral: element length along the rays to the sphere, m (0: --size-m)");
  opts.add("scheme", o.scheme, "hemisphere: implicit (Newmark, consistent mass) | explicit (central difference, lumped mass)");
  opts.add("explicit_mass", o.explicit_mass, "hemisphere, explicit: auto (consistent for tet10, lumped for tet4) | lumped | consistent | nodal (order 2: the mass-lumped P2+ elements tet15 and wedge21)");
  opts.add("snapshot_every", o.snapshot_every, "box: VTU snapshot every N steps into DIR/snapshots + DIR/<part>.pvd (0: none)");
  opts.add("snapshot_part", o.snapshot_part, "box: surface | volume");
  const char* description =
      "lamb: vertical Ricker point force on a homogeneous or layered half-space; writes DIR/receivers.csv and\n"
      "prints the error against the closed form of Lamb's problem (homogeneous undamped runs) or against the\n"
      "layered-soil reference (layers or damping).";
  return stage_main("lamb", description, argc, argv, opts, {}, [&] {
    const Stopwatch clock;
    require(!o.out.empty(), "--out", "an output directory is required");
    require(o.mesh == "box" || o.mesh == "hemisphere", "--mesh", "must be box or hemisphere, got '" + o.mesh + "'");
    require(o.symmetry == "quarter" || o.symmetry == "none", "--symmetry", "must be quarter or none");
    std::vector<ground::Layer> layers;
    const bool homogeneous = o.layers.empty();
    if (homogeneous) {
      const double beta = o.betas.empty() ? 0.0 : ground::number(o.betas, "--beta-s");
      require(beta >= 0, "--beta-s", fmt::format("damping beta must be >= 0, got {:g} s", beta));
      layers = {{std::numeric_limits<double>::infinity(),
                 fem::Material::from_speeds("halfspace", o.cs, o.cp, o.rho, beta, "--cs-m-s/--cp-m-s/--rho-kg-m3")}};
    }
    else
      layers = ground::parse_speed_layers(o.layers, o.betas, "--layers", "--beta-s");
    std::vector<double> distances;
    for (const auto& s : ground::split(o.receivers, ',')) distances.push_back(ground::number(s, "--receivers-m"));
    // The point force acts at 0 m, where the closed form is singular: every receiver is compared, so none there.
    for (double d : distances)
      if (!(d > 0)) throw InputError("--receivers-m", fmt::format("receivers must be at > 0 m from the force, got {:g} m", d));

    // Validate everything before the output directory is created.
    sem::PointLoadBoxCase bc;
    hemisphere::PointLoadCase hc;
    curved_sem::HexPointLoadCase xc;
    if (o.mesh == "box") {
      bc.layers = layers;
      bc.f0_hz = o.f0, bc.t0_s = o.t0, bc.force_N = o.force, bc.receiver_distances_m = distances;
      bc.duration_s = o.duration, bc.fmax_hz = o.fmax, bc.dt_s = o.dt, bc.order = o.order == 0 ? 4 : o.order;
      bc.size_m = o.size, bc.points_per_wavelength = o.ppw, bc.extent_m = o.extent, bc.quarter = o.symmetry == "quarter";
      bc.depth_m = o.depth;
      bc.absorbing_layer_m = ground::absorbing_layer_thickness(o.absorbing_layer, "--absorbing-layer-m", -1.0);  // -1: automatic
      bc.absorbing_amplitude = o.absorbing_amplitude;
      bc.absorbing_growth = o.absorbing_growth;
      bc.absorbing_kind = o.absorbing_kind, bc.pml_alpha_per_s = o.pml_alpha, bc.pml_kappa_max = o.pml_kappa;
      bc.source_radius_m = o.source_radius;
      bc.snapshot_every = o.snapshot_every, bc.snapshot_part = o.snapshot_part;
      bc = sem::resolved(bc);
      o.order = bc.order;
    } else if (o.elements == "hexahedral") {
      require(o.source_radius == 0, "--source-radius-m", "the hemisphere takes a point force only (give 0)");
      require(o.symmetry == "quarter" || o.symmetry == "none", "--symmetry", "must be quarter or none");
      xc.layers = layers;
      xc.f0_hz = o.f0, xc.t0_s = o.t0, xc.force_N = o.force, xc.receiver_distances_m = distances;
      xc.duration_s = o.duration, xc.fmax_hz = o.fmax, xc.dt_s = o.dt, xc.order = o.order == 0 ? 4 : o.order;
      xc.size_m = o.size, xc.points_per_wavelength = o.ppw, xc.radius_m = o.radius, xc.core_m = o.core;
      xc.radial_size_m = o.radial_size, xc.quarter = o.symmetry == "quarter";
      xc = curved_sem::resolved(xc);
      o.order = xc.order, o.radius = xc.radius_m;
      require_memory(curved_sem::estimate_hex_point_load(xc), "--size-m", "a larger --size-m, a smaller --radius-m or a lower --fmax-hz");
    } else {
      require(o.elements == "tetrahedral", "--elements", "must be tetrahedral or hexahedral, got '" + o.elements + "'");
      require(o.source_radius == 0, "--source-radius-m", "the hemisphere takes a point force only (give 0)");
      for (const auto& l : layers) hc.layers.push_back({l.thickness_m, l.material});
      hc.f0_hz = o.f0, hc.t0_s = o.t0, hc.force_N = o.force, hc.receiver_distances_m = distances;
      hc.duration_s = o.duration, hc.fmax_hz = o.fmax, hc.dt_s = o.dt, hc.radius_m = o.radius == 0 ? 30.0 : o.radius, hc.size_m = o.size;
      hc.order = o.order == 0 ? 2 : o.order;
      require(o.scheme == "implicit" || o.scheme == "explicit", "--scheme", "must be implicit or explicit");
      hc.scheme = o.scheme;
      hc.explicit_mass = o.explicit_mass;
      hc = hemisphere::resolved(hc);
      o.order = hc.order, o.radius = hc.radius_m;
      // Before anything is meshed: a run that would not fit is refused with the figures (the run prints the
      // estimate).
      hemisphere::require_point_load_fits(hc, hemisphere::estimate_point_load(hc));
    }
    OutputDir dir(o.out);
    std::fprintf(stderr, "lamb: verification case (Lamb's problem), not a site prediction\n");

    Table table;
    std::vector<double> t;
    std::vector<std::vector<double>> vz, vr;
    std::vector<std::string> names;
    double f0 = o.f0, t0 = 0, F0 = o.force;
    // Both routes record with the ground layer's recorder: vz and vr (= vy on the +y receiver line).
    auto take = [&](const ground::ReceiverRecorder& rec, double input_t0) {
      table = rec.table();
      t = rec.t_s();
      for (std::size_t r = 0; r < rec.receivers().size(); ++r) {
        vz.push_back(rec.series(r, 5)), vr.push_back(rec.series(r, 4));
        names.push_back(rec.receivers()[r].name);
      }
      t0 = input_t0;
    };
    nlohmann::json run;  // run.json: the sizes, the measured time and memory beside the estimate
    if (o.mesh == "box") {
      if (o.reflection_check) {
        // The border's reflection of a surface wave, measured on a plane-strain slab of this soil, grid and
        // layer (sem/surface_wave_reflection.hpp), before the run.
        sem::SurfaceWaveReflectionCase rc;
        rc.layers = bc.layers, rc.order = bc.order, rc.size_m = bc.size_m, rc.f0_hz = bc.f0_hz, rc.growth = bc.absorbing_growth;
        const auto r = sem::measure_surface_wave_reflection(rc, {sem::absorbing_layer(bc)})[0];
        std::printf("reflection check: a surface wave (Ricker %g Hz line load, receiver %.1f m, border %.1f m) gets back "
                    "%.3f %% of its energy from the border (%s; target below 1 %%)\n",
                    bc.f0_hz, r.receiver_x_m, r.border_x_m, 100 * r.returned_energy_fraction,
                    bc.absorbing_layer_m > 0 ? fmt::format("{:g} m {} and dashpots", bc.absorbing_layer_m,
                                                                   bc.absorbing_kind == "pml" ? "perfectly matched layer" : "absorbing layer").c_str()
                                             : "dashpots alone");
        std::fflush(stdout);
      }
      const auto res = sem::run_point_load_box(bc, std::cout, &dir);
      take(res.recorder, res.input.t0_s);
      run = {{"mesh", "box"}, {"elements", res.n_elements}, {"nodes", res.n_nodes}, {"dofs", res.n_dofs},
             {"steps", res.n_steps}, {"dt_s", res.dt_s}, {"setup_s", res.setup_s}, {"stepping_s", res.stepping_s},
             {"peak_memory_mb", res.peak_rss_mb}, {"warnings", res.warnings}, {"estimate", estimate_json(res.estimate)}};
    } else if (o.elements == "hexahedral") {
      const auto res = curved_sem::run_hex_point_load(xc, std::cout);
      take(res.recorder, res.input.t0_s);
      run = {{"mesh", "hemisphere"}, {"element_kind", "hexahedral"}, {"elements", res.n_elements}, {"nodes", res.n_nodes},
             {"dofs", res.n_dofs}, {"steps", res.n_steps}, {"dt_s", res.dt_s}, {"setup_s", res.setup_s},
             {"stepping_s", res.stepping_s}, {"peak_memory_mb", res.peak_rss_mb}, {"estimate", estimate_json(res.estimate)}};
    } else {
      const auto res = hemisphere::run_point_load(hc, std::cout);
      take(res.recorder, res.input.t0_s);
      run = {{"mesh", "hemisphere"}, {"scheme", res.scheme}, {"elements", res.n_elements}, {"nodes", res.n_nodes},
             {"dofs", res.n_dofs}, {"factor_nonzeros", res.factor_nonzeros}, {"steps", res.n_steps}, {"dt_s", res.dt_s},
             {"mesh_s", res.mesh_s}, {"assembly_s", res.assembly_s}, {"factor_s", res.factor_s},
             {"stepping_s", res.stepping_s}, {"peak_memory_mb", res.peak_rss_mb},
             {"estimate", estimate_json(res.estimate)}};
    }
    run["seconds"] = clock.seconds();
    write_csv(dir.file("receivers.csv"), table);
    {
      std::ofstream toml(dir.file("case.toml"));
      toml << "# lamb " << ROADVIB_VERSION << ": resolved options of this run (defaults filled in)\n" << opts.to_toml();
    }
    bool same = true;
    for (const auto& l : layers)
      same = same && l.material.E_Pa == layers[0].material.E_Pa && l.material.nu == layers[0].material.nu &&
             l.material.rho_kg_m3 == layers[0].material.rho_kg_m3 && l.material.beta_s == 0;
    if (same && o.source_radius == 0) {
      std::vector<lamb::ReceiverTrace> traces;
      for (std::size_t r = 0; r < names.size(); ++r) traces.push_back({names[r], distances[r], &vz[r], &vr[r]});
      const auto& m = layers[0].material;
      const auto err = lamb::lamb_errors(m.cs_m_s(), m.cp_m_s(), m.rho_kg_m3, f0, t0, F0, t, traces, std::cout);
      write_csv(dir.file("lamb_error.csv"), err.errors);
      write_csv(dir.file("lamb_reference.csv"), err.reference);
    } else {
      // Layered or damped soil, or a spread load: the layered-soil reference (tests/reference/layered.hpp),
      // with the same Gaussian load.
      reference::LayeredHalfSpace soil;
      for (const auto& l : layers)
        soil.layers.push_back({l.thickness_m, l.material.cs_m_s(), l.material.cp_m_s(), l.material.rho_kg_m3,
                               l.material.beta_s});
      std::vector<lamb::ReceiverTrace> traces;
      for (std::size_t r = 0; r < names.size(); ++r) traces.push_back({names[r], distances[r], &vz[r], &vr[r]});
      const auto err = lamb::layered_errors(soil, f0, t0, F0, t, traces, std::cout, o.source_radius);
      write_csv(dir.file("layered_error.csv"), err.errors);
      write_csv(dir.file("layered_reference.csv"), err.reference);
    }
    std::ofstream(dir.file("run.json")) << run.dump(2) << "\n";
    dir.commit();
    std::cout << fmt::format("wrote {} (and run.json)\n", dir.final_path("receivers.csv").string());
    return 0;
  });
}
