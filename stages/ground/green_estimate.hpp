// The Green's-function route's estimate besides its impulse runs' stepping: the memory of the stored
// functions, the time of reading and writing the cache and of the convolution (green_route.cpp).
#pragma once

#include <cstddef>
#include <vector>

#include "roadvib/common/estimate.hpp"
#include "roadvib/green/convolution.hpp"
#include "roadvib/sem/contact_forces.hpp"

namespace roadvib::stages {

/// Steps of one impulse run (run_track_green): whole blocks of k steps of dt from the pulse's start,
/// half_length_s before its centre, to duration_s after it.
std::size_t green_run_steps(double dt_s, std::size_t k, double half_length_s, double duration_s);

/// The parts "functions" (memory: every entry's stored series, floats), "cache read" (the tracks cached,
/// all but `runs`), "cache write" (the `runs` computed) and "convolution" (green::convolution_seconds) for
/// the entries `tracks` (single or paired), each with `n_receivers` receivers on the grid `x_edges_m` of order `order`,
/// sampled every k steps of dt_s over duration_s after the pulse's centre; `n_samples` recorded per run.
Estimate green_estimate(const std::vector<double>& x_edges_m, int order, double dt_s, std::size_t k,
                        double half_length_s, double duration_s, const std::vector<green::TrackPlace>& tracks, std::size_t runs,
                        const sem::WheelForces& forces, const green::ConvolutionCase& cc, std::size_t n_receivers,
                        std::size_t n_samples);

}  // namespace roadvib::stages
