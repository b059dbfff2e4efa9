// validation: the two-step pipeline end to end on the paper's validation case: the truck at
// 30 km/h over the 1.7 m x 54 mm trapezoidal plateau (vehicle step) -> contact forces -> the layered road
// and soil (ground step) -> receivers every metre from 0 to 24 m -> post-processing (PPV, spectra, DIN 4150).
//
// The ground step convolves the tyre forces with the Green's functions of the wheel tracks (cached, see
// ground_response --method green; --direct: the moving-load run, which also writes the surface snapshots).
// Sample runs (quick default: ground resolution 15 Hz; --full: the paper's 50 Hz):
//   ./build/default/examples/validation --out results/validation
//   ./build/default/examples/validation --case examples/cases/validation.toml --speed-kmh 60 --out results/v60
// The whole-run case (--case, run_case.hpp) sets the typed cases of the three stages, which run here in turn
// (stages/); the command line overrides the case. Each stage can be re-run alone on the previous stage's files:
//   DIR/vehicle (truck_over_bump) -> DIR/ground (ground_response --case DIR/ground/case.toml)
//   -> DIR/post (postprocess --receivers DIR/ground/receivers.csv); each folder holds its resolved case.
// DIR/resolved_case.toml: the whole-run case with every default filled in (--case on it reproduces the run).
// DIR/summary.json: receivers_m, ppv_mm_s {x, y, z, vector} (free field), din4150_3_guideline_mm_s (at
// foundations), dominant_frequency_hz, kb_fmax, peak_dynamic_force_N (per axle), peak_dynamic_wheel_force_N
// (per wheel, numbered front to rear and left to right), representative_data,
// seconds and peak_memory_mb (per stage, total), estimate (the stages' estimates of both, made before their
// work), warnings. Plots: vehicle/contact_forces.png,
// post/velocity_d8m.png (Fig. 6), post/ppv_vs_distance.png (Fig. 7).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "case_cli.hpp"
#include "pipeline_run.hpp"
#include "process_ranks.hpp"
#include "resolved_case.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/program.hpp"

using namespace roadvib;
using namespace roadvib::pipeline;
using nlohmann::json;

