# Spectral-element ground solver: GLL tables, the brick operator (patch test, mass, rigid modes),
# explicit stepping (energy, absorbing faces against a fixed border, plane-wave damping), the absorbing layer and
# the graded partition through it, the perfectly matched layer, the same results on any thread count, Lamb's problem, convergence on layered soil, the memory estimate.
roadvib_add_gtest(test_sem_gll SOURCES test_gll.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_operator SOURCES test_operator.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_stepping SOURCES test_stepping.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_plane_wave SOURCES test_plane_wave.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_lamb SOURCES test_lamb_box.cpp LIBS roadvib_sem roadvib_lamb_reference LABELS sem)
roadvib_add_gtest(test_sem_layered_convergence SOURCES test_layered_convergence.cpp LIBS roadvib_sem roadvib_layered_reference roadvib_lamb_reference LABELS sem)
roadvib_add_gtest(test_sem_local_time_stepping SOURCES test_local_time_stepping.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_absorbing_layer SOURCES test_absorbing_layer.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_perfectly_matched_layer SOURCES test_perfectly_matched_layer.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_box_memory SOURCES test_box_memory.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_thread_count SOURCES test_thread_count.cpp LIBS roadvib_sem LABELS sem)
