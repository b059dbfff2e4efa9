# roadvib_add_program(NAME SOURCES a.cpp LIBS lib1 ...): an executable of examples/ or bench/, warnings on;
# roadvib_include_parts(): includes every <area>.cmake of the calling folder (each area lists its programs).
function(roadvib_add_program name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS})
  roadvib_warnings(${name})
endfunction()

macro(roadvib_include_parts)
  file(GLOB parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
  foreach(p ${parts})
    include(${p})
  endforeach()
endmacro()
