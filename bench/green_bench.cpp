// bench_green: the Green's-function route of the ground stage against its moving-load run on the same
// model, and what the route costs. Per case (obstacle x speed x road or not) the truck (truck_2d, point
// tyres) rolls over the obstacle (vehicle stage), then ground_response runs twice on the same case: direct
// (the moving-load run) and green (convolution with the wheel tracks' Green's functions; the first case of
// a ground computes them into DIR/cache, later ones reuse them). Both records are low-passed by a zero-phase
// 4th-order Butterworth at 0.8 f_max; per receiver it prints the relative L2 of vx, vy, vz together and of
// vz, and the PPV_z and vector PPV differences, and which receivers miss the targets of 2 % in the L2 of the
// velocity and 1 % in PPV_z; then the time of the Green's-function runs, of one convolution and of each
// direct run.
//
//   ./build/default/bench/bench_green                              # 50 Hz, the 8 cases, the stage's defaults
//   ./build/default/bench/bench_green --fmax-hz 25 --cases trapezoid:30:road,half-sine:60:none
//   ./build/default/bench/bench_green --absorbing-layer-m none      # both routes with the dashpots alone
//   ./build/default/bench/bench_green --fmax-hz 25 --absorbing-layer-m 15 --damping-model kelvin-voigt
//       --load dynamic   # (one line) a thicker perfectly matched layer
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench_stages.hpp"
#include "ground_stage.hpp"
#include "roadvib/common/csv.hpp"
#include "roadvib/ground/layer_text.hpp"
#include "roadvib/post/butterworth.hpp"
#include "vehicle_stage.hpp"

