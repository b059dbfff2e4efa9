// Receivers and their recorder (see receivers.hpp).
#include "roadvib/ground/receivers.hpp"

#include <stdexcept>

namespace roadvib::ground {

std::array<double, 3> Receiver::interpolate(const double* field) const {
  std::array<double, 3> out{0, 0, 0};
  for (const auto& [node, w] : weights)
    for (std::size_t d = 0; d < 3; ++d) out[d] += w * field[3 * node + d];
  return out;
}

ReceiverRecorder::ReceiverRecorder(std::vector<Receiver> receivers)
    : receivers_(std::move(receivers)), data_(kReceiverComponents * receivers_.size()) {}

void ReceiverRecorder::record(double t_s, std::span<const double> state) {
  if (state.size() != data_.size()) throw std::invalid_argument("receiver recorder: 9 values per receiver expected");
  t_.push_back(t_s);
  for (std::size_t i = 0; i < state.size(); ++i) data_[i].push_back(state[i]);
}

void ReceiverRecorder::record(double t_s, const double* u, const double* v, const double* a) {
  t_.push_back(t_s);
  const double* fields[3] = {u, v, a};
  for (std::size_t r = 0; r < receivers_.size(); ++r)
    for (std::size_t q = 0; q < 3; ++q) {
      const auto x = receivers_[r].interpolate(fields[q]);
      for (std::size_t d = 0; d < 3; ++d) data_[kReceiverComponents * r + 3 * q + d].push_back(x[d]);
    }
}

void ReceiverRecorder::restore(std::vector<double> t_s, std::vector<std::vector<double>> data) {
  if (data.size() != data_.size()) throw std::invalid_argument("receiver recorder: 9 series per receiver expected");
  for (const auto& d : data)
    if (d.size() != t_s.size()) throw std::invalid_argument("receiver recorder: every series as long as the times");
  t_ = std::move(t_s), data_ = std::move(data);
}

Table ReceiverRecorder::table() const {
  static const char* suffix[kReceiverComponents] = {"ux_m",   "uy_m",   "uz_m",    "vx_m_s", "vy_m_s",
                                                    "vz_m_s", "ax_m_s2", "ay_m_s2", "az_m_s2"};
  Table t;
  t.add_column("t_s", t_);
  for (std::size_t r = 0; r < receivers_.size(); ++r)
    for (std::size_t c = 0; c < kReceiverComponents; ++c)
      t.add_column(receivers_[r].name + "_" + suffix[c], data_[kReceiverComponents * r + c]);
  return t;
}

}  // namespace roadvib::ground
