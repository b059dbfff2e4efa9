// read_contact_forces: the vehicle step's layout (as truck_over_bump writes it, with its extra Fx_axle and
// contact_axle columns) is read with the axles detected from the header; missing columns, no axle, times not
// strictly increasing, a single row and non-finite values are InputErrors naming the file, the column and
// (for values) the line. read_wheel_forces: per-wheel columns (x, y history, forces) take precedence over
// the per-axle ones; a per-axle file becomes two wheels per axle at -+track/2 with half the force each;
// the same errors name the wheel's column.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

#include "roadvib/common/error.hpp"
#include "roadvib/sem/contact_forces.hpp"

using namespace roadvib;
using namespace roadvib::sem;
namespace fs = std::filesystem;

namespace {

class ContactForcesFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("roadvib_sem_contact_forces_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  /// The InputError of reading `text` (fails the test when there is none), per axle or per wheel.
  InputError error_of(const std::string& text, bool wheels = false) {
    const fs::path p = write("bad.csv", text);
    try {
      if (wheels)
        read_wheel_forces(p, 2.0);
      else
        read_contact_forces(p);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), p.string()) << e.what();
      return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError("", "");
  }
  fs::path dir_;
};

const std::string kHeader =
    "t_s,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N,x_axle2_m,F_static_axle2_N,F_dynamic_axle2_N,"
    "F_axle2_N,Fx_axle1_N,contact_axle1,Fx_axle2_N,contact_axle2\n";

}  // namespace

TEST_F(ContactForcesFile, ReadsTheVehicleStepLayout) {
  const auto p = write("ok.csv", "# written by truck_over_bump\n" + kHeader +
                                     "0,-15,46608.9,0,46608.9,-19.3,72092.1,0,72092.1,-0,1,-0,1\n"
                                     "0.0005,-14.99,46608.9,-10,46598.9,-19.29,72092.1,5,72097.1,3,1,-2,1\n");
  const auto f = read_contact_forces(p);
  ASSERT_EQ(f.n_axles(), 2u);
  EXPECT_EQ(f.source, p.string());
  ASSERT_EQ(f.t_s.size(), 2u);
  EXPECT_DOUBLE_EQ(f.t_s[1], 0.0005);
  EXPECT_DOUBLE_EQ(f.axles[0].x_m[1], -14.99);
  EXPECT_DOUBLE_EQ(f.axles[0].F_dynamic_N[1], -10);
  EXPECT_DOUBLE_EQ(f.axles[1].F_static_N[0], 72092.1);
  EXPECT_DOUBLE_EQ(f.axles[1].F_N[1], 72097.1);
  EXPECT_EQ(f.row_lines[1], 4);
}

TEST_F(ContactForcesFile, MissingColumnOfAnAxle) {
  // Axle 2 present (F columns) but its position missing.
  const auto e = error_of("t_s,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N,F_static_axle2_N,"
                          "F_dynamic_axle2_N,F_axle2_N\n0,0,1,0,1,1,0,1\n0.1,0,1,0,1,1,0,1\n");
  EXPECT_EQ(e.item(), "x_axle2_m");
  // Axle 3 only announced by its Fx column: all four force columns of axle 3 are expected.
  const auto e3 = error_of("t_s,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N,Fx_axle3_N\n0,0,1,0,1,0\n");
  EXPECT_EQ(e3.item(), "x_axle2_m");
  EXPECT_EQ(error_of("t_s,x_axle1_m,F_static_axle1_N,F_axle1_N\n0,0,1,1\n0.1,0,1,1\n").item(), "F_dynamic_axle1_N");
}

TEST_F(ContactForcesFile, NoAxleOrNoTime) {
  EXPECT_EQ(error_of("t_s,z_m\n0,1\n0.1,2\n").item(), "x_axle1_m");
  EXPECT_EQ(error_of("time,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N\n0,0,1,0,1\n").item(), "t_s");
}

