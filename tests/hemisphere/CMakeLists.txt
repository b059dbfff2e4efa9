# Ground-step tests: assembly (patch test, mass, dashpots; the mass-lumped P2+ system), receivers, closed-domain energy, absorbing
# ring against a fixed border, explicit point-load path, layered = homogeneous, a scaled-down Lamb problem
# (the slowest; its label ground_lamb also matches `ctest -L hemisphere`, skip it with -LE ground_lamb).
if(TARGET roadvib_mesher)
  roadvib_add_gtest(test_ground_assembly SOURCES test_assembly.cpp LIBS roadvib_hemisphere LABELS hemisphere)
  roadvib_add_gtest(test_ground_receivers SOURCES test_receivers.cpp LIBS roadvib_hemisphere LABELS hemisphere)
  roadvib_add_gtest(test_ground_energy SOURCES test_energy.cpp LIBS roadvib_hemisphere LABELS hemisphere)
  roadvib_add_gtest(test_ground_p2plus SOURCES test_p2plus_system.cpp LIBS roadvib_hemisphere LABELS hemisphere)
  roadvib_add_gtest(test_ground_absorbing SOURCES test_absorbing.cpp LIBS roadvib_hemisphere LABELS hemisphere)
  roadvib_add_gtest(test_ground_point_load_paths SOURCES test_point_load_paths.cpp
                    LIBS roadvib_hemisphere roadvib_lamb_reference LABELS hemisphere)
  roadvib_add_gtest(test_ground_lamb SOURCES test_lamb_scaled.cpp LIBS roadvib_hemisphere roadvib_lamb_reference
                    LABELS ground_lamb)
endif()
# Assembly timing (prints, not a test): ground_assembly_timing [radius_m] [size_m] [order].
if(TARGET roadvib_hemisphere)
  add_executable(ground_assembly_timing assembly_timing.cpp)
  target_link_libraries(ground_assembly_timing PRIVATE roadvib_hemisphere fmt::fmt)
  roadvib_warnings(ground_assembly_timing)
endif()
