# The layer the two ground routes share: layer option text, receivers.csv, the resolution report.
roadvib_add_gtest(test_ground_layer_text SOURCES test_layer_text.cpp LIBS roadvib_ground LABELS ground)
roadvib_add_gtest(test_ground_recorder SOURCES test_recorder.cpp LIBS roadvib_ground LABELS ground)
roadvib_add_gtest(test_ground_resolution SOURCES test_resolution.cpp LIBS roadvib_ground LABELS ground)
