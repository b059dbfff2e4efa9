# The `lamb` executable: bad input, a small run on each mesh, snapshots, the case file.
if(TARGET lamb)
  roadvib_add_gtest(test_lamb_cli SOURCES test_lamb_cli.cpp LIBS roadvib_common LABELS hemisphere)
  target_compile_definitions(test_lamb_cli PRIVATE LAMB_EXE="$<TARGET_FILE:lamb>")
  add_dependencies(test_lamb_cli lamb)
endif()
