# Moving tyre loads on the spectral-element box: reading contact_forces.csv, consistent
# nodal forces of contact patches (exact polynomial moments), time interpolation, load part, bad input.
roadvib_add_gtest(test_sem_contact_forces SOURCES test_contact_forces.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_patch_forces SOURCES test_patch_forces.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_moving_loads SOURCES test_moving_loads.cpp LIBS roadvib_sem LABELS sem)
