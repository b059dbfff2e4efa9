# Ground-step core tests (FEM): materials, CHOLMOD, time stepping.
roadvib_add_gtest(test_fem_newmark SOURCES test_newmark.cpp LIBS roadvib_fem LABELS fem)
roadvib_add_gtest(test_fem_material SOURCES test_material.cpp LIBS roadvib_fem LABELS fem)
roadvib_add_gtest(test_fem_stable_step SOURCES test_stable_step.cpp LIBS roadvib_fem LABELS fem)
roadvib_add_gtest(test_fem_central_difference SOURCES test_central_difference.cpp LIBS roadvib_fem LABELS fem)
roadvib_add_gtest(test_fem_largest_eigenvalue SOURCES test_largest_eigenvalue.cpp LIBS roadvib_fem LABELS fem)
