// Receivers of the spectral-element box at any coordinates: the field is interpolated with the element's
// tensor-product Lagrange basis on its GLL nodes (not the nearest node). The recorder and receivers.csv are
// the ground layer's (ground/receivers.hpp); here the state recorded after each step is that at the step's
// start t_n: u_n, the centred velocity (v_{n-1/2} + v_{n+1/2}) / 2 and the acceleration
// (v_{n+1/2} - v_{n-1/2}) / dt (the leapfrog's own, consistent with its update).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "roadvib/ground/receivers.hpp"
#include "roadvib/sem/explicit_stepper.hpp"

namespace roadvib::sem {

/// Locates a receiver; InputError("receiver NAME", ...) when it lies outside the box. On one process's slab of
/// a box (ElasticBox::halo) the receiver is located in the whole box and has weights (on the slab's nodes)
/// only on the rank that owns its element: the other ranks record zero, so that a sum over the ranks is exact.
ground::Receiver locate_receiver(const ElasticBox& box, std::string name, const std::array<double, 3>& p);
/// The same on a grid.
ground::Receiver locate_receiver(const BoxGrid& grid, const Gll& gll, std::string name, const std::array<double, 3>& p);

/// The state at the start of the step just taken at every receiver: state[9 r + c] (kReceiverComponents).
void step_state(const std::vector<ground::Receiver>& receivers, const ExplicitStepper& s, std::vector<double>& state);

/// Records the state at the start of the step just taken (call after each ExplicitStepper::step).
void record_step(ground::ReceiverRecorder& recorder, const ExplicitStepper& s);

}  // namespace roadvib::sem
