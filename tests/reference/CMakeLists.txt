# Tests of the closed-form Lamb references and of the layered-soil reference (the libraries themselves:
# library.cmake, included from the top level).
roadvib_add_gtest(test_lamb_reference
  SOURCES test_lamb_reference.cpp test_lamb_ricker.cpp test_lamb_internals.cpp
  LIBS roadvib_lamb_reference
  LABELS reference)
roadvib_add_gtest(test_layered_reference
  SOURCES test_layered_reference.cpp test_layered_moving.cpp
  LIBS roadvib_layered_reference roadvib_lamb_reference Eigen3::Eigen
  LABELS reference)
target_include_directories(test_layered_reference PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
