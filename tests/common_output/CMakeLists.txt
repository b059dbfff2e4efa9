# The staged output directory: a finished run replaces the previous run's files as a whole (its manifest),
# never removes what no manifest lists, and refuses to replace an input of the run.
roadvib_add_gtest(test_output_dir SOURCES test_output_dir.cpp LIBS roadvib_common LABELS common)
