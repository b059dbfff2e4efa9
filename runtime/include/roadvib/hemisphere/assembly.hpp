// Assembly of the ground step's linear system over a GroundMesh (paper section 3):
//   K  stiffness, M consistent mass, C = sum over regions r of beta_r K_r (paper eqs. 1-3) plus the
//   Lysmer-Kuhlemeyer (1969) dashpots of the infinite-element ring (traction -rho Cp v_n - rho Cs v_t on
//   the ring faces, with rho Cp, rho Cs of the region owning the face),
// all on the reduced unknowns of DofMap (ties eliminated, u = T u_r: K_r = T^T K T, etc.), built from the
// generated element kernels (fem/element_kernel.hpp). The sparsity is computed once from the connectivity and
// the element matrices are added in place (block_pattern.hpp); M and C keep only their nonzero entries.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "roadvib/fem/material.hpp"
#include "roadvib/hemisphere/dof_map.hpp"

namespace roadvib::hemisphere {

/// Materials by region name (GroundMesh::region_names).
using RegionMaterials = std::map<std::string, fem::Material>;

struct AssemblyOptions {
  bool ring_dashpots = true;  ///< add the Lysmer-Kuhlemeyer dashpots on mesh.ring.faces
  bool lumped_mass = true;    ///< also build M_lumped (diagonal mass for explicit stepping)
};

struct GroundSystem {
  SparseMatrix K, M, C;
  /// Lumped mass on the reduced unknowns (T^T m, one entry per unknown, positive), empty when not asked for:
  /// row sums for tet4, wedge6, hex8; HRZ diagonal scaling (Hinton, Rock & Zienkiewicz 1976,
  /// m_a = M_aa m_e / sum_b M_bb) for tet10 and wedge15, whose row sums are not positive; a tied node's mass
  /// goes to its masters by weight (tri3 ties) or by weight squared, normalised (tri6). All keep the mass.
  Eigen::VectorXd M_lumped;
  DofMap dofs;
  std::vector<double> region_volume_m3;  ///< per region id, from the element volumes
  std::size_t n_dashpot_faces = 0;
};

/// The material of every region id, in region order; InputError("material REGION") when one is missing.
std::vector<const fem::Material*> region_material_list(const mesh::GroundMesh& mesh, const RegionMaterials& mats);

/// Assembles K, M, C (and M_lumped). Throws InputError for a missing material, SolverError for an
/// inverted element (non-positive volume).
GroundSystem assemble_ground_system(const mesh::GroundMesh& mesh, const RegionMaterials& mats,
                                    const AssemblyOptions& options = {});

/// The Lysmer-Kuhlemeyer dashpot matrix (reduced unknowns) of a list of faces, each with the material of
/// the element owning it.
SparseMatrix assemble_face_dashpots(const mesh::GroundMesh& mesh, const DofMap& dofs,
                                    const std::vector<mesh::FaceRef>& faces,
                                    const std::vector<const fem::Material*>& region_material);

/// Consistent nodal forces (reduced unknowns) of a point force F_N at a mesh node.
Eigen::VectorXd point_force(const DofMap& dofs, std::size_t node, const std::array<double, 3>& F_N);

/// Consistent nodal forces (reduced unknowns) of a uniform traction t_Pa on a set of faces.
Eigen::VectorXd traction_load(const mesh::GroundMesh& mesh, const DofMap& dofs,
                              const std::vector<mesh::FaceRef>& faces, const std::array<double, 3>& t_Pa);

}  // namespace roadvib::hemisphere
