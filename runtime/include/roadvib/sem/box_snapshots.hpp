// Wavefield snapshots of the spectral-element box for ParaView: every N steps the displacement and velocity
// on the GLL nodes, either of the free surface or of the whole model (hexahedra between neighbouring GLL
// nodes), as VTU files under DIR/snapshots/ and a PVD collection DIR/<name>.pvd with their times.
//
// The free surface is the model's own, not a plane of the box: for each column of elements in x-y, the top
// face of its topmost non-void element (the road's top on the road strip, the soil surface z = 0 beside
// it), and the vertical faces where neighbouring columns end at different heights (the road's sides), all
// as quads between neighbouring GLL nodes. A box without void elements gives the plane of its top face.
// The box's outer faces (absorbing or symmetry planes) are not part of it.
//
// A box split into slabs over processes (slab_partition.hpp) writes one piece per rank: each rank's cells
// are those of the element columns it owns (so no cell is written twice; the points of a plane two slabs
// share are in both), rank 0 gathers the pieces and writes them as snapshots/<name>_K_pR.vtu with a
// snapshots/<name>_K.pvtu that ParaView reads as the whole grid, and the PVD lists the .pvtu files.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "roadvib/common/output_dir.hpp"
#include "roadvib/common/vtk_series.hpp"
#include "roadvib/sem/explicit_stepper.hpp"

namespace roadvib::sem {

class BoxSnapshots {
 public:
  enum class Part { surface, volume };
  /// every_steps = 0 disables the snapshots.
  BoxSnapshots(const ElasticBox& box, OutputDir& dir, Part part, int every_steps, std::string name = "surface")
      : BoxSnapshots(box, &dir, part, every_steps, std::move(name)) {}
  /// On a box split over processes, every rank constructs one (collective), dir only on rank 0 (null on the
  /// others: rank 0 writes every file).
  BoxSnapshots(const ElasticBox& box, OutputDir* dir, Part part, int every_steps, std::string name = "surface");
  /// Call after each ExplicitStepper::step (writes the state u_n, v_n of time t - dt every N-th call;
  /// collective on a split box).
  void record(const ExplicitStepper& s);
  /// Writes DIR/<name>.pvd (call once at the end; nothing if no snapshot was taken or dir is null).
  void finish();
  std::size_t count() const { return series_.size(); }
  /// The snapshots written so far (time, file relative to the output folder: the .vtu, or on a split box
  /// the .pvtu) and the calls to record(); the same on every rank.
  const std::vector<std::pair<double, std::string>>& written() const { return series_.entries(); }
  /// Every file of snapshot k of written(): the listed one, and on a split box its pieces.
  std::vector<std::string> files(std::size_t k) const;
  long calls() const { return calls_; }
  /// Continues a series whose files (`written`, already in the output folder) a checkpoint kept.
  void resume(long calls, const std::vector<std::pair<double, std::string>>& written);
  /// The grid nodes written (BoxGrid::node numbering, ascending), their coordinates and the cells on them.
  const std::vector<std::size_t>& nodes() const { return nodes_; }
  const std::vector<std::array<double, 3>>& points_m() const { return points_; }
  const vtk::Cells& cells() const { return cells_; }

 private:
  void build_surface();
  void build_volume();

  /// The file names of snapshot k: the listed one, and its pieces' (relative to the .pvtu's folder).
  std::string listed_file(std::size_t k) const;
  std::string piece_file(std::size_t k, int rank) const;

  const ElasticBox& box_;
  OutputDir* dir_;
  std::size_t first_column_ = 0;  // the first element column along x the snapshot covers (on a slab: owned)
  // On rank 0 of a split box: every rank's piece (points, cells).
  std::vector<std::pair<std::vector<std::array<double, 3>>, vtk::Cells>> pieces_;
  int every_;
  std::string name_;
  long calls_ = 0;
  std::vector<std::size_t> nodes_;  // grid nodes written
  std::vector<std::array<double, 3>> points_;
  vtk::Cells cells_;
  vtk::PvdSeries series_;
};

}  // namespace roadvib::sem
