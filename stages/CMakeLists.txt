# The stages as libraries: each stage's typed case, its schema and its run function; the stage programs in
# examples/ and the whole-run pipeline call them. roadvib_pipeline: the whole-run case (validation, sensitivity).
if(TARGET roadvib_sem)
  find_package(nlohmann_json REQUIRED)
  file(GLOB pipeline_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp)
  add_library(roadvib_pipeline STATIC ${pipeline_srcs})
  target_include_directories(roadvib_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pipeline)
  target_link_libraries(roadvib_pipeline PUBLIC roadvib_common roadvib_post CLI11::CLI11 fmt::fmt
                        nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus)
  roadvib_warnings(roadvib_pipeline)
endif()
