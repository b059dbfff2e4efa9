# Ground step of the paper's model on the spectral-element box: superposition of the moving load, checkpoints,
# no drift under a standing load, patch test across the road-soil interface, no-road model = lamb's layered run,
# ground_response bad input; the ground stage's per-wheel loads (mirror symmetry, per-axle = per-wheel file,
# receivers on both sides); the 3D truck through both stages; the free surface of the snapshots.
roadvib_add_gtest(test_sem_ground_model SOURCES test_ground_model.cpp LIBS roadvib_sem LABELS sem)
roadvib_add_gtest(test_sem_surface_snapshot SOURCES test_surface_snapshot.cpp LIBS roadvib_sem LABELS sem)
# Checkpoints: a run stopped and resumed records bit for bit what an unstopped run records.
roadvib_add_gtest(test_sem_run_checkpoint SOURCES test_run_checkpoint.cpp LIBS roadvib_sem LABELS sem)
if(TARGET roadvib_stage_ground)
  roadvib_add_gtest(test_ground_stage_wheels SOURCES test_ground_stage_wheels.cpp LIBS roadvib_stage_ground LABELS sem)
  # The plausibility warnings of the forces and the receivers, before the run and in run.json.
  roadvib_add_gtest(test_ground_plausibility SOURCES test_ground_plausibility.cpp LIBS roadvib_stage_ground LABELS sem)
  # The 3D truck through both stages: mirror symmetry of the ground response, the one-sided pothole.
  roadvib_add_gtest(test_truck_3d_ground SOURCES test_truck_3d_ground.cpp
                    LIBS roadvib_stage_ground roadvib_stage_vehicle LABELS sem)
endif()
if(TARGET ground_response AND TARGET truck_over_bump)
  roadvib_add_gtest(test_ground_response_cli SOURCES test_ground_response_cli.cpp LIBS roadvib_common LABELS sem)
  target_compile_definitions(test_ground_response_cli PRIVATE GROUND_RESPONSE_EXE="$<TARGET_FILE:ground_response>"
                             TRUCK_EXE="$<TARGET_FILE:truck_over_bump>")
  add_dependencies(test_ground_response_cli ground_response truck_over_bump)
  # Kill and resume: a run killed part way and resumed writes the uninterrupted run's receivers.csv.
  roadvib_add_gtest(test_ground_resume_cli SOURCES test_ground_resume_cli.cpp LIBS roadvib_common LABELS sem)
  target_compile_definitions(test_ground_resume_cli PRIVATE GROUND_RESPONSE_EXE="$<TARGET_FILE:ground_response>"
                             TRUCK_EXE="$<TARGET_FILE:truck_over_bump>")
  add_dependencies(test_ground_resume_cli ground_response truck_over_bump)
endif()
# The surface snapshots read back by VTK (python3-vtk9, ROADVIB_VTK_PYTHON from tests/CMakeLists.txt).
if(TARGET ground_response AND TARGET truck_over_bump AND ROADVIB_VTK_PYTHON)
  find_package(nlohmann_json REQUIRED)
  roadvib_add_gtest(test_surface_snapshot_vtk SOURCES test_surface_snapshot_vtk.cpp
                    LIBS roadvib_common nlohmann_json::nlohmann_json LABELS sem)
  target_compile_definitions(test_surface_snapshot_vtk PRIVATE GROUND_RESPONSE_EXE="$<TARGET_FILE:ground_response>"
                             TRUCK_EXE="$<TARGET_FILE:truck_over_bump>" ROADVIB_VTK_PYTHON="${ROADVIB_VTK_PYTHON}")
  add_dependencies(test_surface_snapshot_vtk ground_response truck_over_bump)
endif()
