# Post-processing tests: signals with known answers for the filters, PPV and dominant
# frequency, spectra, third-octave levels, DIN 4150 values, the receiver-table driver and the CLI.
roadvib_add_gtest(test_post_filter SOURCES test_filter.cpp LIBS roadvib_post LABELS post)
roadvib_add_gtest(test_post_peak SOURCES test_peak.cpp LIBS roadvib_post LABELS post)
roadvib_add_gtest(test_post_spectrum SOURCES test_spectrum.cpp test_third_octave.cpp LIBS roadvib_post LABELS post)
roadvib_add_gtest(test_post_din4150 SOURCES test_din4150.cpp LIBS roadvib_post LABELS post)
roadvib_add_gtest(test_post_receivers SOURCES test_receivers.cpp LIBS roadvib_post LABELS post)
if(TARGET postprocess)
  roadvib_add_gtest(test_post_cli SOURCES test_postprocess_cli.cpp LIBS roadvib_common LABELS post)
  target_compile_definitions(test_post_cli PRIVATE POSTPROCESS_EXE="$<TARGET_FILE:postprocess>")
  add_dependencies(test_post_cli postprocess)
endif()
