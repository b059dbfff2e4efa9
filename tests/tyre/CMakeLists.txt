# Tyre-road contact tests: closed forms (static deflection, step and ramp envelopes), equivalence on a
# flat road, finite-difference checks of the Jacobian entries, table accuracy, input errors, the models' range
# against a run (speed, obstacle height, steps).
roadvib_add_gtest(test_tyre
  SOURCES test_point_follower.cpp test_disc.cpp test_cam.cpp test_envelope.cpp test_tyre_input.cpp test_validity.cpp
  LIBS roadvib_tyre
  LABELS tyre)
