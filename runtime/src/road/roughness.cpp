// ISO 8608 random roughness by harmonic superposition: the waves of one track (and of the right track of
// two, coherent with the left), their sum with fade-in and table, and the profile "base + roughness".
// See roughness.hpp for the formulas and sources.
#include "roadvib/road/roughness.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "checks.hpp"
#include "rough_track.hpp"

namespace roadvib::road {

namespace {
using std::numbers::pi;
constexpr double kN0 = 0.1;  // reference spatial frequency n0, cycle/m (ISO 8608)

int class_index(char c) {
  if (c < 'A' || c > 'H') throw InputError("iso_class", fmt::format("must be one of A..H, got '{}'", c));
  return c - 'A';
}

class Rough final : public Profile {
 public:
  Rough(ProfilePtr base, std::shared_ptr<const detail::RoughTrack> track)
      : base_(std::move(base)), t_(std::move(track)) {}
  double height_m(double x) const override {
    const double w = t_->fade(x);
    return base_->height_m(x) + (w == 0.0 ? 0.0 : w * t_->sum(x));
  }
  double slope(double x) const override {
    const double w = t_->fade(x);
    double s = base_->slope(x);
    if (w == 0.0) return s;
    s += w * t_->dsum(x);
    if (w < 1.0) s += t_->dfade(x) * t_->sum(x);
    return s;
  }
  std::string describe() const override { return base_->describe() + t_->describe(); }
  double x_begin_m() const override { return base_->x_begin_m(); }
  double x_end_m() const override { return base_->x_end_m(); }
  std::vector<double> kinks_m() const override { return base_->kinks_m(); }

