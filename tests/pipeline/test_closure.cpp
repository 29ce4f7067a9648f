// Closing the loop with a free spin on the paper case (issue 5's known defect): with
// frames.lead_deg = 25 the cheapest paths of ik's search drifted 60-90 deg in spin round the
// loop, the paths that close were dropped on the way, and ik failed "closing the loop ... joint
// 6 by 61 deg". The step is computed here from the dump's joints, the closing pair included.
#include "pipeline/run_cli.hpp"
#include "solepath/io/dump_readers.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

namespace solepath::test {
namespace {

TEST(IkClosure, PaperCaseWithA25DegLeadClosesTheLoop) {
  const auto out = scratch_dir("closure_lead25");
  const CliResult r = run_cli("run samples/paper_sole.stl -c samples/paper.yaml"
                              " --set frames.lead_deg=25 --dump -o '" + out.string() + "'",
                              "closure_lead25");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(read_file(out / "report.json"));
  for (int turns : report.at("ik").at("closing_turns").get<std::vector<int>>()) EXPECT_EQ(turns, 0);
  const io::CsvTable joints = io::read_csv(out / "debug/06_ik/joints.csv");
  // Every checked pose: the 146 rim points and the intermediate poses ik added (rim_i -1).
  const std::size_t n = joints.rows();
  std::size_t rim_points = 0;
  for (std::size_t i = 0; i < n; ++i) rim_points += joints.number(i, joints.column("rim_i")) >= 0;
  ASSERT_EQ(rim_points, 146u);
  double worst = 0, closing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 1; j <= 6; ++j) {
      const std::string column = "j" + std::to_string(j) + "_deg";
      const double a = joints.number(i, joints.column(column));
      const double b = joints.number((i + 1) % n, joints.column(column));
      // Plain difference: with no closing turns no joint comes back a whole turn away.
      const double step = std::abs(b - a);
      worst = std::max(worst, step);
      if (i + 1 == n) closing = std::max(closing, step);
    }
  }
  // ik.max_step_deg (10, the job's default) bounds every step between checked poses; the
  // closing one is like the rest.
  EXPECT_LE(worst, 10.0);
  EXPECT_LE(closing, 5.0);
  RecordProperty("max_joint_step_deg", std::to_string(worst));
  RecordProperty("closing_step_deg", std::to_string(closing));
}

}  // namespace
}  // namespace solepath::test