int main(int argc, char** argv) {
  CLI::App app{"validation: the paper's validation case end to end (vehicle step -> ground step -> post-processing).\n"
               "Settings: a whole-run case file (--case, examples/cases/validation.toml) and/or the options below."};
  CaseCli cli(app);
  stages::ProcessRanks ranks(argc, argv);  // MPI under mpirun: the ground stage split over the ranks
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return ranks.finish("validation", command_line_exit(app, e));
  }
  return ranks.finish("validation", guarded("validation", [&] {
    RunCase rc = cli.load();
    rc.set_default("ground.fmax_hz", 15.0);  // the quick default (ground_response's own default is the paper's 50 Hz)
    // Green's functions of the wheel tracks (--direct: moving load); over MPI ranks the moving-load run, which
    // the ranks share (the Green's-function route runs on one process).
    const int n_ranks = stages::ground_ranks();
    const bool hemisphere = rc.has("ground.route") && rc.text("ground.route") == "hemisphere";  // moving loads only
    rc.set_default("ground.method", std::string(n_ranks > 1 || hemisphere ? "direct" : "green"));
    if (n_ranks > 1)
      std::printf("validation: %d MPI ranks: the ground step is the moving-load run, split into slabs along x; "
                  "rank 0 runs the vehicle step and the post-processing and writes every file\n",
                  n_ranks);
    if (rc.sensitivity.scenarios || rc.sensitivity.sweep_speeds_km_h)
      std::printf("validation: the case's [sensitivity] section is read by sensitivity only\n");
    if (cli.dry_run) {
      print_dry_run(rc, "");
      return 0;
    }
    check_case(rc);  // before anything is written
    if (stages::ground_rank() > 0) return run_pipeline_ground_share(rc), 0;
    auto dir = open_output(rc);
    const StageDirs dirs = stage_dirs(*dir);
    const double fmax = std::stod(rc.text("ground.fmax_hz"));
    std::printf("validation: %s; ground resolution %g Hz%s; the soil, road and truck data are REPRESENTATIVE "
                "(shared/reference/validation-case.md) unless the case sets them, not measured\n",
                rc.file.empty() ? "the default validation case" : ("case " + rc.file).c_str(), fmax,
                fmax < 50 ? " (quick; --full for the paper's 50 Hz)" : "");
    const auto log = dir->file("pipeline.log");
    std::printf("log: %s\n", dir->final_path("pipeline.log").c_str());
    const PipelineResult r = run_pipeline(rc, dirs, log, "");
    const ResolvedCase resolved = resolve_case(rc, "validation", *r.cases);

    json s;
    s["case"] = rc.file.empty() ? json(nullptr) : json(rc.file);
    s["resolved_case"] = "resolved_case.toml";
    s["version"] = ROADVIB_VERSION;
    s["receivers_m"] = r.distance_m;
    s["ppv_location"] = "free field (high-passed FEM velocity at the ground surface)";
    s["ppv_mm_s"] = {{"x", r.ppv_x_mm_s}, {"y", r.ppv_y_mm_s}, {"z", r.ppv_z_mm_s}, {"vector", r.ppv_vector_mm_s}};
    s["din4150_3_guideline_mm_s"] = din4150_guidelines(r.dominant_frequency_hz);
    s["dominant_frequency_hz"] = r.dominant_frequency_hz;
    s["kb_fmax"] = r.kb_fmax;
    s["peak_dynamic_force_N"] = r.peak_dynamic_force_N;
    s["peak_dynamic_wheel_force_N"] = r.peak_dynamic_wheel_force_N;
    s["representative_data"] = true;
    json secs, mem;
    for (const auto& st : r.stages) secs[st.name] = st.seconds, mem[st.name] = st.peak_memory_mb;
    secs["total"] = r.seconds(), mem["total"] = r.peak_memory_mb();
    secs["cpu_total"] = r.cpu_seconds();
    s["seconds"] = secs;
    s["peak_memory_mb"] = mem;
    s["estimate"] = r.estimate_figures();  // made by each stage before its work
    bool growth = false;
    for (const auto& st : r.stages) growth = growth || st.peak_is_growth;
    s["peak_memory_note"] = growth ? "the stages run in one process and the kernel refused to reset the high-water mark: "
                                     "each stage's growth of the process's peak resident size; total: the largest"
                                   : "the stages run in one process: each stage's own peak resident size (the kernel's "
                                     "high-water mark reset before it); total: the largest";
    s["warnings"] = r.warnings;
    std::ofstream(dir->file("summary.json")) << s.dump(2) << "\n";
    std::ofstream(dir->file("resolved_case.toml")) << resolved.toml;
    dir->commit();
    fix_staged_paths(*dir);

    std::printf("\n  distance  PPV_x    PPV_y    PPV_z    PPV_vector  f_dom   DIN 4150-3 dwellings\n"
                "  (free field, mm/s; f_dom in Hz; the DIN 4150-3 values apply at building foundations, mm/s)\n");
    const auto& dw = s["din4150_3_guideline_mm_s"]["dwellings"];
    for (std::size_t i = 0; i < r.distance_m.size(); ++i)
      std::printf("  %5.0f m  %7.4f  %7.4f  %7.4f  %7.4f   %6.1f  %s\n", r.distance_m[i], r.ppv_x_mm_s[i], r.ppv_y_mm_s[i],
                  r.ppv_z_mm_s[i], r.ppv_vector_mm_s[i], r.dominant_frequency_hz[i],
                  dw[i].is_null() ? "-" : fmt::format("{:.1f}", dw[i].get<double>()).c_str());
    const bool direct = rc.text("ground.method") == "direct";
    std::printf("\ntotal %.1f s, peak memory %.0f MB. Wrote %s and resolved_case.toml; plots: vehicle/contact_forces.png, "
                "post/velocity_d8m.png (Fig. 6), post/ppv_vs_distance.png (Fig. 7); %s\n",
                r.seconds(), r.peak_memory_mb(), dir->final_path("summary.json").c_str(),
                rc.has("ground.route") && rc.text("ground.route") == "hemisphere"
                    ? "ground step on the hexahedral hemisphere (its mesh: mesh/hex_mesh.json)"
                : direct ? "ParaView: ground/surface.pvd"
                       : "ground step by the Green's functions of the wheel tracks (--direct for the moving-load run and "
                         "its ParaView snapshots ground/surface.pvd)");
    return 0;
  }));
}
