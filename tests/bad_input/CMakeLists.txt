# The bad-input corpus: one row of corpus.tsv per case (program, arguments, input files, exit code, words of the
# message), each row its own CTest test. The programs not in this build are skipped.
set(bad_input_defs ROADVIB_BAD_INPUT_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus.tsv")
set(bad_input_deps "")
foreach(prog truck_over_bump ground_response postprocess validation sensitivity lamb mesh_ground)
  if(TARGET ${prog})
    list(APPEND bad_input_defs "ROADVIB_EXE_${prog}=\"$<TARGET_FILE:${prog}>\"")
    list(APPEND bad_input_deps ${prog})
  endif()
endforeach()
roadvib_add_gtest(test_bad_input_corpus SOURCES test_bad_input_corpus.cpp corpus_table.cpp LIBS roadvib_common
                  LABELS common)
target_compile_definitions(test_bad_input_corpus PRIVATE ${bad_input_defs})
if(bad_input_deps)
  add_dependencies(test_bad_input_corpus ${bad_input_deps})
endif()
# A changed table rebuilds the program, and so re-discovers its tests.
set_source_files_properties(test_bad_input_corpus.cpp PROPERTIES OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus.tsv)
# Interrupts: SIGINT and SIGTERM stop a long run cleanly (exit code, message, nothing left behind).
if(TARGET lamb)
  roadvib_add_gtest(test_interrupt SOURCES test_interrupt.cpp LIBS roadvib_common LABELS common)
  target_compile_definitions(test_interrupt PRIVATE "ROADVIB_EXE_lamb=\"$<TARGET_FILE:lamb>\"")
  add_dependencies(test_interrupt lamb)
  if(TARGET validation)
    target_compile_definitions(test_interrupt PRIVATE "ROADVIB_EXE_validation=\"$<TARGET_FILE:validation>\"")
    add_dependencies(test_interrupt validation)
  endif()
endif()
