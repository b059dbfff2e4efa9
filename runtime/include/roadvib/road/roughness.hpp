// ISO 8608 random road roughness, addable to any profile, on one track or on two parallel tracks.
// Displacement PSD G_d(n) = G_d(n0) (n/n0)^-2, n0 = 0.1 cycle/m (ISO 8608:2016, eq. for w = 2).
// Class MEANS are used: G_d(n0) = 16 * 4^k * 1e-6 m^3 for classes A (k = 0) .. H (k = 7), i.e. the
// geometric means of the class limits of ISO 8608 table (A: 16e-6 is the table's stated mean).
// Synthesis (harmonic superposition, e.g. Tyan et al. 2009; Agostinacchio et al. 2014):
//   z(x) = sum_i sqrt(2 G_d(n_i) dn) cos(2 pi n_i x + phi_i),
// n_i = n_min + (i + 1/2) dn, dn = (n_max - n_min)/N, phi_i uniform on [0, 2 pi) from std::mt19937_64(seed)
// (top 53 bits of each draw, so identical on every platform).
//
// Two parallel tracks a distance b apart (left: wheels with y > 0, right: y < 0; vehicle frame, y to the left).
// Coherence model: the isotropic road surface (Dodds and Robson, "The description of road surface roughness",
// J. Sound Vib. 31(2), 1973; Kamash and Robson, "The application of isotropy in road surface modelling",
// J. Sound Vib., 1978): the surface is a homogeneous isotropic 2-D random field with spectrum S2(|kappa|), so
// that along a track and between tracks b apart (wave numbers k = 2 pi n, integrals over kappa in R)
//   G(k) = int S2(sqrt(k^2 + kappa^2)) dkappa,   G_LR(k, b) = int S2(sqrt(k^2 + kappa^2)) cos(kappa b) dkappa.
// ISO 8608's G ~ k^-2 is S2 ~ |kappa|^-3 (int (k^2 + kappa^2)^-3/2 dkappa = 2/k^2), and Basset's integral
// (DLMF 10.32.11 with nu = 1: int (k^2 + kappa^2)^-3/2 cos(kappa b) dkappa = 2 (b/k) K_1(k b)) gives the real,
// closed-form coherence
//   gamma(n, b) = G_LR / sqrt(G_L G_R) = u K_1(u),   u = 2 pi n b,   squared coherence gamma^2,
// K_1 the modified Bessel function of the second kind: gamma -> 1 as n b -> 0 (long waves reach both tracks),
// gamma = 0.50 at u = 1.25 (b = 2 m: n = 0.1 cycle/m), 0.12 at u = 3, and gamma ~ sqrt(pi u/2) e^-u for large u
// (short waves are independent between the tracks).
// It needs no parameter beyond the ISO 8608 spectrum; fits to measured track pairs ("Model of coherence function
// of road unevenness in parallel tracks for vehicle simulation": 3492 records) prefer parametric models
// (Ammon and Bormann), which this module does not offer.
// Construction (a phase-difference form of harmonic superposition): the left track is the single track above
// (the same waves for the same seed); the right track has the same n_i and amplitudes and the phases
//   psi_i = phi_i + s_i acos(gamma(n_i, b)),   s_i = +1 if the top bit of draw N + i (0-based) is set, else -1,
// so both tracks have the single track's deterministic amplitudes (the same auto-spectrum) and the
// expected cross-spectrum of wave i is a_i^2/2 E[exp(i s_i acos gamma_i)] = a_i^2/2 gamma_i (the random sign
// cancels the quadrature part): expected coherence gamma(n_i, b).
#pragma once

#include <cstdint>
#include <string>

#include "roadvib/road/profiles.hpp"

namespace roadvib::road {

/// One track: the same roughness under every wheel (planar models). Two: two coherent tracks (3D models).
enum class RoughnessTracks { one, two };

struct RoughnessSpec {
  char iso_class = 'A';                // 'A' .. 'H'
  std::uint64_t seed = 1;              // phases from std::mt19937_64(seed): deterministic across runs
  double n_min_cycle_m = 0.011;        // spatial band, cycles/m (default: ISO 8608's 0.011 .. 2.83)
  double n_max_cycle_m = 2.83;
  int n_waves = 200;                   // number of harmonics N
  double fade_in_start_m = 0.0;        // roughness is 0 before this x ...
  double fade_in_length_m = 0.0;       // ... and ramps up as (1 - cos)/2 over this length (0: no fade-in)
  // Optional speed-up: when table_x_max_m > table_x_min_m, the sum is precomputed on that range every
  // 1/(32 n_max) m (value and exact slope) and read by cubic Hermite interpolation (error below 4e-6 of
  // each wave's amplitude: (2 pi/32)^4/384); exact summation outside. 0, 0: always exact.
  double table_x_min_m = 0.0;
  double table_x_max_m = 0.0;
  // one: the same roughness under every wheel; two: left (y > 0) and right (y < 0) tracks with the isotropic
  // coherence, built by make_road (road_tracks.hpp) at its track spacing.
  RoughnessTracks tracks = RoughnessTracks::one;
};

/// "auto" (two for a 3D model, one for a planar one), "one" or "two"; else InputError("roughness_tracks").
RoughnessTracks roughness_tracks_from(const std::string& text, bool three_d);

/// G_d(n0) in m^3 for an ISO 8608 class (class mean). Throws InputError("iso_class") for others.
double iso8608_gd_n0_m3(char iso_class);
/// G_d(n) in m^3 for a class: G_d(n0) (n/n0)^-2 with n0 = 0.1 cycle/m.
double iso8608_gd_m3(char iso_class, double n_cycle_m);
/// Closed-form variance of the road height in the band: integral of G_d over [n_min, n_max]
/// = G_d(n0) n0^2 (1/n_min - 1/n_max), m^2.
double iso8608_band_variance_m2(char iso_class, double n_min_cycle_m, double n_max_cycle_m);

/// Coherence gamma(n, b) = u K_1(u), u = 2 pi n b, of the isotropic model between tracks b apart
/// (1 at u = 0). n, b >= 0, else InputError("n_cycle_m" / "track_spacing_m").
double isotropic_coherence(double n_cycle_m, double track_spacing_m);

/// base + ISO 8608 roughness, one track (validated: class, band 0 < n_min < n_max, n_waves >= 1, fade length
/// >= 0; tracks two: InputError("roughness_tracks"): two tracks make a road, see make_road).
ProfilePtr add_roughness(ProfilePtr base, const RoughnessSpec& spec);

}  // namespace roadvib::road
