// The post-processing stage: its schema and the run (high-pass, PPV, spectra, one-third octaves, DIN 4150
// values, plots) over the ground step's receivers.csv, with its estimate made from the file's size and its
// run.json (time and memory beside the estimate).
#include "post_stage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "roadvib/common/csv.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/estimate.hpp"
#include "roadvib/common/output_dir.hpp"
#include "roadvib/common/plot.hpp"
#include "roadvib/common/resources.hpp"
#include "roadvib/post/din4150.hpp"
#include "roadvib/post/receivers.hpp"
#include "roadvib/post/spectrum.hpp"
#include "roadvib/post/tables.hpp"

namespace roadvib::stages {

using namespace roadvib::post;

namespace {


/// --distances-m: "auto" (from names dNm / rNm) or one comma-separated value per receiver.
void apply_distances(PostResult& r, const std::string& spec) {
  if (spec == "auto") return;
  std::vector<double> d;
  std::stringstream ss(spec);
  for (std::string part; std::getline(ss, part, ',');) {
    try {
      std::size_t used = 0;
      d.push_back(std::stod(part, &used));
      if (part.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw InputError("--distances-m", "not a number: '" + part + "'");
    }
  }
  if (d.size() != r.receivers.size())
    throw InputError("--distances-m", fmt::format("needs {} values (one per receiver) or 'auto', got {}",
                                                  r.receivers.size(), d.size()));
  for (std::size_t i = 0; i < d.size(); ++i) r.receivers[i].distance_m = d[i];
}

void plot_ppv(const std::filesystem::path& png, const PostResult& r) {
  bool dist = true;
  for (const auto& rr : r.receivers) dist = dist && rr.distance_m.has_value();
  PlotPanel p{"PPV of the high-passed velocity (free field); DIN 4150-3 Table 1 at each receiver's dominant frequency",
              dist ? "distance from the wheel path (m)" : "receiver (column order)", "PPV (mm/s)", {}, false, true};
  p.markers = true;  // one point per receiver; a guideline value may exist at one receiver only
  p.key_rows = 4;  // the PPV in one column of the legend, the guideline values in the next
  const char* names[4] = {"PPV x", "PPV y", "PPV z", "PPV vector sum"};
  for (int c = 0; c < 4; ++c) {
    PlotSeries s{names[c], {}, {}};
    for (std::size_t i = 0; i < r.receivers.size(); ++i) {
      const auto& rr = r.receivers[i];
      const double v = c < 3 ? rr.ppv_mm_s[c] : rr.ppv_vector_mm_s;
      if (v > 0) s.x.push_back(dist ? *rr.distance_m : static_cast<double>(i)), s.y.push_back(v);
    }
    if (!s.x.empty()) p.series.push_back(s);  // log axis: a component that is zero everywhere is left out
  }
  for (auto cls : {BuildingClass::commercial, BuildingClass::dwellings, BuildingClass::sensitive}) {
    PlotSeries s{"guideline, " + building_class_name(cls), {}, {}, true};
    for (std::size_t i = 0; i < r.receivers.size(); ++i) {
      const double g = guideline_mm_s(cls, r.receivers[i].dominant_frequency_hz);
      if (std::isfinite(g)) s.x.push_back(dist ? *r.receivers[i].distance_m : static_cast<double>(i)), s.y.push_back(g);
    }
    if (!s.x.empty()) p.series.push_back(s);
  }
  plot_png(png, "PPV against distance: free-field PPV (solid) beside the DIN 4150-3 guideline values for foundations (dashed)",
           {p}, 1000, 560);
}

/// Time histories and spectra of one receiver (the layout of the paper's Fig. 6).
void plot_receiver(const std::filesystem::path& png, const PostResult& r, const ReceiverResult& rr) {
  PlotPanel th{"velocity (high-passed)", "time (s)", "velocity (mm/s)", {}, false, false};
  PlotPanel sp{"amplitude spectrum of the velocity", "frequency (Hz)", "amplitude |V(f)| (mm/s)", {}, false, false};
  const char* axis[3] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) {
    PlotSeries s{fmt::format("v{}", axis[c]), r.t_s, rr.v_m_s[c]};
    for (double& v : s.y) v *= 1e3;
    th.series.push_back(s);
    const Spectrum f = amplitude_spectrum(rr.v_m_s[c], r.fs_hz);
    PlotSeries q{fmt::format("v{}", axis[c]), {}, {}};
    const double f_hi = std::min(0.5 * r.fs_hz, 100.0);
    for (std::size_t k = 0; k < f.f_hz.size() && f.f_hz[k] <= f_hi; ++k)
      q.x.push_back(f.f_hz[k]), q.y.push_back(1e3 * f.amplitude[k]);
    sp.series.push_back(q);
  }
  plot_png(png, "receiver " + rr.name + " (free field)" + (rr.zero_record ? ": ZERO RECORD, no motion reached it" : ""),
           {th, sp});
}


// The post stage's estimate, from the receivers file before it is parsed: its values (the header's columns,
// the lines after it), the tables built from them and the outputs written. The constants are measured on this stage's runs: a value read (parsed into
// the table), a value written, a plot (gnuplot), s; the tables' memory per value read (the table, the
// filtered velocities, the spectra) and the process's base, MB.
constexpr double kReadSecondsPerValue = 0.3e-6;
constexpr double kWriteSecondsPerValue = 0.25e-6;
constexpr double kPlotSeconds = 0.15;
constexpr double kBytesPerValueRead = 20;
constexpr double kBaseMb = 6;

Estimate estimate_post(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string header;
  std::getline(in, header);
  const double columns = double(std::count(header.begin(), header.end(), ',') + 1);
  // The rows: the lines after the header (a pass over the file, far quicker than parsing it).
  double rows = 0;
  std::vector<char> buf(1 << 20);
  while (in.read(buf.data(), std::streamsize(buf.size())) || in.gcount() > 0)
    rows += double(std::count(buf.begin(), buf.begin() + in.gcount(), '\n'));
  const double values = rows * columns;
  // Written: the filtered velocities (a third of the columns), their spectra (as many), the tables.
  const double written = 2 * values / 3;
  Estimate e;
  // The base: the program and what the process holds now (earlier stages of a whole run).
  e.add_memory("tables", kBytesPerValueRead * values / (1024.0 * 1024.0)).add_memory("base", std::max(kBaseMb, rss_mb()));
  e.add_time("reading", kReadSecondsPerValue * values);
  e.add_time("outputs", kWriteSecondsPerValue * written + 2 * kPlotSeconds);
  e.basis = fmt::format("{:.0f} rows of {:.0f} columns", rows, columns);
  return e;
}

}  // namespace

void post_schema(Schema& s, PostCase& c) {
  s.add_path("receivers", c.receivers, "receiver histories CSV (t_s, NAME_vx_m_s, NAME_vy_m_s, NAME_vz_m_s, ...)", "-");
  s.add_path("out", c.out, "output directory", "-");
  s.add("highpass_hz", c.options.highpass_hz, "high-pass corner (zero-phase Butterworth, -3 dB after both passes), Hz; 0: none");
  s.add("highpass_order", c.options.highpass_order, "high-pass order of each pass (1..16)");
  s.add("lowpass_hz", c.options.lowpass_hz, "optional low-pass corner, Hz; 0: none");
  s.add("lowpass_order", c.options.lowpass_order, "low-pass order of each pass (1..16)");
  s.add("distances_m", c.distances, "'auto' (from names dNm / rNm) or one distance per receiver, comma-separated, m", "-");
  s.add("pad_pow2", c.pad_pow2, "zero-pad the spectra to a power of two");
}

void check_post_case(const PostCase& c, double max_fs_hz) {
  if (c.receivers.empty()) throw InputError("--receivers", "required (the receiver histories CSV)");
  if (c.out.empty()) throw InputError("--out", "required (the output directory)");
  const auto& o = c.options;
  if (o.highpass_hz < 0) throw InputError("--highpass-hz", "must not be negative (0: no high-pass)");
  if (o.lowpass_hz < 0) throw InputError("--lowpass-hz", "must not be negative (0: no low-pass)");
  if (o.highpass_hz > 0 && (o.highpass_order < 1 || o.highpass_order > 16))
    throw InputError("--highpass-order", fmt::format("must be 1..16, got {}", o.highpass_order));
  if (o.lowpass_hz > 0 && (o.lowpass_order < 1 || o.lowpass_order > 16))
    throw InputError("--lowpass-order", fmt::format("must be 1..16, got {}", o.lowpass_order));
  if (o.lowpass_hz > 0 && o.highpass_hz > 0 && o.lowpass_hz <= o.highpass_hz)
    throw InputError("--lowpass-hz", fmt::format("must lie above the high-pass corner {:g} Hz, got {:g} Hz", o.highpass_hz,
                                                 o.lowpass_hz));
  if (max_fs_hz > 0)
    for (const auto& [flag, f] : {std::pair{"--highpass-hz", o.highpass_hz}, std::pair{"--lowpass-hz", o.lowpass_hz}})
      if (f >= 0.5 * max_fs_hz)
        throw InputError(flag, fmt::format("must be below the Nyquist frequency of the receiver histories (at most {:g} Hz), "
                                           "got {:g} Hz", 0.5 * max_fs_hz, f));
  if (c.distances != "auto") {
    std::stringstream ss(c.distances);
    for (std::string part; std::getline(ss, part, ',');) {
      try {
        std::size_t used = 0;
        (void)std::stod(part, &used);
        if (part.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument(part);
      } catch (const std::exception&) {
        throw InputError("--distances-m", "not a number: '" + part + "'");
      }
    }
  }
}

void run_post_stage(const PostCase& c) {
    check_post_case(c);
    // What it will take, from the file's rows and columns: refused when the tables would not fit.
    const Stopwatch clock;
    std::error_code exists_ec;
    Estimate estimate;
    if (std::filesystem::is_regular_file(c.receivers, exists_ec)) {
      estimate = estimate_post(c.receivers);
      std::printf("%s\n", format_estimate(estimate).c_str());
      std::fflush(stdout);
      require_memory(estimate, "--receivers", "fewer receivers or a coarser sampling of the file (the ground stage's "
                                              "--output-dt-s)");
    }
    // Everything is read and computed before the output directory exists: bad input leaves nothing.
    const Table t = read_csv(c.receivers);
    post::PostOptions po = c.options;
    po.file = c.receivers;
    PostResult r = process_receivers(t, po);
    apply_distances(r, c.distances);
    const Table vel = velocity_table(r), spec = spectra_table(r, c.pad_pow2), oct = third_octave_table(r);

    OutputDir out(c.out);
    out.keep(c.receivers, "--receivers");
    write_ppv_csv(out.file("ppv.csv"), r);
    write_csv(out.file("velocity_filtered.csv"), vel);
    write_csv(out.file("spectra.csv"), spec);
    write_csv(out.file("third_octave.csv"), oct);
    std::ofstream(out.file("resolved_case.toml")) << "# roadvib postprocess: the resolved case\n"
                                                  << resolved_case_toml("postprocess", "post", post_schema, c);
    plot_ppv(out.file("ppv_vs_distance.png"), r);
    // The receiver nearest to 8 m (the paper's Fig. 6), else the first.
    const ReceiverResult* show = &r.receivers.front();
    for (const auto& rr : r.receivers)
      if (rr.distance_m && (!show->distance_m || std::abs(*rr.distance_m - 8) < std::abs(*show->distance_m - 8))) show = &rr;
    plot_receiver(out.file("velocity_" + show->name + ".png"), r, *show);
    {
      // The run's time and memory beside the estimate made before reading.
      nlohmann::json j;
      j["receivers"] = r.receivers.size(), j["samples"] = r.t_s.size();
      j["seconds"] = clock.seconds(), j["peak_memory_mb"] = peak_rss_mb();
      j["warnings"] = r.warnings;
      j["estimate"] = estimate_json(estimate);
      std::ofstream(out.file("run.json")) << j.dump(2) << "\n";
    }
    out.commit();

    std::printf("%-10s %10s %10s %10s %10s %10s %8s %10s %8s\n", "receiver", "dist_m", "ppv_x", "ppv_y", "ppv_z",
                "ppv_vec", "t_pk_s", "f_dom_Hz", "KB_Fmax");
    for (const auto& rr : r.receivers)
      std::printf("%-10s %10s %10.4g %10.4g %10.4g %10.4g %8.4f %10.4g %8.4g\n", rr.name.c_str(),
                  rr.distance_m ? fmt::format("{:g}", *rr.distance_m).c_str() : "-", rr.ppv_mm_s[0], rr.ppv_mm_s[1],
                  rr.ppv_mm_s[2], rr.ppv_vector_mm_s, rr.t_peak_s, rr.dominant_frequency_hz, rr.kb_fmax);
    for (const auto& w : r.warnings) std::printf("warning: %s\n", w.c_str());
    std::printf("PPV in mm/s (free field; DIN 4150-3 values apply at foundations), high-pass %g Hz order %d\n",
                c.options.highpass_hz, c.options.highpass_order);
    std::printf("wrote %s (+ velocity_filtered.csv, spectra.csv, third_octave.csv, ppv_vs_distance.png, velocity_%s.png, "
                "run.json)\n",
                out.final_path("ppv.csv").c_str(), show->name.c_str());
  std::fflush(stdout);
}

}  // namespace roadvib::stages
