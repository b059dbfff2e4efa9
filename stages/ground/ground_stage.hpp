// The ground stage as a library call (the spectral-element box route): its typed case, its schema (command
// line of ground_response, its TOML case, the whole-run case's [ground], [soil], [road], [receivers] and
// [output] keys) and the run: the vehicle step's tyre forces as moving pressures on the layered road over
// layered soil, the free-field response at the receivers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "layer_spec.hpp"
#include "roadvib/common/schema.hpp"
#include "roadvib/sem/elastic_box.hpp"

namespace roadvib::stages {

/// The track width of a per-axle contact_forces.csv when the case does not set one (representative).
inline constexpr double kDefaultTrackWidth_m = 2.0;

/// The border's defaults. A perfectly matched layer of 2.9 shear wavelengths (7.5 m in the validation soil at
/// 50 Hz: two elements across it) with a round-trip amplitude of 1e-4 meets 2 % against the layered
/// wavenumber-integration reference at 4-24 m with no margins; the sponge needs 7.5 wavelengths (its reflection
/// falls slowly with thickness) and a box without a layer, dashpots alone, needs margins.
inline constexpr double kPmlAutoWavelengths = 2.9, kSpongeAutoWavelengths = 7.5;
inline constexpr double kPmlAmplitude = 1e-4, kSpongeAmplitude = 0.1;
inline constexpr double kDashpotMargin_m = 8, kDashpotYMargin_m = 6;

struct GroundCase {
  std::string forces, mesh, out, receivers = "0:24", load = "total";
  std::vector<LayerSpec> soil = parse_soil_layers(
      "1.5,130,260,1800,0.06;2.5,180,360,1850,0.06;inf,250,500,1900,0.04", "soil");
  std::vector<LayerSpec> road = parse_road_layers("0.15,5e9,0.35,2300;0.30,3e8,0.35,2100;0.40,1.5e8,0.35,2000", "road");
  double duration = 0, fmax = 50, t_start = 0, lead_m = 6, ramp = 0.5, eta_f = 15, ppw = 6, size = 0, dt = 0;
  double receiver_x = 0, x_shift = 0, depth = 20;
  /// Box margins beyond the wheels' path along x and beyond the receivers and the road along y, m (unset: 0
  /// inside a perfectly matched layer, whose inner face reflects little, else kDashpotMargin_m and
  /// kDashpotYMargin_m; ground_border).
  std::optional<double> margin, y_margin;
  double patch_l = 0.20, patch_w = 0.25, road_width = 7.0, road_axis = 1.75;
  /// Track width of a per-axle contact_forces.csv (unset: kDefaultTrackWidth_m); an error with a per-wheel
  /// file, whose y_wheel{j}_m give each wheel's y.
  std::optional<double> track;
  double output_dt = 1e-3;
  int order = 5, snapshot_every = -1;
  bool springs = true, lts = true;
  std::string damping = "band-limited";
  double cutoff = 0;
  /// Absorbing layer outside the margins: "none", "auto" (kPmlAutoWavelengths shear wavelengths at f_max of
  /// the slowest soil layer for a perfectly matched layer, kSpongeAutoWavelengths for a sponge) or a thickness
  /// in m; its round-trip amplitude (unset: kPmlAmplitude, kSpongeAmplitude) and element growth
  /// (sem::GroundModelSpec).
  std::string absorbing_layer = "auto";
  std::optional<double> absorbing_amplitude;
  double absorbing_growth = 3;
  /// The layer's kind: "pml" (a perfectly matched layer, of frequency shift pml_alpha 1/s, 0:
  /// sem::kPmlAlphaPerFmax f_max) or "sponge" (mass-proportional damping).
  std::string absorbing_kind = "pml";
  double pml_alpha = 0, pml_kappa = sem::kPmlKappaMax;
  /// "direct": the moving-load run; "green": convolution of the forces with the Green's functions of the
  /// wheel tracks (the road and soil are invariant along x), computed once per ground and track and kept in
  /// green_cache (empty: green::default_cache_dir()).
  std::string method = "direct", green_cache, green_compute = "missing";
  double green_x_max = 0, green_duration = 0;  ///< 0: automatic (green_route.hpp)
  /// Checkpoints (ground_checkpoint.hpp): wall-clock seconds between them (0: none), the folder to resume
  /// from, the folder to write them to (empty: OUT.checkpoint beside the output folder).
  double checkpoint_every = 0;
  std::string resume, checkpoint_dir;
  /// Not a key: with resume, a folder holding only other runs' checkpoints is an error (false in a job of
  /// several runs, whose finished runs have removed theirs).
  bool resume_strict = true;
};

/// The box's border as `c` resolves it: the absorbing layer's thickness (auto: by its kind, in wavelengths of
/// the slowest soil layer of shear speed cs_min at f_max), whether it is a perfectly matched layer (kind pml
/// and a thickness > 0), its round-trip amplitude and the margins (unset: by the kind). InputError for a
/// thickness that is not a number >= 0, auto or none, or an unknown kind.
struct GroundBorder {
  double layer_m = 0, amplitude = 0, margin_m = 0, y_margin_m = 0;
  bool pml = false;
};
GroundBorder ground_border(const GroundCase& c, double cs_min_m_s);

/// Binds every key of the ground stage to `c`.
void ground_schema(Schema& s, GroundCase& c);

/// Receiver distances of "0,8,16" (a list) or "0:24" (every metre), m from the vehicle's centre line:
/// positive on the -y side (receiver at y = -d), negative on the +y side; -0 reads as 0. InputError naming
/// `item` for bad numbers, no receiver or a distance given twice.
std::vector<double> parse_distances(const std::string& text, const std::string& item);

/// The receivers.csv name of the receiver at distance d: "d8m", "d2.5m"; "d-8m" for the +y side.
std::string receiver_name(double distance_m);

/// Every check of `c` that needs no force file: the options' ranges, the layers' physics (Poisson's ratio in
/// [0, 0.5), Cp >= sqrt(2) Cs, positive densities and moduli), the receivers (a list without repeats, within a
/// model this machine can hold), the box depth below the soil's interfaces, the damping and the route's
/// options. InputError naming the option as ground_response writes it ("--fmax-hz", "--soil layer 2"; a
/// caller that set the key from a case file names it there: Schema::located). run_ground_stage calls it
/// first; the pipeline, before its first stage runs.
void check_ground_case(const GroundCase& c);

/// Runs the ground step and writes receivers.csv, surface.pvd + snapshots/, resolution.txt, case.toml and
/// run.json into c.out (staged: a failure leaves nothing behind). Each wheel of the force file loads its
/// own patch (sem::read_wheel_forces; per-axle files: two wheels per axle at -+ the track width / 2).
void run_ground_stage(const GroundCase& c);

}  // namespace roadvib::stages
