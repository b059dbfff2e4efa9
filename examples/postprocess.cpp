// postprocess: the post-processing stage of roadvib on its own. Reads the ground step's receivers.csv (t_s,
// then NAME_ux_m ... NAME_vx_m_s, NAME_vy_m_s, NAME_vz_m_s ... per receiver), high-passes the FEM velocities
// (zero-phase Butterworth, paper section 4), and writes PPV per component and vector sum with the dominant
// frequency and DIN 4150-2 KB_Fmax (ppv.csv), the filtered velocities, amplitude spectra, one-third-octave
// levels re 1e-9 m/s, and plots: PPV against distance beside the DIN 4150-3 guideline values (which are for
// foundations; the PPV here is free field). The stage itself (schema and run) is stages/post.
//
//   $ ./build/default/examples/postprocess --receivers results/lamb/receivers.csv --out results/post
#include "post_stage.hpp"
#include "roadvib/common/program.hpp"

int main(int argc, char** argv) {
  using namespace roadvib;
  return stage_program<stages::PostCase>("postprocess", "post",
      "roadvib postprocess: receiver histories (the ground step's receivers.csv) -> high-passed velocities,\n"
      "PPV per component and vector sum with the dominant frequency, DIN 4150-2 KB_Fmax, amplitude spectra,\n"
      "one-third-octave levels (re 1e-9 m/s) and plots with DIN 4150-3 guideline values beside the free-field PPV.",
      argc, argv, stages::post_schema, stages::run_post_stage);
}
