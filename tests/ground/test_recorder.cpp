// The receiver recorder of both routes: fields interpolated with the receivers' weights, state recorded
// as given, and receivers.csv with the column layout t_s, NAME_ux_m, ..., NAME_az_m_s2 and the numbers of
// write_csv.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "roadvib/ground/receivers.hpp"

using namespace roadvib;
using namespace roadvib::ground;

TEST(GroundRecorder, InterpolatesFieldsWithTheWeights) {
  // Two nodes, a receiver between them at 1/4 and one on node 1.
  ReceiverRecorder rec({{"a", {0, 0, 0}, {{0, 0.75}, {1, 0.25}}}, {"b", {1, 0, 0}, {{1, 1.0}}}});
  const double u[6] = {1, 2, 3, 5, 6, 7}, v[6] = {0, 0, 0, 4, 4, 4}, a[6] = {-1, -1, -1, 1, 1, 1};
  rec.record(0.5, u, v, a);
  ASSERT_EQ(rec.t_s().size(), 1u);
  EXPECT_DOUBLE_EQ(rec.series(0, 0)[0], 0.75 * 1 + 0.25 * 5);
  EXPECT_DOUBLE_EQ(rec.series(0, 2)[0], 0.75 * 3 + 0.25 * 7);
  EXPECT_DOUBLE_EQ(rec.series(0, 4)[0], 1.0);
  EXPECT_DOUBLE_EQ(rec.series(0, 8)[0], -0.5);
  EXPECT_DOUBLE_EQ(rec.series(1, 1)[0], 6);
  EXPECT_DOUBLE_EQ(rec.series(1, 6)[0], 1);
}

TEST(GroundRecorder, ReceiversCsvLayout) {
  ReceiverRecorder rec({{"r8m", {0, 8, 0}, {}}, {"deep", {0, 0, -2}, {}}});
  std::vector<double> state(2 * kReceiverComponents);
  for (std::size_t i = 0; i < state.size(); ++i) state[i] = 1e-6 * double(i) + 1.0 / 3.0;
  rec.record(0.0, state);
  rec.record(0.001, state);
  EXPECT_THROW(rec.record(0.002, std::vector<double>(3)), std::invalid_argument);
  const auto path = std::filesystem::temp_directory_path() / "roadvib_ground_recorder.csv";
  write_csv(path, rec.table());
  std::ifstream in(path);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(path);
  const std::string header =
      "t_s,r8m_ux_m,r8m_uy_m,r8m_uz_m,r8m_vx_m_s,r8m_vy_m_s,r8m_vz_m_s,r8m_ax_m_s2,r8m_ay_m_s2,r8m_az_m_s2,deep_ux_m,"
      "deep_uy_m,deep_uz_m,deep_vx_m_s,deep_vy_m_s,deep_vz_m_s,deep_ax_m_s2,deep_ay_m_s2,deep_az_m_s2\n";
  ASSERT_EQ(text.rfind(header, 0), 0u) << text;
  EXPECT_EQ(text.substr(header.size(), 30), "0,0.3333333333,0.3333343333,0.");
}