namespace {

using namespace roadvib;
namespace fs = std::filesystem;

/// The targets of the comparison: relative L2 of the velocity and the PPV_z difference, percent.
constexpr double kTargetL2Pct = 2, kTargetPpvPct = 1;

const std::vector<double>& col(const Table& t, const std::string& n) { return t.data[t.column(n)]; }

/// Catmull-Rom cubic of (t, y) at x (the two routes' boxes, hence steps, differ slightly).
double cubic_at(const std::vector<double>& t, const std::vector<double>& y, double x) {
  const double h = t[1] - t[0];
  const double u = (x - t.front()) / h;
  const auto k = std::clamp<long>(static_cast<long>(std::floor(u)), 1, static_cast<long>(t.size()) - 3);
  const double s = u - double(k);
  const double p0 = y[std::size_t(k - 1)], p1 = y[std::size_t(k)], p2 = y[std::size_t(k + 1)], p3 = y[std::size_t(k + 2)];
  return p1 + 0.5 * s * (p2 - p0 + s * (2 * p0 - 5 * p1 + 4 * p2 - p3 + s * (3 * (p1 - p2) + p3 - p0)));
}

struct Case {
  std::string obstacle;
  double speed_kmh = 30;
  bool road = true;
  std::string name() const { return fmt::format("{}_{:g}kmh_{}", obstacle, speed_kmh, road ? "road" : "noroad"); }
};

std::vector<Case> parse_cases(const std::string& text) {
  std::vector<Case> out;
  for (const auto& item : ground::split(text, ',')) {
    const auto f = ground::split(item, ':');
    if (f.size() != 3 || (f[2] != "road" && f[2] != "none") || (f[0] != "trapezoid" && f[0] != "half-sine")) {
      std::fprintf(stderr, "--cases: expected OBSTACLE:SPEED:road|none (trapezoid or half-sine), got '%s'\n", item.c_str());
      std::exit(2);
    }
    out.push_back({f[0], ground::number(f[1], "--cases"), f[2] == "road"});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_green: ground_response --method green against --method direct on the same case"};
  const stages::GroundCase stage_defaults;  // the ground stage's own border unless an option sets it
  std::string out = "/tmp/roadvib_bench_green", receivers = "2,4,8,12,16,20,24", layer = stage_defaults.absorbing_layer;
  std::string load = "total", kind = stage_defaults.absorbing_kind, damping = "band-limited";
  double amplitude = 0;
  bool lts = true;
  std::string cases_text =
      "trapezoid:30:road,trapezoid:60:road,half-sine:30:road,half-sine:60:road,"
      "trapezoid:30:none,trapezoid:60:none,half-sine:30:none,half-sine:60:none";
  double fmax = 50;
  app.add_option("--out", out, "work directory (overwritten; the Green's functions' cache is DIR/cache)");
  app.add_option("--fmax-hz", fmax, "resolution target, Hz (50); the comparison low-pass is 0.8 f_max");
  app.add_option("--receivers-m", receivers, "receiver distances from the centre line, m");
  app.add_option("--cases", cases_text, "OBSTACLE:SPEED_KMH:road|none, comma-separated");
  app.add_option("--absorbing-layer-m", layer, "the ground stage's absorbing layer: none | auto | thickness (both routes)");
  app.add_option("--load", load, "the ground stage's load: total | dynamic");
  app.add_option("--absorbing-kind", kind, "the absorbing layer's kind: sponge | pml (both routes)");
  app.add_option("--absorbing-amplitude", amplitude, "the layer's round-trip amplitude (0: the stage's, 1e-4 for a PML, 0.1 for a sponge)");
  app.add_option("--damping-model", damping, "the soil's damping: band-limited | kelvin-voigt (both routes)");
  app.add_option("--local-time-stepping", lts, "substeps for the road's stiff elements (true; false: the whole model at "
                                               "the asphalt's step)");
  CLI11_PARSE(app, argc, argv);
  const auto cases = parse_cases(cases_text);
  const bench::BenchStages work(out);
  const auto& dir = work.dir();
  std::vector<double> dist;
  for (const auto& s : ground::split(receivers, ',')) dist.push_back(ground::number(s, "--receivers-m"));

  nlohmann::json summary = nlohmann::json::array();
  std::vector<std::string> lines;
  for (const auto& cs : cases) {
    const fs::path cdir = dir / cs.name();
    stages::VehicleStageCase vc;
    vc.vehicle.speed_kmh = cs.speed_kmh, vc.vehicle.tyre = "point", vc.vehicle.road.kind = cs.obstacle;
    vc.out = (cdir / "vehicle").string();
    work.run("truck_over_bump " + cs.name(), [&] { stages::run_vehicle_stage(vc); });
    stages::GroundCase gc;
    gc.forces = (cdir / "vehicle" / "contact_forces.csv").string(), gc.fmax = fmax, gc.receivers = receivers;
    if (!cs.road) gc.road.clear();
    gc.load = load, gc.absorbing_layer = layer, gc.snapshot_every = 0, gc.green_cache = (dir / "cache").string();
    gc.absorbing_kind = kind, gc.damping = damping, gc.lts = lts;
    if (amplitude > 0) gc.absorbing_amplitude = amplitude;
    double seconds[2] = {0, 0};
    Table rec[2];
    nlohmann::json run[2];
    for (int m = 0; m < 2; ++m) {
      gc.method = m == 0 ? "direct" : "green";
      gc.out = (cdir / ("ground_" + gc.method)).string();
      seconds[m] = work.run("ground_response --method " + gc.method + " " + cs.name(), [&] { stages::run_ground_stage(gc); }).seconds;
      rec[m] = read_csv(fs::path(gc.out) / "receivers.csv");
      std::ifstream in(fs::path(gc.out) / "run.json");
      run[m] = nlohmann::json::parse(in);
    }
    const auto& td = col(rec[0], "t_s");
    const auto& tg = col(rec[1], "t_s");
    const double fc = 0.8 * fmax;
    auto lp = [&](const std::vector<double>& x, double dt) {
      const auto sos = post::butterworth(post::FilterType::lowpass, 4, fc, 1 / dt);
      return post::filtfilt(sos, x, post::default_pad(sos, fc, 1 / dt));
    };
    std::string green_runs;
    for (const auto& t : run[1]["green"]["tracks"])
      green_runs += fmt::format(" y={}m:{}{:.1f}s",
                                t.contains("twin_y_m") ? fmt::format("{:g}&{:g}", t["y_m"].get<double>(), t["twin_y_m"].get<double>())
                                                       : fmt::format("{:g}", t["y_m"].get<double>()),
                                t["computed"].get<bool>() ? "" : "cached ", t["seconds"].get<double>());
    lines.push_back(fmt::format("{}: direct {:.1f} s; green {:.1f} s (tracks{}; convolution {:.2f} s)", cs.name(), seconds[0],
                                seconds[1], green_runs, run[1]["green"]["convolution_s"].get<double>()));
    std::printf("\n%s\n  %6s %10s %10s %10s %10s %10s\n", lines.back().c_str(), "d_m", "L2_v_%", "L2_vz_%", "dPPVz_%",
                "dPPVvec_%", "PPVz_mm_s");
    nlohmann::json jc = {{"case", cs.name()}, {"direct_s", seconds[0]}, {"green_s", seconds[1]},
                         {"convolution_s", run[1]["green"]["convolution_s"]}, {"receivers", nlohmann::json::array()}};
    std::vector<double> missed;  // receivers beyond the targets
    for (double d : dist) {
      const std::string r = stages::receiver_name(d);
      double num = 0, den = 0, numz = 0, denz = 0, pz[2] = {0, 0};
      std::vector<double> mag[2];
      for (const char* comp : {"vx", "vy", "vz"}) {
        const auto a = lp(col(rec[0], r + "_" + comp + "_m_s"), td[1] - td[0]);
        const auto b0 = lp(col(rec[1], r + "_" + comp + "_m_s"), tg[1] - tg[0]);
        // Compare on the direct run's samples, inside both records.
        for (std::size_t i = 0; i < td.size(); ++i) {
          if (td[i] < tg[1] || td[i] > tg[tg.size() - 3]) continue;
          const double b = cubic_at(tg, b0, td[i]);
          num += (a[i] - b) * (a[i] - b), den += a[i] * a[i];
          if (std::string(comp) == "vz") {
            numz += (a[i] - b) * (a[i] - b), denz += a[i] * a[i];
            pz[0] = std::max(pz[0], std::abs(a[i])), pz[1] = std::max(pz[1], std::abs(b));
          }
          for (int m = 0; m < 2; ++m) {
            if (mag[m].size() < td.size()) mag[m].resize(td.size(), 0.0);
            mag[m][i] += (m == 0 ? a[i] * a[i] : b * b);
          }
        }
      }
      const double pv0 = std::sqrt(*std::max_element(mag[0].begin(), mag[0].end()));
      const double pv1 = std::sqrt(*std::max_element(mag[1].begin(), mag[1].end()));
      const double l2 = 100 * std::sqrt(num / den), l2z = 100 * std::sqrt(numz / denz);
      const double dz = 100 * (pz[1] / pz[0] - 1), dv = 100 * (pv1 / pv0 - 1);
      std::printf("  %6g %10.2f %10.2f %+10.2f %+10.2f %10.4g\n", d, l2, l2z, dz, dv, 1e3 * pz[0]);
      jc["receivers"].push_back({{"d_m", d}, {"l2_v_pct", l2}, {"l2_vz_pct", l2z}, {"dppv_z_pct", dz}, {"dppv_vector_pct", dv}});
      if (!(l2 <= kTargetL2Pct && std::abs(dz) <= kTargetPpvPct)) missed.push_back(d);
    }
    std::string verdict = fmt::format("{} {:g} % in L2 and {:g} % in PPV_z", missed.empty() ? "within" : "not within",
                                      kTargetL2Pct, kTargetPpvPct);
    for (std::size_t i = 0; i < missed.size(); ++i) verdict += fmt::format("{}{:g}", i == 0 ? " at " : ", ", missed[i]);
    verdict += missed.empty() ? " at every receiver" : " m";
    lines.back() += "; " + verdict;
    std::printf("  %s\n", verdict.c_str());
    jc["receivers_missing_targets_m"] = missed;
    summary.push_back(jc);
  }
  std::ofstream(dir / "bench_green.json") << summary.dump(2) << "\n";
  std::printf("\nbench_green: f_max %g Hz, load %s, absorbing layer %s (%s, amplitude %s), damping %s, local time "
              "stepping %s, low-pass %g Hz; green = ground_response --method green, direct = --method direct, same case\n",
              fmax, load.c_str(), layer.c_str(), kind.c_str(), amplitude > 0 ? fmt::format("{:g}", amplitude).c_str() : "the stage's",
              damping.c_str(), lts ? "on" : "off", 0.8 * fmax);
  for (const auto& l : lines) std::printf("  %s\n", l.c_str());
  std::printf("wrote %s\n", (dir / "bench_green.json").c_str());
  return 0;
}