 private:
  ProfilePtr base_;
  std::shared_ptr<const detail::RoughTrack> t_;
};
}  // namespace

namespace detail {

void validate_roughness(const RoughnessSpec& spec) {
  class_index(spec.iso_class);
  roadvib::detail::require_positive(spec.n_min_cycle_m, "n_min_cycle_m");
  roadvib::detail::require_positive(spec.n_max_cycle_m, "n_max_cycle_m");
  if (!(spec.n_max_cycle_m > spec.n_min_cycle_m))
    throw InputError("n_max_cycle_m", fmt::format("must exceed n_min_cycle_m = {}", spec.n_min_cycle_m));
  if (spec.n_waves < 1) throw InputError("n_waves", fmt::format("must be >= 1, got {}", spec.n_waves));
  roadvib::detail::require_finite(spec.fade_in_start_m, "fade_in_start_m");
  roadvib::detail::require_nonnegative(spec.fade_in_length_m, "fade_in_length_m");
  roadvib::detail::require_finite(spec.table_x_min_m, "table_x_min_m");
  roadvib::detail::require_finite(spec.table_x_max_m, "table_x_max_m");
  if (spec.table_x_max_m > spec.table_x_min_m &&
      (spec.table_x_max_m - spec.table_x_min_m) * 32.0 * spec.n_max_cycle_m > 1e8)
    throw InputError("table_x_max_m", "the roughness table would exceed 1e8 nodes: shorten the range");
}

Waves left_track_waves(const RoughnessSpec& s, std::mt19937_64& rng) {
  const int n = s.n_waves;
  const double dn = (s.n_max_cycle_m - s.n_min_cycle_m) / n;
  // Phases from the top 53 bits of std::mt19937_64 (fully specified by the standard, unlike
  // std::uniform_real_distribution): identical on every platform and run.
  auto phase = [&rng] { return 2.0 * pi * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Waves w;
  w.k.resize(n);
  w.amp.resize(n);
  w.phi.resize(n);
  for (int i = 0; i < n; ++i) {
    const double ni = s.n_min_cycle_m + (i + 0.5) * dn;
    w.k[i] = 2.0 * pi * ni;
    w.amp[i] = std::sqrt(2.0 * iso8608_gd_m3(s.iso_class, ni) * dn);  // sqrt(2 G_d(n_i) dn)
    w.phi[i] = phase();
  }
  return w;
}

Waves right_track_waves(const Waves& left, double b, std::mt19937_64& rng) {
  Waves w = left;
  for (std::size_t i = 0; i < w.k.size(); ++i) {
    const double gamma = isotropic_coherence(w.k[i] / (2.0 * pi), b);
    // psi_i = phi_i +- acos(gamma_i), the sign from the top bit of the next draw: E[cos] = gamma, E[sin] = 0.
    const double sign = (rng() >> 63) ? 1.0 : -1.0;
    w.phi[i] = left.phi[i] + sign * std::acos(std::clamp(gamma, 0.0, 1.0));
  }
  return w;
}

RoughTrack::RoughTrack(const RoughnessSpec& s, Waves waves, std::string label)
    : spec_(s), w_(std::move(waves)), label_(std::move(label)) {
  if (s.table_x_max_m > s.table_x_min_m) {
    t_dx_ = 1.0 / (32.0 * s.n_max_cycle_m);
    const long m = static_cast<long>(std::ceil((s.table_x_max_m - s.table_x_min_m) / t_dx_));
    t_x0_ = s.table_x_min_m;
    t_x1_ = t_x0_ + m * t_dx_;
    t_z_.resize(m + 1);
    t_m_.resize(m + 1);
    for (long j = 0; j <= m; ++j) t_z_[j] = exact_sum(t_x0_ + j * t_dx_), t_m_[j] = exact_dsum(t_x0_ + j * t_dx_);
  }
}

double RoughTrack::exact_sum(double x) const {
  double z = 0;
  for (std::size_t i = 0; i < w_.k.size(); ++i) z += w_.amp[i] * std::cos(w_.k[i] * x + w_.phi[i]);
  return z;
}

double RoughTrack::exact_dsum(double x) const {
  double z = 0;
  for (std::size_t i = 0; i < w_.k.size(); ++i) z -= w_.amp[i] * w_.k[i] * std::sin(w_.k[i] * x + w_.phi[i]);
  return z;
}

// Cubic Hermite on the table interval holding x: value (d = 0) or derivative (d = 1).
double RoughTrack::table(double x, int d) const {
  const long j = std::min(static_cast<long>((x - t_x0_) / t_dx_), static_cast<long>(t_z_.size()) - 2);
  const double h = t_dx_, t = (x - t_x0_) / h - j, t2 = t * t, t3 = t2 * t;
  const double z0 = t_z_[j], z1 = t_z_[j + 1], m0 = t_m_[j] * h, m1 = t_m_[j + 1] * h;
  if (d == 0) return (2 * t3 - 3 * t2 + 1) * z0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * z1 + (t3 - t2) * m1;
  return ((6 * t2 - 6 * t) * z0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * z1 + (3 * t2 - 2 * t) * m1) / h;
}

// Fade-in weight: 0 before the start, (1 - cos(pi t))/2 over the fade length, 1 after (slope continuous).
double RoughTrack::fade(double x) const {
  if (spec_.fade_in_length_m <= 0) return 1.0;
  const double t = (x - spec_.fade_in_start_m) / spec_.fade_in_length_m;
  if (t <= 0) return 0.0;
  if (t >= 1) return 1.0;
  return 0.5 * (1.0 - std::cos(pi * t));
}

double RoughTrack::dfade(double x) const {
  if (spec_.fade_in_length_m <= 0) return 0.0;
  const double t = (x - spec_.fade_in_start_m) / spec_.fade_in_length_m;
  if (t <= 0 || t >= 1) return 0.0;
  return 0.5 * pi / spec_.fade_in_length_m * std::sin(pi * t);
}

std::string RoughTrack::describe() const {
  std::string fade = spec_.fade_in_length_m > 0
                         ? fmt::format(", fade-in (1-cos)/2 from x {} m over {} m", spec_.fade_in_start_m,
                                       spec_.fade_in_length_m)
                         : std::string(", no fade-in");
  if (t_x1_ > t_x0_) fade += fmt::format(", tabulated on [{:.6g}, {:.6g}] m (cubic Hermite, {:.3g} m)", t_x0_, t_x1_, t_dx_);
  return fmt::format(
      " + ISO 8608 class {} roughness: G_d(n0 = 0.1 cycle/m) = {:g} m^3 (ISO 8608 class means are used: "
      "geometric means of the class limits), G_d ~ n^-2, band {} .. {} cycle/m, {} waves, seed {}{}{}",
      spec_.iso_class, iso8608_gd_n0_m3(spec_.iso_class), spec_.n_min_cycle_m, spec_.n_max_cycle_m,
      spec_.n_waves, spec_.seed, fade, label_);
}

ProfilePtr add_track(ProfilePtr base, std::shared_ptr<const RoughTrack> track) {
  return std::make_shared<Rough>(std::move(base), std::move(track));
}

}  // namespace detail

double iso8608_gd_n0_m3(char iso_class) { return 16.0 * std::pow(4.0, class_index(iso_class)) * 1e-6; }

double iso8608_gd_m3(char iso_class, double n_cycle_m) {
  return iso8608_gd_n0_m3(iso_class) * std::pow(n_cycle_m / kN0, -2.0);
}

double iso8608_band_variance_m2(char iso_class, double n_min_cycle_m, double n_max_cycle_m) {
  // integral of G0 (n/n0)^-2 dn = G0 n0^2 (1/n_min - 1/n_max)
  return iso8608_gd_n0_m3(iso_class) * kN0 * kN0 * (1.0 / n_min_cycle_m - 1.0 / n_max_cycle_m);
}

double isotropic_coherence(double n_cycle_m, double track_spacing_m) {
  roadvib::detail::require_nonnegative(n_cycle_m, "n_cycle_m");
  roadvib::detail::require_nonnegative(track_spacing_m, "track_spacing_m");
  const double u = 2.0 * pi * n_cycle_m * track_spacing_m;
  if (u == 0.0) return 1.0;                     // u K_1(u) -> 1 as u -> 0
  if (u > 700.0) return 0.0;                    // K_1(u) ~ sqrt(pi/(2u)) e^-u underflows
  return u * std::cyl_bessel_k(1.0, u);         // gamma = u K_1(u), u = 2 pi n b
}

RoughnessTracks roughness_tracks_from(const std::string& text, bool three_d) {
  if (text == "auto") return three_d ? RoughnessTracks::two : RoughnessTracks::one;
  if (text == "one") return RoughnessTracks::one;
  if (text == "two") return RoughnessTracks::two;
  throw InputError("roughness_tracks", fmt::format("expected auto, one or two, got '{}'", text));
}

ProfilePtr add_roughness(ProfilePtr base, const RoughnessSpec& spec) {
  if (!base) throw InputError("profile", "no base profile given for the roughness");
  detail::validate_roughness(spec);
  if (spec.tracks == RoughnessTracks::two)
    throw InputError("roughness_tracks", "two coherent roughness tracks make a road (make_road), not one profile");
  std::mt19937_64 rng(spec.seed);
  return detail::add_track(std::move(base),
                           std::make_shared<detail::RoughTrack>(spec, detail::left_track_waves(spec, rng), ""));
}

}  // namespace roadvib::road
