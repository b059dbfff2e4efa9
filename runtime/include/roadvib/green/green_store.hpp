// The Green's functions' container: one HDF5 file per wheel track or pair of tracks (Debian's libhdf5, the C API), readable by
// any HDF5 tool (h5dump, h5py). Layout (format "roadvib-green-2"):
//   root attributes  format, roadvib_version, key_hash, key_text, track_y_m, patch_length_m, patch_width_m,
//                    order, dt_s, step_dt_s, lag0, x_max_m, duration_s, fmax_hz, pulse_f_pass_hz, pulse_f_stop_hz,
//                    pulse_ripple, pulse_half_length_s, units, description; twin_track_y_m on a paired entry only
//   /x_edges_m, /load_x_m, /x_m, /receiver_distance_m, /receiver_z_m, /lag_s   1D float64
//   /displacement_m_per_N, /velocity_m_s_per_N, /acceleration_m_s2_per_N   float32
//                    [load class][receiver][x][xyz][lag], chunked per class and receiver with HDF5's
//                    Fletcher-32 checksum (a corrupted file fails to read)
#pragma once

#include <filesystem>

#include "roadvib/green/track_green.hpp"

namespace roadvib::green {

/// Writes `g` to `file` atomically (a temporary file in the same folder, renamed at the end): a failure or
/// an interrupt leaves no partial file under that name. InputError(file, ...) when it cannot be written.
void write_track_green(const std::filesystem::path& file, const TrackGreen& g);

/// Reads a file written by write_track_green. InputError(file, ...) naming what is wrong when the file is
/// missing, not HDF5, not of format roadvib-green-2, has inconsistent dimensions or fails its checksum.
TrackGreen read_track_green(const std::filesystem::path& file);

/// The attributes and the 1D grids only (data left empty, n_t set): a cache lookup without reading the series.
TrackGreen read_track_green_header(const std::filesystem::path& file);

}  // namespace roadvib::green
