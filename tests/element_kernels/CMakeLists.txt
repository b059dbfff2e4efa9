# Tests of the generated finite element kernels (elements/kernels.cpp -> roadvib_element_kernels).
# Shape functions and quadrature; volume elements (stiffness, mass, volume, lumping, the hand-written
# Eigen loop as cross-check); face elements (areas, tractions, dashpots); the mass-lumped P2+ tetrahedron and prism
# (nodal rule, patch test, energy, a closed-form mode).
roadvib_add_gtest(test_element_kernels
  SOURCES test_shapes_quadrature.cpp test_volume_elements.cpp test_face_elements.cpp test_mass_lumped_elements.cpp
  LIBS roadvib_element_kernels Eigen3::Eigen
  LABELS fem)

# Regeneration is byte-identical (runs the built generator twice).
roadvib_add_gtest(test_element_kernels_regeneration SOURCES test_regeneration.cpp LABELS fem codegen)
target_compile_definitions(test_element_kernels_regeneration PRIVATE
  GEN_ELEMENT_KERNELS="$<TARGET_FILE:gen_element_kernels>" GENERATED_DIR="${ROADVIB_ELEMENT_KERNELS_DIR}")
add_dependencies(test_element_kernels_regeneration gen_element_kernels generate_element_kernels)

# The generator's own checks of element definitions.
roadvib_add_gtest(test_element_kernels_definitions SOURCES test_definition_errors.cpp LIBS roadvib_codegen_elements LABELS fem codegen)