TEST_F(ContactForcesFile, TimesMustIncreaseStrictly) {
  const auto e = error_of("# comment\n" + kHeader + "0,0,1,0,1,0,1,0,1,0,1,0,1\n0.1,0,1,0,1,0,1,0,1,0,1,0,1\n"
                          "0.1,0,1,0,1,0,1,0,1,0,1,0,1\n");
  EXPECT_EQ(e.item(), "t_s");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(error_of(kHeader + "0,0,1,0,1,0,1,0,1,0,1,0,1\n").item(), "t_s") << "a single row is no history";
}

TEST_F(ContactForcesFile, ValuesMustBeFinite) {
  const auto e = error_of(kHeader + "0,0,1,0,1,0,1,0,1,0,1,0,1\n0.1,0,1,0,1,0,1,nan,1,0,1,0,1\n");
  EXPECT_EQ(e.item(), "F_dynamic_axle2_N");
  EXPECT_EQ(e.line(), 3);
}

namespace {

// Two axles, four wheels (front to rear, within an axle +y first), the per-axle sums beside them; wheel 1's y
// varies in time (a lateral motion), the axle columns of the second row hold a NaN the wheel reader ignores.
const std::string kWheelHeader =
    "t_s,x_axle1_m,F_static_axle1_N,F_dynamic_axle1_N,F_axle1_N,x_axle2_m,F_static_axle2_N,F_dynamic_axle2_N,F_axle2_N,"
    "x_wheel1_m,y_wheel1_m,F_static_wheel1_N,F_dynamic_wheel1_N,F_wheel1_N,Fx_wheel1_N,Fy_wheel1_N,contact_wheel1,"
    "x_wheel2_m,y_wheel2_m,F_static_wheel2_N,F_dynamic_wheel2_N,F_wheel2_N,Fx_wheel2_N,contact_wheel2,"
    "x_wheel3_m,y_wheel3_m,F_static_wheel3_N,F_dynamic_wheel3_N,F_wheel3_N,Fx_wheel3_N,contact_wheel3,"
    "x_wheel4_m,y_wheel4_m,F_static_wheel4_N,F_dynamic_wheel4_N,F_wheel4_N,Fx_wheel4_N,contact_wheel4\n";
const std::string kWheelRows =
    "0,-15,200,0,200,-19,400,0,400,-15,1.0,90,0,90,0,0,1,-15,-1.0,110,0,110,0,1,-19,0.95,210,0,210,0,1,-19,-0.95,190,0,190,0,1\n"
    "0.1,nan,200,5,205,-18,400,-4,396,-14,1.1,90,2,92,0,0,1,-14,-1.0,110,3,113,0,1,-18,0.95,210,-1,209,0,1,-18,-0.95,190,-3,187,0,1\n";

}  // namespace

TEST_F(ContactForcesFile, PerWheelColumnsTakePrecedence) {
  const auto p = write("wheels.csv", kWheelHeader + kWheelRows);
  const auto f = read_wheel_forces(p, 2.5);
  EXPECT_TRUE(f.per_wheel);
  ASSERT_EQ(f.n_wheels(), 4u);
  EXPECT_EQ(f.source, p.string());
  ASSERT_EQ(f.t_s.size(), 2u);
  EXPECT_DOUBLE_EQ(f.wheels[0].y_m[0], 1.0);
  EXPECT_DOUBLE_EQ(f.wheels[0].y_m[1], 1.1);  // the y history, per sample
  EXPECT_DOUBLE_EQ(f.wheels[1].y_m[1], -1.0);
  EXPECT_DOUBLE_EQ(f.wheels[0].x_m[1], -14);
  EXPECT_DOUBLE_EQ(f.wheels[2].F_static_N[0], 210);
  EXPECT_DOUBLE_EQ(f.wheels[3].F_dynamic_N[1], -3);
  EXPECT_DOUBLE_EQ(f.wheels[3].F_N[1], 187);
  for (const auto& w : f.wheels) EXPECT_EQ(w.axle, 0u);
  EXPECT_EQ(f.row_lines[1], 3);
  // The per-axle reader still reads the axle columns of the same file (and finds their NaN).
  EXPECT_EQ(error_of(kWheelHeader + kWheelRows).item(), "x_axle1_m");
}

