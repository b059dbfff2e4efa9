// case_reference_markdown: the settings table and the stage schemas as Markdown.
#include "case_reference.hpp"

#include <sstream>

#include "run_case.hpp"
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
       "`speed_km_h`, `obstacle = {...}`).\n\n";
  std::string section = "-";
  const char* stage_name[] = {"pipeline", "truck_over_bump", "ground_response", "postprocess"};
  for (const char* sec : {"", "vehicle", "obstacle", "road", "soil", "ground", "receivers", "post", "output"}) {
    o << "### " << (*sec ? "[" + std::string(sec) + "]" : std::string("top level")) << "\n\n";
    o << "| key | type | stage key | meaning |\n|---|---|---|---|\n";
    for (const auto& s : settings()) {
      if (s.section != sec) continue;
      const char* type = s.type == ValueType::number    ? "number"
                         : s.type == ValueType::integer ? "integer"
                         : s.type == ValueType::boolean ? "boolean"
                                                        : "string";
      o << "| `" << s.key << "` | " << type << " | "
        << (s.stage == Stage::none ? std::string("(pipeline)")
                                   : std::string(stage_name[int(s.stage)]) + " `" + s.stage_key + "`")
        << " | " << s.help << " |\n";
    }
    o << "\n";
  }
  StageCases c;
  o << "## Stage programs (`PROGRAM --case FILE`: flat keys; every key is also `--KEY` on the command line)\n\n";
  for (Stage st : {Stage::vehicle, Stage::ground, Stage::post})
    o << "### " << stage_name[int(st)] << "\n\n" << c.schema(st).reference_markdown() << "\n";
  return o.str();
}

}  // namespace roadvib::pipeline
