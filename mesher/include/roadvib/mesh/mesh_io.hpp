// Output of a GroundMesh: a VTK XML unstructured grid that ParaView opens, the JSON mesh report,
// and the schema of the mesher's inputs (the [mesh] section of a TOML case file, mesh_ground's options).
#pragma once

#include <filesystem>

#include "roadvib/common/schema.hpp"
#include "roadvib/mesh/ground_mesh.hpp"
#include "roadvib/mesh/mesh_estimate.hpp"
#include "roadvib/mesh/mesh_quality.hpp"

namespace roadvib::mesh {

/// VTK XML UnstructuredGrid (binary base64, UInt64 headers). Cell data: vtk_cell_type, region_id,
/// part_id (0 interior, 1 shell, 2 road), min_dihedral_deg, jacobian_ratio. Point data: requested_point
/// (1 on requested nodes), tied (1 on tied road-bottom nodes).
void write_vtu(const std::filesystem::path& path, const GroundMesh& m);

/// mesh_report.json: radius_m, n_nodes, n_elements (by type, total), volume_m3 (by region and total,
/// with the exact values), min_dihedral_deg, median_edge_m (by region), face and node sets, seconds,
/// peak_memory_mb, and (when given) the estimate made before meshing (its counts, memory and time).
void write_report_json(const std::filesystem::path& path, const GroundMesh& m, const MeshStats& s,
                       const MeshEstimate* estimate = nullptr);

/// The mesher's schema: every input of `spec` as a key of a case file's [mesh] table and an option of
/// mesh_ground.
void mesh_schema(Schema& s, GroundMeshSpec& spec);

/// Reads the [mesh] table of a TOML case file over `base` (the defaults). Unknown keys, wrong types:
/// InputError with file and line. A file without [mesh] gives `base`.
GroundMeshSpec read_mesh_spec(const std::filesystem::path& file, GroundMeshSpec base = {});

/// Exact volumes of the model's regions [m^3] (spherical segments of the soil layers, road boxes).
std::map<std::string, double> exact_volumes_m3(const GroundMeshSpec& resolved_spec);

}  // namespace roadvib::mesh
