# Ground step of the paper's model on the spectral-element box: superposition of the moving load,
# no drift under a standing load, patch test across the road-soil interface, no-road model = lamb's layered run,
# ground_response bad input.
roadvib_add_gtest(test_sem_ground_model SOURCES test_ground_model.cpp LIBS roadvib_sem LABELS sem)
if(TARGET ground_response AND TARGET truck_over_bump)
  roadvib_add_gtest(test_ground_response_cli SOURCES test_ground_response_cli.cpp LIBS roadvib_common LABELS sem)
  target_compile_definitions(test_ground_response_cli PRIVATE GROUND_RESPONSE_EXE="$<TARGET_FILE:ground_response>"
                             TRUCK_EXE="$<TARGET_FILE:truck_over_bump>")
  add_dependencies(test_ground_response_cli ground_response truck_over_bump)
endif()
