// Wavefield snapshots of the spectral-element box for ParaView: every N steps the
// displacement and velocity on the GLL nodes, either of the free surface (quads between neighbouring GLL
// nodes) or of the whole model (hexahedra between neighbouring GLL nodes), as VTU files under
// DIR/snapshots/ and a PVD collection DIR/<name>.pvd with their times.
#pragma once

#include <string>

#include "roadvib/common/output_dir.hpp"
#include "roadvib/common/vtk_series.hpp"
#include "roadvib/sem/explicit_stepper.hpp"

namespace roadvib::sem {

class BoxSnapshots {
 public:
  enum class Part { surface, volume };
  /// every_steps = 0 disables the snapshots.
  BoxSnapshots(const ElasticBox& box, OutputDir& dir, Part part, int every_steps, std::string name = "surface");
  /// Call after each ExplicitStepper::step (writes the state u_n, v_n of time t - dt every N-th call).
  void record(const ExplicitStepper& s);
  /// Writes DIR/<name>.pvd (call once at the end; nothing if no snapshot was taken).
  void finish();
  std::size_t count() const { return series_.size(); }

 private:
  const ElasticBox& box_;
  OutputDir& dir_;
  Part part_;
  int every_;
  std::string name_;
  long calls_ = 0;
  std::vector<std::size_t> nodes_;  // grid nodes written
  std::vector<std::array<double, 3>> points_;
  vtk::Cells cells_;
  vtk::PvdSeries series_;
};

}  // namespace roadvib::sem
