# Curved spectral elements on the hexahedral hemisphere: the mesh (volume, sphere, conformity), the operator
# (against the brick kernel of the box on the core, symmetry, rigid modes), the dashpots' total, closed-domain
# energy, receivers, Lamb's problem against the closed form and the layered soil against its reference.
if(TARGET roadvib_curved_sem)
  roadvib_add_gtest(test_curved_sem_mesh SOURCES test_mesh.cpp LIBS roadvib_curved_sem LABELS curved_sem)
  roadvib_add_gtest(test_curved_sem_operator SOURCES test_operator.cpp LIBS roadvib_curved_sem LABELS curved_sem)
  roadvib_add_gtest(test_curved_sem_lamb SOURCES test_lamb.cpp LIBS roadvib_curved_sem roadvib_lamb_reference
                    roadvib_layered_reference LABELS curved_sem)
endif()
