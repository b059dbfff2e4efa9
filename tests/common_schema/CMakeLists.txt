# The schema of case keys (command line, stage TOML, table TOML, resolved case, equivalent command) and the
# program skeleton's exit codes.
roadvib_add_gtest(test_common_schema SOURCES test_schema.cpp LIBS roadvib_common CLI11::CLI11 LABELS common)
