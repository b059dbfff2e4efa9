// Post-processing of the ground step's receiver histories. Input: a Table in the
// receivers.csv layout (t_s, then per receiver NAME_ux_m, NAME_uy_m, NAME_uz_m, NAME_vx_m_s, NAME_vy_m_s,
// NAME_vz_m_s, NAME_ax_m_s2, ...): the FEM's own velocity columns are used, never differentiated
// displacement. Each velocity is high-passed (zero-phase Butterworth, paper section 4: removes the
// permanent displacement's drift), optionally low-passed, then PPV, peak vector sum, dominant frequency
// and KB_Fmax are evaluated.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "roadvib/common/csv.hpp"

namespace roadvib::post {

struct PostOptions {
  double highpass_hz = 1.0;  // 0: none
  int highpass_order = 4;
  double lowpass_hz = 0.0;   // 0: none
  int lowpass_order = 4;
  std::string file;          // for error messages
};

struct ReceiverResult {
  std::string name;
  std::optional<double> distance_m;    // from a name dNm / rNm (e.g. d8m, d-8m, r2.5m)
  std::vector<double> v_m_s[3];        // filtered vx, vy, vz
  double ppv_mm_s[3] = {0, 0, 0};      // per component
  double t_peak_component_s[3] = {0, 0, 0};
  double f_dominant_component_hz[3] = {0, 0, 0};
  double ppv_vector_mm_s = 0;
  double t_peak_s = 0;                 // time of the peak vector sum
  double dominant_frequency_hz = 0;    // zero-crossing frequency of the component with the largest PPV at its peak
  double kb_fmax = 0;                  // max over the three components of KB_Fmax (DIN 4150-2)
  bool zero_record = false;            // every velocity sample is zero (a warning says so)
};

struct PostResult {
  std::vector<double> t_s;
  double fs_hz = 0;
  std::vector<ReceiverResult> receivers;
  std::vector<std::string> warnings;  // e.g. a record shorter than 2 periods of the high-pass corner
};

/// Receiver names in column order (those with a NAME_vx_m_s column).
std::vector<std::string> receiver_names(const Table& t);

/// Distance from a receiver name "dNm" or "rNm" (N a decimal number; "d-Nm": -N, a receiver of the ground
/// step on the vehicle's +y side), else nullopt.
std::optional<double> distance_from_name(const std::string& name);

/// Processes every receiver. Throws InputError naming the file and the column (missing t_s or velocity
/// column, non-uniform time step with its line, too few samples, a corner at or above Nyquist).
PostResult process_receivers(const Table& t, const PostOptions& o);

}  // namespace roadvib::post
