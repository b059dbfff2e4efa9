// The ground stage on the mesher's hexahedral hemisphere (ground_response --mesh DIR, DIR written by
// mesh_ground --elements hexahedral): curved spectral elements of --order on DIR/hex_mesh.json, the soil and
// road of the case on the mesh's layers, Lysmer-Kuhlemeyer dashpots and the viscous springs on the sphere, the
// tyre patches' consistent nodal loads on the core's top (the box's own load integration over the core's
// rectilinear grid), the same damping models, receivers.csv and run files as the box's moving-load run.
#pragma once

#include "ground_setup.hpp"

namespace roadvib::stages {

/// Writes receivers.csv, resolution.txt, case.toml and run.json into c.out. InputError("--mesh") when DIR holds
/// no hexahedral hemisphere, a quarter model, or layers or a road other than the case's.
void run_hemisphere_route(const GroundCase& c, const GroundSetup& s);

}  // namespace roadvib::stages
