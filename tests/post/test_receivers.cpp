// The receiver-table driver: on a table in the receivers.csv layout whose velocities are a Hann burst plus a
// constant offset (the drift the paper's high-pass removes), the high-passed PPV is the burst's
// amplitude, the dominant frequency the burst's, the distance comes from the name (negative for "d-8m"),
// and KB_Fmax is that of the burst alone; without the high-pass the offset is in the PPV. Missing columns
// and a non-uniform time step are InputErrors naming the column and the file; a receiver whose velocity is
// zero throughout is named in a warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <fmt/format.h>

#include "roadvib/common/error.hpp"
#include "roadvib/post/din4150.hpp"
#include "roadvib/post/receivers.hpp"
#include "roadvib/post/tables.hpp"
#include "signals.hpp"

using namespace roadvib;
using namespace roadvib::post;
using namespace roadvib::post::test;

namespace {

const double fs = 500, a = 2e-3, f = 15, tc = 1.0, offset = 1e-3;

Table receivers_table(std::size_t n) {
  Table t;
  std::vector<double> ts(n), burst_v(n), zero(n, 0.0), with_offset(n);
  for (std::size_t i = 0; i < n; ++i) {
    ts[i] = static_cast<double>(i) / fs;
    burst_v[i] = burst(a, f, 6, tc, ts[i]);
    with_offset[i] = burst_v[i] + offset;
  }
  t.add_column("t_s", ts);
  for (const char* name : {"d4m", "r12.5m"}) {
    for (const char* q : {"ux_m", "uy_m", "uz_m"}) t.add_column(fmt::format("{}_{}", name, q), zero);
    t.add_column(fmt::format("{}_vx_m_s", name), zero);
    t.add_column(fmt::format("{}_vy_m_s", name), zero);
    t.add_column(fmt::format("{}_vz_m_s", name), with_offset);
    for (const char* q : {"ax_m_s2", "ay_m_s2", "az_m_s2"}) t.add_column(fmt::format("{}_{}", name, q), zero);
  }
  return t;
}

}  // namespace

TEST(PostReceivers, HighPassRemovesTheOffset) {
  const Table t = receivers_table(1500);
  PostOptions o;
  o.highpass_hz = 1.0;
  o.highpass_order = 4;
  const PostResult r = process_receivers(t, o);
  ASSERT_EQ(r.receivers.size(), 2u);
  EXPECT_EQ(r.receivers[0].name, "d4m");
  EXPECT_DOUBLE_EQ(*r.receivers[0].distance_m, 4.0);
  EXPECT_DOUBLE_EQ(*r.receivers[1].distance_m, 12.5);
  std::vector<double> burst_mm_s(t.rows());
  for (std::size_t i = 0; i < t.rows(); ++i) burst_mm_s[i] = 1e3 * burst(a, f, 6, tc, t.data[0][i]);
  for (const auto& rr : r.receivers) {
    // The burst's band (15 Hz +- 5 Hz) passes the 1 Hz high-pass with |H|^2 > 1 - 1e-5: 0.5 % is ample
    // and far below the 50 % the offset would add.
    EXPECT_NEAR(rr.ppv_mm_s[2], 1e3 * a, 5e-3 * 1e3 * a);
    EXPECT_NEAR(rr.ppv_vector_mm_s, rr.ppv_mm_s[2], 1e-12);
    EXPECT_NEAR(rr.t_peak_s, tc, 1.0 / fs);
    EXPECT_NEAR(rr.dominant_frequency_hz, f, 1e-2 * f);
    EXPECT_NEAR(rr.kb_fmax, kb_fmax(burst_mm_s, fs), 5e-3 * rr.kb_fmax);
    EXPECT_EQ(rr.ppv_mm_s[0], 0.0);
  }
  o.highpass_hz = 0;
  const PostResult raw = process_receivers(t, o);
  EXPECT_NEAR(raw.receivers[0].ppv_mm_s[2], 1e3 * (a + offset), 1e-9);
  // Output tables have one column per receiver and component after the frequency or time columns.
  EXPECT_EQ(velocity_table(r).columns.size(), 7u);
  EXPECT_EQ(spectra_table(r).columns.front(), "f_hz");
  const Table oct = third_octave_table(r);
  EXPECT_EQ(oct.columns[3], "d4m_L_vx_dB_re_1e-9_m_s");
}

TEST(PostReceivers, BadTablesNameTheColumnAndFile) {
  Table t = receivers_table(200);
  const auto drop = [&](const std::string& name) {
    Table u;
    for (std::size_t c = 0; c < t.columns.size(); ++c)
      if (t.columns[c] != name) u.add_column(t.columns[c], t.data[c]);
    return u;
  };
  PostOptions o;
  o.file = "receivers.csv";
  for (const char* missing : {"t_s", "r12.5m_vy_m_s"}) {
    try {
      process_receivers(drop(missing), o);
      FAIL() << missing;
    } catch (const InputError& e) {
      EXPECT_EQ(e.item(), missing);
      EXPECT_EQ(e.file(), "receivers.csv");
    }
  }
  t.data[0][100] += 0.3 / fs;
  t.row_lines.resize(t.rows());
  for (std::size_t i = 0; i < t.rows(); ++i) t.row_lines[i] = static_cast<int>(i) + 2;
  try {
    process_receivers(t, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "t_s");
    EXPECT_EQ(e.line(), 102);
  }
}

TEST(PostReceivers, DistanceFromTheName) {
  // The ground step names a receiver at distance d "d{d}m" (d < 0: on the vehicle's +y side), the
  // hemisphere route a radius "r{r}m"; anything else has no distance.
  EXPECT_DOUBLE_EQ(*distance_from_name("d8m"), 8.0);
  EXPECT_DOUBLE_EQ(*distance_from_name("d0m"), 0.0);
  EXPECT_DOUBLE_EQ(*distance_from_name("d-8m"), -8.0);
  EXPECT_DOUBLE_EQ(*distance_from_name("d-2.5m"), -2.5);
  EXPECT_DOUBLE_EQ(*distance_from_name("r12.5m"), 12.5);
  for (const char* name : {"r-2m", "d--8m", "d-m", "d8", "deep", "d8mm", "-d8m"})
    EXPECT_FALSE(distance_from_name(name).has_value()) << name;
}

TEST(PostReceivers, AZeroRecordIsNamedInAWarning) {
  Table t = receivers_table(1500);
  for (const char* q : {"vx_m_s", "vy_m_s", "vz_m_s"}) {
    auto& col = t.data[std::size_t(std::find(t.columns.begin(), t.columns.end(), fmt::format("r12.5m_{}", q)) -
                                   t.columns.begin())];
    std::fill(col.begin(), col.end(), 0.0);
  }
  PostOptions o;
  o.file = "zero.csv";
  const PostResult r = process_receivers(t, o);
  EXPECT_FALSE(r.receivers[0].zero_record);
  EXPECT_TRUE(r.receivers[1].zero_record);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("receiver r12.5m: its velocity is zero throughout the record (zero.csv)"), std::string::npos)
      << r.warnings[0];
}
