// Robot program writers, the parts that need no trajectory: export options, program names,
// default formats, number formatting, and the configuration data of each vendor on poses whose
// answer follows by hand from the definitions (FORMATS.md, KSS 8 "Status/Turn", RAPID confdata).
#include "../../io/src/program_writers.hpp"
#include "solepath/io/programs.hpp"
#include "test_common.hpp"

#include <gtest/gtest.h>

#include <clocale>
#include <locale>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace solepath::io {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

kinematics::Joints joints_deg(std::array<double, 6> deg) {
  kinematics::Joints q{};
  for (std::size_t i = 0; i < 6; ++i) q[i] = deg[i] * kDeg;
  return q;
}

// OPW sets typed in from FORMATS.md (not read from the presets).
kinematics::Robot opw_robot(const char* name, const char* vendor, kinematics::OpwParameters opw,
                            kinematics::Joints offsets, std::array<int, 6> signs) {
  kinematics::Robot robot;
  robot.name = name;
  robot.vendor = vendor;
  robot.opw = opw;
  robot.offsets = offsets;
  robot.signs = signs;
  robot.lower.fill(-2 * std::numbers::pi);
  robot.upper.fill(2 * std::numbers::pi);
  robot.max_speed.fill(1);
  robot.max_accel.fill(1);
  return robot;
}

kinematics::Robot kr6() {
  return opw_robot("kuka_kr6_r700", "kuka", {25, -35, 0, 400, 315, 365, 80},
                   {0, -90 * kDeg, 0, 0, 0, 0}, {-1, 1, 1, -1, 1, -1});
}
kinematics::Robot irb2400() {
  return opw_robot("abb_irb2400", "abb", {100, -135, 0, 615, 705, 755, 85},
                   {0, 0, -90 * kDeg, 0, 0, 0}, {1, 1, 1, 1, 1, 1});
}
kinematics::Robot r2000ib() {
  return opw_robot("fanuc_r2000ib", "fanuc", {720, -225, 0, 600, 1075, 1280, 235},
                   {0, 0, -90 * kDeg, 0, 0, 0}, {1, 1, 1, 1, 1, 1});
}

// ---- options ----------------------------------------------------------------------------------

