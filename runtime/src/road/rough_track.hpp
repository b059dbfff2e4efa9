// One track of ISO 8608 roughness: the harmonic sum z(x) = sum_i a_i cos(k_i x + phi_i) with its fade-in and
// its optional table, shared by every profile that adds it to a base (the obstacle under a wheel, or the flat
// road beside a narrow obstacle), and the profile "base + roughness track". See roughness.hpp for the formulas.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "roadvib/road/roughness.hpp"

namespace roadvib::road::detail {

/// Wave numbers k_i = 2 pi n_i (rad/m), amplitudes a_i (m) and phases phi_i (rad) of a harmonic sum.
struct Waves {
  std::vector<double> k, amp, phi;
};

/// Checks a roughness spec (class, band, waves, fade-in, table range): InputError naming the field.
void validate_roughness(const RoughnessSpec& spec);

/// The waves of the single track (and of the left track of two): n_i = n_min + (i + 1/2) dn,
/// a_i = sqrt(2 G_d(n_i) dn), phi_i from the first N draws of std::mt19937_64(seed). `rng` is left after
/// those N draws, so that the right track's draws follow.
Waves left_track_waves(const RoughnessSpec& spec, std::mt19937_64& rng);

/// The right track's waves, a distance b from the left: the same k_i and a_i, phases
/// psi_i = phi_i + s_i acos(gamma(n_i, b)) with gamma the isotropic coherence and s_i = +-1 from the next N
/// draws of `rng` (top bit). See roughness.hpp for why this gives the stated coherence.
Waves right_track_waves(const Waves& left, double track_spacing_m, std::mt19937_64& rng);

class RoughTrack {
 public:
  /// `label`: appended to the description ("" for the single track).
  RoughTrack(const RoughnessSpec& spec, Waves waves, std::string label);
  /// Fade-in weight w(x) and its derivative.
  double fade(double x) const;
  double dfade(double x) const;
  /// The harmonic sum and its derivative (from the table inside its range, exact outside).
  double sum(double x) const { return in_table(x) ? table(x, 0) : exact_sum(x); }
  double dsum(double x) const { return in_table(x) ? table(x, 1) : exact_dsum(x); }
  /// " + ISO 8608 class ... seed S, fade-in ..., tabulated ..." (what follows the base's description).
  std::string describe() const;

 private:
  RoughnessSpec spec_;
  Waves w_;
  std::string label_;
  double t_x0_ = 0, t_x1_ = -1, t_dx_ = 0;  // table nodes t_x0_ + j t_dx_ (value and slope)
  std::vector<double> t_z_, t_m_;

  double exact_sum(double x) const;
  double exact_dsum(double x) const;
  bool in_table(double x) const { return x >= t_x0_ && x < t_x1_; }
  double table(double x, int d) const;
};

/// base + track (height, slope with the fade-in's product rule; extent and kinks of the base).
ProfilePtr add_track(ProfilePtr base, std::shared_ptr<const RoughTrack> track);

}  // namespace roadvib::road::detail
