# postprocess: receiver histories -> PPV, spectra, third-octave levels, DIN 4150 values (stages/post).
roadvib_add_example(postprocess SOURCES postprocess.cpp LIBS roadvib_stage_post)
