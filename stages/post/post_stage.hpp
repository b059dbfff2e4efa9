// The post-processing stage as a library call: its typed case, its schema (command line of postprocess, its
// TOML case, the whole-run case's [post] section) and the run that writes ppv.csv, the filtered velocities,
// spectra, one-third-octave levels and the plots.
#pragma once

#include <string>

#include "roadvib/common/schema.hpp"
#include "roadvib/post/receivers.hpp"

namespace roadvib::stages {

struct PostCase {
  std::string receivers, out, distances = "auto";
  post::PostOptions options;
  bool pad_pow2 = false;
};

/// Binds every key of the post-processing stage to `c`.
void post_schema(Schema& s, PostCase& c);

/// The checks of `c` that need no receiver histories: the files named, the filters' corners and orders (a
/// low-pass above the high-pass), the distances' form; with `max_fs_hz` (an upper bound of the histories'
/// sampling rate, known before they exist: the pipeline's), the corners below its Nyquist frequency.
/// InputError naming the option ("--highpass-hz"). run_post_stage calls it first.
void check_post_case(const PostCase& c, double max_fs_hz = 0);

/// Reads c.receivers and writes the results into c.out (everything is computed before the folder exists).
void run_post_stage(const PostCase& c);

}  // namespace roadvib::stages