std::string invalid_message(const ExportOptions& options) {
  try {
    options.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ExportOptions, DefaultsAreValid) { EXPECT_NO_THROW(ExportOptions{}.validate()); }

TEST(ExportOptions, NamesTheFieldAndValue) {
  ExportOptions o;
  o.formats = {"krl", "vba"};
  EXPECT_NE(invalid_message(o).find("formats[1] = 'vba'"), std::string::npos) << invalid_message(o);
  o.formats = {"rapid", "rapid"};
  EXPECT_NE(invalid_message(o).find("listed twice"), std::string::npos);

  o = {};
  o.glue_output = -1;
  EXPECT_NE(invalid_message(o).find("glue_output = -1"), std::string::npos);
  o.gun_on_lead_ms = -5;
  o.glue_output = 1;
  EXPECT_NE(invalid_message(o).find("gun_on_lead_ms = -5"), std::string::npos);
  o = {};
  o.gun_off_lead_ms = -0.5;
  EXPECT_NE(invalid_message(o).find("gun_off_lead_ms = -0.5"), std::string::npos);
  o = {};
  o.blend_mm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(invalid_message(o).find("blend_mm = nan"), std::string::npos);
  o = {};
  o.name = "---";
  EXPECT_NE(invalid_message(o).find("name = '---': has no letter or digit"), std::string::npos)
      << invalid_message(o);
}

TEST(ExportOptions, OutputWithinWhatEachControllerAccepts) {
  ExportOptions o;
  o.formats = {"urscript"};
  o.glue_output = 7;  // URScript standard outputs are 0..7
  EXPECT_NO_THROW(o.validate());
  o.glue_output = 8;
  EXPECT_NE(invalid_message(o).find("urscript accepts outputs 0 to 7"), std::string::npos)
      << invalid_message(o);
  o.formats = {"krl"};
  o.glue_output = 0;  // $OUT[0] does not exist
  EXPECT_NE(invalid_message(o).find("glue_output = 0: krl"), std::string::npos);
  o.formats = {"fanuc"};
  EXPECT_FALSE(invalid_message(o).empty());
  o.formats = {"rapid"};
  EXPECT_NO_THROW(o.validate());
}

// ---- names and formats -----------------------------------------------------------------------

TEST(ProgramIdentifier, MakesOneValidNameForEveryLanguage) {
  EXPECT_EQ(program_identifier("paper-sole 2"), "paper_sole_2");
  EXPECT_EQ(program_identifier("paper_sole"), "paper_sole");
  EXPECT_EQ(program_identifier("  boot.scan  "), "boot_scan");
  EXPECT_EQ(program_identifier("2024 sole"), "p_2024_sole");            // letter first
  EXPECT_EQ(program_identifier("Sohle_\xC3\xBC" "ber"), "Sohle_ber");  // UTF-8 bytes go
  EXPECT_EQ(program_identifier("END"), "END_prog");                     // KRL keyword
  EXPECT_EQ(program_identifier("main"), "main_prog");                   // RAPID entry routine
  EXPECT_EQ(program_identifier("gun_on"), "gun_on_prog");               // the URScript thread
  EXPECT_EQ(program_identifier("XP12"), "XP12_prog");                   // a KRL target's name
  EXPECT_EQ(program_identifier("p7"), "p7_prog");                       // a RAPID target's name
  EXPECT_EQ(program_identifier("p7a"), "p7a");
  const std::string long_name = program_identifier("a_very_long_sole_scan_name_from_the_scanner");
  EXPECT_LE(long_name.size(), 24u);  // KRL's limit, the strictest
  EXPECT_EQ(long_name, "a_very_long_sole_scan_na");
}

TEST(ProgramIdentifier, ThrowsWhenNothingIsLeft) {
  EXPECT_THROW(program_identifier(""), std::invalid_argument);
  EXPECT_THROW(program_identifier("-- --"), std::invalid_argument);
  EXPECT_THROW(program_identifier("\xC3\xBC\xC3\xBC"), std::invalid_argument);
}

TEST(DefaultFormats, VendorsFormatOrAllFour) {
  kinematics::Robot robot = kr6();
  EXPECT_EQ(default_formats(robot), std::vector<std::string>{"krl"});
  robot.vendor = "abb";
  EXPECT_EQ(default_formats(robot), std::vector<std::string>{"rapid"});
  robot.vendor = "fanuc";
  EXPECT_EQ(default_formats(robot), std::vector<std::string>{"fanuc"});
  robot.vendor = "";
  const std::vector<std::string> all{"krl", "rapid", "urscript", "fanuc"};
  EXPECT_EQ(default_formats(robot), all);
  robot.vendor = "staubli";  // no VAL3 writer
  EXPECT_EQ(default_formats(robot), all);
}

// ---- number formatting ------------------------------------------------------------------------

// A locale with ',' as the decimal separator, as German or French Windows has, for the stream
// machinery; to_chars must not care.
struct CommaDecimals : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(NumberFormat, FixedDecimalsAndNoNegativeZero) {
  EXPECT_EQ(detail::fixed(1.23456, 3), "1.235");
  EXPECT_EQ(detail::fixed(-1.23449, 3), "-1.234");
  EXPECT_EQ(detail::fixed(1234567.5, 1), "1234567.5");  // no grouping, no exponent
  EXPECT_EQ(detail::fixed(1e-9, 4), "0.0000");
  EXPECT_EQ(detail::fixed(-1e-9, 4), "0.0000");
  EXPECT_EQ(detail::fixed(-0.0, 2), "0.00");
  EXPECT_EQ(detail::fixed(-20.0, 0), "-20");
  EXPECT_EQ(detail::degrees(std::numbers::pi / 2, 4), "90.0000");
  EXPECT_THROW(detail::fixed(std::numeric_limits<double>::infinity(), 3), std::runtime_error);
  EXPECT_THROW(detail::fixed(std::numeric_limits<double>::quiet_NaN(), 3), std::runtime_error);
}

TEST(NumberFormat, IndependentOfTheGlobalLocale) {
  const std::locale previous = std::locale::global(std::locale(std::locale::classic(), new CommaDecimals));
  // Proof that the locale is in force for anyone formatting with a stream.
  std::ostringstream probe;
  probe << 1.5;
  EXPECT_EQ(probe.str(), "1,5");
  EXPECT_EQ(detail::fixed(1234.5, 1), "1234.5");
  EXPECT_EQ(detail::fixed(-0.25, 3), "-0.250");
  std::locale::global(previous);
}

TEST(NumberFormat, AsciiOnlyInComments) {
  EXPECT_EQ(detail::ascii_text("Sohle \xC3\xBC\t1"), "Sohle ???1");
  EXPECT_EQ(detail::ascii_text("plain: 1-2_3"), "plain: 1-2_3");
}

// ---- configuration data, hand-worked ------------------------------------------------------------

// KR 6 R700 sixx at HOME {0, -90, 90, 0, 0, 0}: upper arm vertical, forearm forward, so the wrist
// centre is in front of axis 1 (basic area, bit 0 = 0); A3 = 90 deg is above phi = -psi3 =
// -atan2(-35, 365) = 5.48 deg (bit 1 = 1); A5 = 0 is not negative (bit 2 = 0): S = 'B010' = 2.
// Only A2 is negative: T = 'B000010' = 2.
// UR arms get the vendors' configuration bits from their configuration index; on OPW arms, where
// both exist, that rule must agree with the geometry at every pose away from the boundaries.
TEST(ArmGeometry, ConfigurationIndexRuleAgreesWithTheGeometryOnOpwArms) {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> angle(-170 * kDeg, 170 * kDeg);
  int compared = 0;
  for (const kinematics::Robot& robot : {kr6(), irb2400(), r2000ib()}) {
    for (int sample = 0; sample < 20000; ++sample) {
      kinematics::Joints q;
      for (double& v : q) v = angle(rng);
      const kinematics::SingularityDistance d = kinematics::singularity_distance(robot, q);
      if (d.wrist < 1 * kDeg || d.elbow < 1 * kDeg) continue;  // a boundary: either answer
      const detail::ArmGeometry by_geometry = detail::arm_geometry(robot, q);
      const detail::ArmGeometry by_index =
          detail::arm_geometry_of_configuration(kinematics::configuration_index(robot, q), q);
      ASSERT_EQ(by_index.wrist_behind_axis1, by_geometry.wrist_behind_axis1) << robot.name;
      ASSERT_EQ(by_index.wrist_behind_lower_arm, by_geometry.wrist_behind_lower_arm) << robot.name;
      ASSERT_EQ(by_index.axis5_negative, by_geometry.axis5_negative);
      ++compared;
    }
  }
  EXPECT_GT(compared, 40000);
}

TEST(KukaStatusTurn, HomePose) {
  const detail::KukaStatusTurn st = detail::kuka_status_turn(kr6(), joints_deg({0, -90, 90, 0, 0, 0}));
  EXPECT_EQ(st.status, 2);
  EXPECT_EQ(st.turn, 2);
}

// {30, -90, -20, 10, -30, -100}: upper arm vertical, forearm tilted 20 deg back past the
// upper arm's line, so the wrist centre's x in the A1 frame is a1 + k sin(-20 - 5.48 deg)
// = 25 - 366.7 * 0.430 = -133 mm: overhead (bit 0); A3 = -20 < phi (bit 1 = 0); A5 < 0 (bit 2):
// S = 1 + 4 = 5. T: A2, A3, A5, A6 negative = 2 + 4 + 16 + 32 = 54.
TEST(KukaStatusTurn, OverheadElbowBelowPhiWristNegative) {
  const detail::KukaStatusTurn st =
      detail::kuka_status_turn(kr6(), joints_deg({30, -90, -20, 10, -30, -100}));
  EXPECT_EQ(st.status, 5);
  EXPECT_EQ(st.turn, 54);
}

// A3 just above and just below phi = 5.48 deg flips bit 1 (the A3-A4 offset moves the switch
// point away from A3 = 0).
TEST(KukaStatusTurn, Bit1SwitchesAtPhi) {
  const double phi_deg = -std::atan2(-35.0, 365.0) / kDeg;
  EXPECT_NEAR(phi_deg, 5.4774, 1e-4);  // atan(35 / 365)
  EXPECT_EQ(detail::kuka_status_turn(kr6(), joints_deg({0, -90, phi_deg + 0.01, 0, 20, 0})).status, 2);
  EXPECT_EQ(detail::kuka_status_turn(kr6(), joints_deg({0, -90, phi_deg - 0.01, 0, 20, 0})).status, 0);
}

// IRB 2400 at zero: all quadrants 0; wrist centre in front of axis 1 and of the lower arm; axis 5
// not negative: [0, 0, 0, 0].
TEST(AbbConfdata, ZeroPose) {
  const detail::AbbConfiguration c = detail::abb_configuration(irb2400(), joints_deg({0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(c.cf1, 0);
  EXPECT_EQ(c.cf4, 0);
  EXPECT_EQ(c.cf6, 0);
  EXPECT_EQ(c.cfx, 0);
}

// {-100, 30, -85, 200, -40, -95}: quadrants floor(-100/90) = -2, floor(200/90) = 2,
// floor(-95/90) = -2. Model q3 = -85 + 90 = 5 deg, gamma = 5 + atan2(-135, 755) = -5.14 deg:
// the wrist centre is behind the lower arm (2); it is in front of axis 1 (100 + 705 sin 30 +
// 767 sin 24.9 > 0); axis 5 negative (1): cfx = 3.
TEST(AbbConfdata, QuadrantsAndWristBehindLowerArm) {
  const detail::AbbConfiguration c =
      detail::abb_configuration(irb2400(), joints_deg({-100, 30, -85, 200, -40, -95}));
  EXPECT_EQ(c.cf1, -2);
  EXPECT_EQ(c.cf4, 2);
  EXPECT_EQ(c.cf6, -2);
  EXPECT_EQ(c.cfx, 3);
}

// {0, -80, 0, 0, 0, 0}: lower arm tilted 80 deg back, upper arm level with it bent 80 deg
// forward: wrist centre at 100 - 705 sin 80 - 767 sin 0.14 = -596 mm, behind axis 1 (4).
TEST(AbbConfdata, WristBehindAxis1) {
  const detail::AbbConfiguration c = detail::abb_configuration(irb2400(), joints_deg({0, -80, 0, 0, 0, 0}));
  EXPECT_EQ(c.cf1, 0);
  EXPECT_EQ(c.cfx, 4);
}

// R-2000iB with the tool pointing down in front: J5 = -90 (flip), elbow up, front: 'F U T'.
TEST(FanucConfig, ToolDownInFront) {
  EXPECT_EQ(detail::fanuc_configuration(r2000ib(), joints_deg({0, 0, 0, 0, -90, 0})).text(),
            "F U T, 0, 0, 0");
}

// Turn numbers floor((angle + 180) / 360): J1 = 190 -> 1, J4 = -179 -> 0, J6 = -200 -> -1.
TEST(FanucConfig, TurnNumbers) {
  EXPECT_EQ(detail::fanuc_configuration(r2000ib(), joints_deg({190, 10, -5, -179, 45, -200})).text(),
            "N U T, 1, 0, -1");
  EXPECT_EQ(detail::fanuc_configuration(r2000ib(), joints_deg({180, 0, 0, 540, 10, -180})).text(),
            "N U T, 1, 2, 0");
}

// {0, -90, 0, 0, 0, 0}: upper arm level pointing back, forearm up: the wrist centre is at
// 720 - 1075 - 1280 tan... = -580 mm, behind J1 (B); facing it, the elbow (height 0) lies below
// the line from J2 (720, 0) to the wrist centre (-580, 1280): down (D).
TEST(FanucConfig, BehindJ1ElbowBelowTheLine) {
  EXPECT_EQ(detail::fanuc_configuration(r2000ib(), joints_deg({0, -90, 0, 0, 0, 0})).text(),
            "N D B, 0, 0, 0");
}

TEST(FanucJ3, ControllerConventionOnlyForFanuc) {
  const kinematics::Joints q = joints_deg({5, 20, -10, 1, 2, 3});
  const kinematics::Joints c = detail::fanuc_controller_joints(r2000ib(), q);
  EXPECT_NEAR(c[2], 10 * kDeg, 1e-15);  // J3 + J2
  for (std::size_t i : {0u, 1u, 3u, 4u, 5u}) EXPECT_EQ(c[i], q[i]);
  const kinematics::Joints same = detail::fanuc_controller_joints(irb2400(), q);
  EXPECT_EQ(same, q);
}

}  // namespace
}  // namespace solepath::io
