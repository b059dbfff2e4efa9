// case_reference_markdown: the settings table and the stage schemas as Markdown.
#include "case_reference.hpp"

#include <sstream>

#include "run_case.hpp"
#ifdef ROADVIB_HAS_MESHER
#include "roadvib/mesh/mesh_io.hpp"
#endif
#include "stage_cases.hpp"

namespace roadvib::pipeline {

std::string case_reference_markdown() {
  std::ostringstream o;
  o << "# Case-file reference\n\n"
       "Generated from the stages' schemas by `case_reference` (`cmake --build --preset default --target "
       "case_reference_doc` rewrites this file; a test checks that it is current). Units are in the key names (SI).\n\n"
       "## The whole-run case (`validation --case`, `sensitivity --case`)\n\n"
       "Each scalar key is a key of one stage's schema (the last column) or of the pipeline itself. Structured keys: "
       "`[vehicle.parameters]` (model parameters by name, `truck_over_bump --list-params`), `[[road.layers]]` and "
       "`[[soil.layers]]` (`thickness_m` (`inf` for the soil's half-space), either `cs_m_s` and `cp_m_s` or `E_Pa` "
       "and `nu`, `rho_kg_m3`, soil `eta`; optional `name`), `receivers.distances_m` (an array of distances or a "
       "range string \"0:24\"), `[sensitivity]` (`sweep_speeds_km_h`, `[[sensitivity.scenarios]]` with `name`, "
       "`speed_km_h`, `obstacle = {...}`).\n\n"
       "Paths (type `path`): a relative path in a case file, whole-run or stage, is relative to the folder of that "
       "case file (`[output] dir` included); on the command line, to the working directory. The resolved cases a "
       "run writes (`resolved_case.toml`, each stage's `case.toml` / `resolved_case.toml`) hold absolute paths, so "
       "that `--case` on them reproduces the run from any working directory.\n\n";
  std::string section = "-";
  const char* stage_name[] = {"pipeline", "truck_over_bump", "ground_response", "postprocess"};
  for (const char* sec : {"", "vehicle", "obstacle", "road", "soil", "ground", "receivers", "post", "output"}) {
    if (*sec)
      o << "### [" << sec << "]\n\n";
    else
      o << "### top level\n\n";
    o << "| key | type | stage key | meaning |\n|---|---|---|---|\n";
    for (const auto& s : settings()) {
      if (s.section != sec) continue;
      const char* type = s.path                         ? "path"
                         : s.type == ValueType::number    ? "number"
                         : s.type == ValueType::integer ? "integer"
                         : s.type == ValueType::boolean ? "boolean"
                                                        : "string";
      o << "| `" << s.key << "` | " << type << " | ";
      if (s.stage == Stage::none)
        o << "(pipeline)";
      else
        o << stage_name[int(s.stage)] << " `" << s.stage_key << "`";
      o << " | " << s.help << " |\n";
    }
    o << "\n";
  }
  StageCases c;
  o << "## Stage programs (`PROGRAM --case FILE`: flat keys; every key is also `--KEY` on the command line)\n\n";
  for (Stage st : {Stage::vehicle, Stage::ground, Stage::post})
    o << "### " << stage_name[int(st)] << "\n\n" << c.schema(st).reference_markdown() << "\n";
#ifdef ROADVIB_HAS_MESHER
  mesh::GroundMeshSpec spec;
  Schema ms("mesh_ground", "mesh");
  mesh::mesh_schema(ms, spec);
  o << "### mesh_ground (keys in the case file's `[mesh]` table)\n\n" << ms.reference_markdown() << "\n";
#endif
  return o.str();
}

}  // namespace roadvib::pipeline