TEST_F(ContactForcesFile, PerAxleFileBecomesTwoWheelsPerAxle) {
  const auto p = write("axles.csv", kHeader + "0,-15,46608.9,0,46608.9,-19.3,72092.1,0,72092.1,-0,1,-0,1\n"
                                              "0.0005,-14.99,46608.9,-10,46598.9,-19.29,72092.1,5,72097.1,3,1,-2,1\n");
  const auto a = read_contact_forces(p);
  const auto f = read_wheel_forces(p, 1.8);
  EXPECT_FALSE(f.per_wheel);
  EXPECT_DOUBLE_EQ(f.track_width_m, 1.8);
  ASSERT_EQ(f.n_wheels(), 4u);
  EXPECT_EQ(f.t_s, a.t_s);
  for (std::size_t j = 0; j < 4; ++j) {
    SCOPED_TRACE(::testing::Message() << "wheel " << j);
    const auto& w = f.wheels[j];
    const auto& ax = a.axles[j / 2];
    EXPECT_EQ(w.axle, j / 2 + 1);
    EXPECT_EQ(w.x_m, ax.x_m);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(w.y_m[i], j % 2 == 0 ? -0.9 : 0.9);  // per axle -track/2 first
      EXPECT_EQ(2 * w.F_N[i], ax.F_N[i]);           // halving is exact
      EXPECT_EQ(2 * w.F_static_N[i], ax.F_static_N[i]);
      EXPECT_EQ(2 * w.F_dynamic_N[i], ax.F_dynamic_N[i]);
    }
  }
}

TEST_F(ContactForcesFile, MissingColumnOfAWheel) {
  // Wheel 3's dynamic force missing.
  std::string header = kWheelHeader;
  header.replace(header.find("F_dynamic_wheel3_N"), std::string("F_dynamic_wheel3_N").size(), "F_dyn_wheel3_N");
  const auto e = error_of(header + kWheelRows, true);
  EXPECT_EQ(e.item(), "F_dynamic_wheel3_N");
  EXPECT_NE(std::string(e.what()).find("wheel 3 (of 4)"), std::string::npos) << e.what();
  // Wheel 2 only announced by its contact column: its x, y and forces are expected; wheel 1 lacks y.
  EXPECT_EQ(error_of("t_s,x_wheel1_m,y_wheel1_m,F_static_wheel1_N,F_dynamic_wheel1_N,F_wheel1_N,contact_wheel2\n"
                     "0,0,0,1,0,1,1\n0.1,0,0,1,0,1,1\n",
                     true)
                .item(),
            "x_wheel2_m");
  EXPECT_EQ(error_of("t_s,x_wheel1_m,F_static_wheel1_N,F_dynamic_wheel1_N,F_wheel1_N\n0,0,1,0,1\n0.1,0,1,0,1\n", true)
                .item(),
            "y_wheel1_m");
  EXPECT_EQ(error_of("t_s,z_m\n0,1\n0.1,2\n", true).item(), "x_axle1_m");  // neither wheels nor axles
}

TEST_F(ContactForcesFile, WheelValuesMustBeFiniteAndTimesIncrease) {
  std::string rows = kWheelRows;
  rows.replace(rows.find("-14,1.1"), 7, "-14,inf");
  const auto e = error_of(kWheelHeader + rows, true);
  EXPECT_EQ(e.item(), "y_wheel1_m");
  EXPECT_EQ(e.line(), 3);
  std::string back = kWheelRows;
  back.replace(back.find("0.1,nan"), 3, "0.0");
  const auto et = error_of("# a comment\n" + kWheelHeader + back, true);
  EXPECT_EQ(et.item(), "t_s");
  EXPECT_EQ(et.line(), 4);
}
