// Per-receiver post-processing of the ground step's histories (see receivers.hpp).
#include "roadvib/post/receivers.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <regex>

#include "roadvib/common/error.hpp"
#include "roadvib/post/butterworth.hpp"
#include "roadvib/post/din4150.hpp"
#include "roadvib/post/peak.hpp"

namespace roadvib::post {

namespace {

const std::string kVx = "_vx_m_s";
const char* const kComponent[3] = {"_vx_m_s", "_vy_m_s", "_vz_m_s"};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

std::vector<std::string> receiver_names(const Table& t) {
  std::vector<std::string> out;
  for (const auto& c : t.columns)
    if (ends_with(c, kVx)) out.push_back(c.substr(0, c.size() - kVx.size()));
  return out;
}

std::optional<double> distance_from_name(const std::string& name) {
  // dNm: N may be negative (a receiver of the ground step on the vehicle's +y side, "d-8m"); rNm: a radius.
  static const std::regex re(R"(^(d-?|r)([0-9]+(\.[0-9]*)?)m$)");
  std::smatch m;
  if (!std::regex_match(name, m, re)) return std::nullopt;
  const double d = std::stod(m[2].str());
  return m[1].str() == "d-" ? -d : d;
}

PostResult process_receivers(const Table& t, const PostOptions& o) {
  const std::size_t ct = t.column("t_s", o.file);
  const auto names = receiver_names(t);
  if (names.empty())
    throw InputError("NAME_vx_m_s", "no receiver velocity column (expected NAME_vx_m_s, NAME_vy_m_s, NAME_vz_m_s)", o.file);
  std::vector<std::size_t> cols;  // check every column before any work
  for (const auto& n : names)
    for (const char* c : kComponent) cols.push_back(t.column(n + c, o.file));

  PostResult r;
  r.t_s = t.data[ct];
  const std::size_t n = r.t_s.size();
  require(n >= 8, "t_s", fmt::format("{}: needs at least 8 samples, got {}", o.file, n));
  const double dt = (r.t_s.back() - r.t_s.front()) / static_cast<double>(n - 1);
  if (!(dt > 0)) throw InputError("t_s", "time must increase", o.file, t.line_of(1));
  for (std::size_t i = 1; i < n; ++i)
    if (std::abs(r.t_s[i] - r.t_s[i - 1] - dt) > 1e-4 * dt)  // CSV times carry 10 significant digits
      throw InputError("t_s", fmt::format("time step not uniform ({:g} s here, {:g} s on average)",
                                          r.t_s[i] - r.t_s[i - 1], dt), o.file, t.line_of(i));
  r.fs_hz = 1.0 / dt;

  std::vector<Sos> hp, lp;
  long pad = 3 * 3;
  if (o.highpass_hz > 0) {
    if (!(o.highpass_hz < 0.5 * r.fs_hz))
      throw InputError("--highpass-hz", fmt::format("must be below the Nyquist frequency {:g} Hz", 0.5 * r.fs_hz));
    if (o.highpass_order < 1 || o.highpass_order > 16) throw InputError("--highpass-order", "must be 1..16");
    hp = butterworth(FilterType::highpass, o.highpass_order, o.highpass_hz, r.fs_hz);
    pad = std::max(pad, default_pad(hp, o.highpass_hz, r.fs_hz));
    const double duration_s = static_cast<double>(n - 1) * dt;
    // The record resolves the corner only if its frequency step 1/T is at most half the corner.
    if (duration_s < 2 / o.highpass_hz)
      r.warnings.push_back(fmt::format("the record ({:g} s) is shorter than 2 periods of the {:g} Hz high-pass corner: "
                                       "its frequency step does not resolve the corner, the filter's edge effects reach "
                                       "into the whole record", duration_s, o.highpass_hz));
  } else if (o.highpass_hz < 0) {
    throw InputError("--highpass-hz", "must not be negative (0: no high-pass)");
  }
  if (o.lowpass_hz > 0) {
    if (!(o.lowpass_hz < 0.5 * r.fs_hz) || (o.highpass_hz > 0 && o.lowpass_hz <= o.highpass_hz))
      throw InputError("--lowpass-hz", fmt::format("must lie between the high-pass corner and the Nyquist frequency {:g} Hz",
                                                   0.5 * r.fs_hz));
    if (o.lowpass_order < 1 || o.lowpass_order > 16) throw InputError("--lowpass-order", "must be 1..16");
    lp = butterworth(FilterType::lowpass, o.lowpass_order, o.lowpass_hz, r.fs_hz);
    pad = std::max(pad, default_pad(lp, o.lowpass_hz, r.fs_hz));
  } else if (o.lowpass_hz < 0) {
    throw InputError("--lowpass-hz", "must not be negative (0: no low-pass)");
  }

  const double t0 = r.t_s.front();
  for (std::size_t k = 0; k < names.size(); ++k) {
    ReceiverResult rr;
    rr.name = names[k];
    rr.distance_m = distance_from_name(rr.name);
    double kb = 0;
    bool zero = true;
    for (int c = 0; c < 3; ++c) {
      const auto& raw = t.data[cols[3 * k + static_cast<std::size_t>(c)]];
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(raw[i]))
          throw InputError(rr.name + kComponent[c], "not a finite number", o.file, t.line_of(i));
        zero = zero && raw[i] == 0;
      }
      std::vector<double> v = raw;
      if (!hp.empty()) v = filtfilt(hp, v, pad);
      if (!lp.empty()) v = filtfilt(lp, v, pad);
      const Peak p = peak_abs(v, t0, dt);
      rr.ppv_mm_s[c] = 1e3 * p.value;
      rr.t_peak_component_s[c] = p.t_s;
      rr.f_dominant_component_hz[c] = zero_crossing_frequency_hz(v, p.index, dt);
      std::vector<double> v_mm_s(v);
      for (double& x : v_mm_s) x *= 1e3;
      kb = std::max(kb, kb_fmax(v_mm_s, r.fs_hz));  // DIN 4150-2: the largest of the three components
      rr.v_m_s[c] = std::move(v);
    }
    const Peak pv = peak_vector(rr.v_m_s[0], rr.v_m_s[1], rr.v_m_s[2], t0, dt);
    rr.ppv_vector_mm_s = 1e3 * pv.value;
    rr.t_peak_s = pv.t_s;
    const int dominant = static_cast<int>(std::max_element(rr.ppv_mm_s, rr.ppv_mm_s + 3) - rr.ppv_mm_s);
    rr.dominant_frequency_hz = rr.f_dominant_component_hz[dominant];
    rr.kb_fmax = kb;
    rr.zero_record = zero;
    if (zero)
      r.warnings.push_back(fmt::format("receiver {}: its velocity is zero throughout the record ({}): no motion reached it "
                                       "(check the ground run's window and loads); its PPV is 0 and its plots are flat",
                                       rr.name, o.file));
    r.receivers.push_back(std::move(rr));
  }
  return r;
}

}  // namespace roadvib::post
