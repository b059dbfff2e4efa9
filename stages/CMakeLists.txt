# The stages as libraries, each its typed case, its schema and its run function: roadvib_stage_vehicle,
# roadvib_stage_ground (the spectral-element box route), roadvib_stage_post. The stage programs in examples/
# are thin wrappers over them; roadvib_pipeline (the whole-run case: validation, sensitivity) calls them in
# one process.
find_package(nlohmann_json REQUIRED)
function(roadvib_stage_library name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
  target_link_libraries(${name} PUBLIC roadvib_common fmt::fmt nlohmann_json::nlohmann_json ${ARGN})
  roadvib_warnings(${name})
endfunction()

roadvib_stage_library(roadvib_stage_vehicle vehicle roadvib_vehicle roadvib_model_registry)
roadvib_stage_library(roadvib_stage_post post roadvib_post)
if(TARGET roadvib_sem)
  roadvib_stage_library(roadvib_stage_ground ground roadvib_sem roadvib_green)
  if(TARGET roadvib_curved_sem)  # ground_response --mesh: the mesher's hexahedral hemisphere (hemisphere_route.hpp)
    target_link_libraries(roadvib_stage_ground PUBLIC roadvib_curved_sem)
    target_compile_definitions(roadvib_stage_ground PRIVATE ROADVIB_HAS_CURVED_SEM)
  endif()
  if(TARGET roadvib_mpi)  # the direct route split over MPI ranks (process_ranks.hpp)
    target_link_libraries(roadvib_stage_ground PUBLIC roadvib_mpi)
  endif()
  roadvib_stage_library(roadvib_pipeline pipeline roadvib_stage_vehicle roadvib_stage_ground roadvib_stage_post)
  target_link_libraries(roadvib_pipeline PRIVATE tomlplusplus::tomlplusplus)
  if(TARGET roadvib_mesher)  # the mesher's schema in the case-file reference
    target_link_libraries(roadvib_pipeline PRIVATE roadvib_mesher)
    target_compile_definitions(roadvib_pipeline PRIVATE ROADVIB_HAS_MESHER)
  endif()
endif()
