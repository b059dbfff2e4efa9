# Curved spectral elements on the hexahedral hemisphere: the mesh (volume, sphere, conformity), the operator
# (against the brick kernel of the box on the core, symmetry, rigid modes), the dashpots' total, closed-domain
# energy, receivers, Lamb's problem against the closed form and the layered soil against its reference.
if(TARGET roadvib_curved_sem)
  roadvib_add_gtest(test_curved_sem_mesh SOURCES test_mesh.cpp LIBS roadvib_curved_sem LABELS curved_sem)
  roadvib_add_gtest(test_curved_sem_operator SOURCES test_operator.cpp LIBS roadvib_curved_sem LABELS curved_sem)
  roadvib_add_gtest(test_curved_sem_static_load SOURCES test_static_load.cpp LIBS roadvib_curved_sem LABELS curved_sem)
  roadvib_add_gtest(test_curved_sem_lamb SOURCES test_lamb.cpp LIBS roadvib_curved_sem roadvib_lamb_reference
                    roadvib_layered_reference LABELS curved_sem)
endif()
if(TARGET roadvib_curved_sem AND TARGET ground_response AND TARGET truck_over_bump AND TARGET mesh_ground)
  find_package(nlohmann_json REQUIRED)
  # mesh_ground --elements hexahedral and ground_response --mesh: a short run on the truck's forces, the local time
  # stepping of the road against a run without it, bad input naming --mesh and leaving nothing behind.
  roadvib_add_gtest(test_curved_sem_ground_cli SOURCES test_ground_cli.cpp LIBS roadvib_common nlohmann_json::nlohmann_json
                    LABELS curved_sem)
  target_compile_definitions(test_curved_sem_ground_cli PRIVATE GROUND_RESPONSE_EXE="$<TARGET_FILE:ground_response>"
                             TRUCK_EXE="$<TARGET_FILE:truck_over_bump>" MESH_GROUND_EXE="$<TARGET_FILE:mesh_ground>")
  add_dependencies(test_curved_sem_ground_cli ground_response truck_over_bump mesh_ground)
endif()
