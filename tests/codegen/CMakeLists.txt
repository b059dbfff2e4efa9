# Tests of the symbolic generator and of the generated vehicle models.
# Generated equations against hand-derived ones (pendulum, quarter car), symbolic Jacobians against
# finite differences (trucks), static balance of the truck defaults.
roadvib_add_gtest(test_codegen_models
  SOURCES test_pendulum.cpp test_quarter_car.cpp test_truck_jacobians.cpp
  LIBS roadvib_model_pendulum roadvib_model_quarter_car roadvib_model_truck_2d roadvib_model_truck_3axle_2d
  LABELS codegen)

# The generator itself: printer rules, derivation identities, description errors.
roadvib_add_gtest(test_codegen_generator
  SOURCES test_printer.cpp test_derivation.cpp test_description_errors.cpp
  LIBS roadvib_codegen
  LABELS codegen)

# Regeneration is byte-identical (runs the built generators twice).
roadvib_add_gtest(test_codegen_regeneration
  SOURCES test_regeneration.cpp
  LABELS codegen)
target_compile_definitions(test_codegen_regeneration PRIVATE
  GEN_PENDULUM="$<TARGET_FILE:gen_pendulum>" GEN_QUARTER_CAR="$<TARGET_FILE:gen_quarter_car>"
  GEN_TRUCK_2D="$<TARGET_FILE:gen_truck_2d>" GEN_TRUCK_3AXLE_2D="$<TARGET_FILE:gen_truck_3axle_2d>"
  GENERATED_DIR="${ROADVIB_GENERATED_DIR}/roadvib/models")
add_dependencies(test_codegen_regeneration gen_pendulum gen_quarter_car gen_truck_2d gen_truck_3axle_2d models)
