// The paper's ground model on the spectral-element box: horizontal soil layers over a
// half-space, and a layered road strip along x standing on the soil (z from 0 to the road thickness, as the
// mesher builds it); air beside the road is void. Frame of mesh/ground_mesh.hpp: z up, soil surface z = 0,
// x along the road with x = 0 at the obstacle, y = 0 the wheel path's centre line (the truck's axis), the
// road axis at y = road_axis_y_m, receivers along -y.
//
// Element sizes come from the resolution target: in x and y the top soil layer's shear wavelength at f_max
// over points_per_wavelength / N; in z each soil layer its own. The road's layers sit inside one or more
// elements through the road's thickness with the material of each GLL level (ElasticBox::LayeredElement):
// thin stiff layers would otherwise set a tiny explicit step. The road and soil share their GLL nodes
// (conforming), which makes the paper's road-soil tie exact.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "roadvib/ground/layer.hpp"
#include "roadvib/sem/elastic_box.hpp"

namespace roadvib::sem {

struct GroundModelSpec {
  std::vector<ground::Layer> soil;    ///< top first; the last is the half-space
  std::vector<ground::Layer> road;    ///< top first; empty: no road
  double road_width_m = 7.0;
  double road_axis_y_m = 1.75;
  double road_min_element_m = 0.3;    ///< road layers are grouped top-down into elements at least this thick
  double x_min_m = -20, x_max_m = 20, y_min_m = -30, y_max_m = 12, depth_m = 25;
  int order = 4;
  double fmax_hz = 50;
  double points_per_wavelength = 6;
  double size_m = 0;                  ///< 0: from the resolution target; else the element edge in x, y
  std::vector<double> x_breaks_m, y_breaks_m;  ///< extra grid lines
  /// When finite: along x, the elements between the absorbing layers are all exactly the inner element size
  /// long, with an edge at this x (a lattice); the inner range grows outward to whole elements, at least one
  /// on either side of the origin (the box's x extents move out by less than one element each, or by one
  /// where the origin lies on the inner range's end). Two models on the same lattice are then one discrete
  /// model shifted along x, which the Green's functions of an x-invariant road rely on; x_breaks_m is then
  /// not used. NaN: x_min..x_max split evenly between the breaks.
  double x_lattice_origin_m = std::numeric_limits<double>::quiet_NaN();
  /// Absorbing layer (ElasticBox::add_absorbing_layer) inside the box's x, y faces and its bottom, of this
  /// thickness (0: none), with elements growing to absorbing_growth times their inner size. The box's
  /// extents include the layer.
  double absorbing_layer_m = 0;
  double absorbing_amplitude = 0.1;
  double absorbing_growth = 3;
  AbsorbingLayer::Kind absorbing_kind = AbsorbingLayer::Kind::sponge;  ///< sponge | perfectly matched layer
  double pml_alpha_per_s = 0;  ///< the PML's frequency shift, 1/s (0: kPmlAlphaPerFmax f_max)
  double pml_kappa_max = kPmlKappaMax;  ///< the PML's real stretch at its outer faces
};

struct GroundModel {
  ElasticBox box;
  double road_top_z_m = 0;
  double road_y_min_m = 0, road_y_max_m = 0;
  std::vector<std::uint8_t> road_element;  ///< one flag per grid element: part of the road strip
  /// z of the top surface (road top on the road strip, 0 beside it) at y.
  double surface_z_m(double y_m) const;
};

/// Makes the exchange of this process's slab of a box of the given grid (a box split over processes).
using HaloFactory = std::function<std::shared_ptr<const Halo>(const BoxGrid& whole)>;

/// Validates the spec (InputError naming the item) and builds the model; with make_halo, this process's slab
/// of it (slab_partition.hpp: its box, element flags and road flags are the slab's; the halo keeps the whole grid).
GroundModel build_ground_model(const GroundModelSpec& spec, const HaloFactory& make_halo = nullptr);

}  // namespace roadvib::sem
