// The reflection of the box's absorbing border for a surface wave, measured: a plane-strain slab of the
// spectral-element box (one element thick in y between two symmetry planes, so u_y = 0 and nothing varies
// along y) carries the surface wave of a vertical Ricker line load at x = 0 along +x, past a surface receiver,
// into the border (the absorbing layer and the dashpots behind it) and back. The same slab made so large that
// nothing returns within the record (no shear or surface wave; the P waves that reach its far dashpots meet
// them nearly head-on, where the dashpots are exact), with the same grid lines around the source and receiver,
// gives the clean record; the energy of the difference over that of the clean record is the energy the border
// returns. In two dimensions the surface wave does not spread, so the measure is not diluted by distance.
#pragma once

#include <vector>

#include "roadvib/ground/layer.hpp"
#include "roadvib/sem/elastic_box.hpp"

namespace roadvib::sem {

struct SurfaceWaveReflectionCase {
  std::vector<ground::Layer> layers;  ///< top first; the last is the half-space
  int order = 4;
  double size_m = 1;                  ///< element edge in x (and the slab's thickness in y); z per layer the same
  double f0_hz = 15;                  ///< Ricker centre frequency of the line load
  double growth = 3;                  ///< element growth through the absorbing layer
};

struct SurfaceWaveReflection {
  double returned_energy_fraction = 0;  ///< energy of (record - clean) over the clean record's, vx and vz
  double receiver_x_m = 0, border_x_m = 0, record_s = 0;
  std::size_t elements = 0, clean_elements = 0;
};

/// One result per border (an absorbing layer; thickness 0: the dashpots alone), all against one clean slab
/// sized for the thickest border.
std::vector<SurfaceWaveReflection> measure_surface_wave_reflection(const SurfaceWaveReflectionCase& c,
                                                                   const std::vector<AbsorbingLayer>& borders);

}  // namespace roadvib::sem
