# VTK snapshot writer tests: XML structure via expat, exact round trips, errors, and (where a python3
# with VTK exists) the files read back by VTK's own readers.
find_package(EXPAT REQUIRED)

roadvib_add_gtest(test_common_vtk
  SOURCES test_vtu_format.cpp test_vtk_errors.cpp test_pvd.cpp
  LIBS roadvib_common EXPAT::EXPAT
  LABELS common)
# The read-back by VTK's own readers exists only where python3-vtk9 is installed (ROADVIB_VTK_PYTHON, found
# in tests/CMakeLists.txt; scripts/setup.sh installs it); without it these tests are not registered.
if(ROADVIB_VTK_PYTHON)
  roadvib_add_gtest(test_common_vtk_reader SOURCES test_vtk_reader.cpp LIBS roadvib_common LABELS common)
  target_compile_definitions(test_common_vtk_reader PRIVATE ROADVIB_VTK_PYTHON="${ROADVIB_VTK_PYTHON}")
endif()
