// ground_response: the ground step of the paper's model. The truck's tyre forces of the vehicle step (a
// contact_forces.csv of truck_over_bump) move as tyre pressures over a layered road on layered soil; the
// free-field response is recorded every metre from the wheel path's centre line.
//
// Sample run (a quick 15 Hz resolution; the paper's 50 Hz is the default):
//   ./build/default/examples/truck_over_bump --out results/vehicle
//   ./build/default/examples/ground_response --forces results/vehicle/contact_forces.csv --fmax-hz 15 --out results/ground
//
// Model (runtime/sem): spectral elements of order 5 on a box inside a perfectly matched layer (its faces with
// dashpots and viscous springs), the road strip standing on the soil with its layers inside the road's
// elements, explicit leapfrog. Frame: x along
// the road (x = 0 at the obstacle: box x = file x + --x-shift-m), y = 0 the truck's axis, each wheel's patch
// at its own y (y_wheel{j}_m of the file; a per-axle file: two wheels per axle --track-width-m apart),
// receivers at (--receiver-x-m, -d, surface), a negative d on the +y side. Soil, road, patch and track data
// default to the representative values of the validation case (printed as such).
// Writes DIR/receivers.csv (t_s, then NAME_ux_m ... NAME_az_m_s2 per receiver d0m, d1m, ...; t_s in the force
// file's time), DIR/surface.pvd + DIR/snapshots/*.vtu, DIR/resolution.txt, DIR/case.toml, DIR/run.json.
// --method green: the same receivers.csv from the Green's functions of the wheel tracks (impulse runs per
// track and load class, cached in --green-cache DIR; stages/ground/green_route.hpp), no snapshots:
//   ./build/default/examples/ground_response --forces results/vehicle/contact_forces.csv --fmax-hz 15 --method green --out results/g
// Over MPI (a build with Open MPI): `mpirun -np N ground_response ... --method direct` splits the box into N
// slabs along x, one per rank (runtime sem/slab_partition.hpp); the receivers equal the one-process run's to
// rounding, rank 0 writes the outputs; each surface snapshot is a .pvtu over one .vtu piece per rank.
// The stage itself (schema and run) is stages/ground.
#include "ground_stage.hpp"
#include "process_ranks.hpp"
#include "roadvib/common/program.hpp"

int main(int argc, char** argv) {
  using namespace roadvib;
  stages::ProcessRanks ranks(argc, argv);  // MPI under mpirun (rank 0 reports for all)
  const int rc = stage_program<stages::GroundCase>("ground_response", "ground",
      "ground_response: the tyre forces of the vehicle step as moving pressures on a layered road over "
      "layered\nsoil (spectral elements, explicit); writes the free-field response at receivers every metre.",
      argc, argv, stages::ground_schema, stages::run_ground_stage);
  return ranks.finish("ground_response", rc);
}
