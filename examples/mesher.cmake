# Ground mesher example: mesh_ground --out DIR [--case FILE] [options].
if(TARGET roadvib_mesher)
  roadvib_add_example(mesh_ground SOURCES ${CMAKE_CURRENT_LIST_DIR}/mesh_ground.cpp
                      LIBS roadvib_mesher roadvib_common CLI11::CLI11 fmt::fmt)
endif()
