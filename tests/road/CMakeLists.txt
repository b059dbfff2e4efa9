# Road profile tests: closed forms, quadrature, CSV errors, ISO 8608 spectra (periodogram by FFTW), roads with
# two wheel tracks (lateral extent, per-track CSV, coherence of two roughness tracks).
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
roadvib_add_gtest(test_road
  SOURCES test_profiles.cpp test_csv_profile.cpp test_roughness.cpp test_profile_spec.cpp test_road_tracks.cpp
          test_roughness_tracks.cpp
  LIBS roadvib_road PkgConfig::FFTW3
  LABELS road)
