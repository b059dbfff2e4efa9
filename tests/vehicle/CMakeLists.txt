# Vehicle-step tests: generated models integrated with force elements, against independent solutions.
set(libs roadvib_vehicle roadvib_model_registry)
roadvib_add_gtest(test_vehicle_static SOURCES test_vehicle_static.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_vehicle_modes SOURCES test_vehicle_modes.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_vehicle_bump SOURCES test_vehicle_bump.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_vehicle_energy SOURCES test_vehicle_energy.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_wheel_layout SOURCES test_wheel_layout.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_one_sided_road SOURCES test_one_sided_road.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_vehicle_cli SOURCES test_vehicle_cli.cpp LIBS ${libs} LABELS vehicle)
target_compile_definitions(test_vehicle_cli PRIVATE TRUCK_OVER_BUMP="$<TARGET_FILE:truck_over_bump>")
add_dependencies(test_vehicle_cli truck_over_bump)
# The shipped 3D models against hand-derived models (hand_models_3d.hpp: geometry and signs, static loads,
# modes, energy) and truck_3d against truck_2d.
roadvib_add_gtest(test_vehicle_3d_static SOURCES test_vehicle_3d_static.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_vehicle_3d_modes SOURCES test_vehicle_3d_modes.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_vehicle_3d_energy SOURCES test_vehicle_3d_energy.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_vehicle_3d_conventions SOURCES test_vehicle_3d_conventions.cpp LIBS ${libs} LABELS vehicle)
roadvib_add_gtest(test_truck_3d_vs_2d SOURCES test_truck_3d_vs_2d.cpp LIBS ${libs} LABELS vehicle)
