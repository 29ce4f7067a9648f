// report.html: written by run --dump and by run --report, self-contained (no external resource),
// small, with every section; the views are drawn from the run's data (one point per path point,
// the start, the silhouette); a failed run still gets a page saying why. joint_margin against
// hand-computed values.
#include "pipeline/run_cli.hpp"

#include "../../pipeline/src/report_html.hpp"
#include "solepath/io/dump_readers.hpp"
#include "solepath/io/robot_file.hpp"

#include <nlohmann/json.hpp>

#include <regex>

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

/// The text of the element from `start` to the first `end` after it.
std::string between(const std::string& text, const std::string& start, const std::string& end) {
  const auto a = text.find(start);
  if (a == std::string::npos) return "";
  const auto b = text.find(end, a);
  return text.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

TEST(Report, PaperCasePageIsSelfContainedAndComplete) {
  const fs::path out = own_dir("report_paper");
  const CliResult r = cli("run samples/paper_sole.stl -c samples/paper.yaml --dump -o '" + out.string() + "'",
                              "report_paper");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = read_file(out / "report.html");
  ASSERT_FALSE(html.empty());
  EXPECT_LT(html.size(), 5u * 1024 * 1024);
  RecordProperty("report_html_bytes", std::to_string(html.size()));
  for (const char* id : {"summary", "warnings", "views", "view3d", "plots", "timings", "config", "view-top",
                         "view-side", "view3d-canvas", "plot-joints", "plot-joint-speed", "plot-tcp-speed",
                         "plot-tracking-position", "plot-tracking-orientation", "plot-margin", "solepath-data"}) {
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  }
  // Nothing to fetch: no src or href but in-page anchors and data: URLs; the only URL is the SVG
  // namespace; a CSP that refuses anything else.
  const std::regex reference(R"re((src|href)\s*=\s*"([^"]*)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), reference); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[2];
    EXPECT_TRUE(target.rfind("#", 0) == 0 || target.rfind("data:", 0) == 0) << (*it)[0];
  }
  std::string rest = html;
  for (std::size_t at; (at = rest.find("http://www.w3.org/2000/svg")) != std::string::npos;) rest.erase(at, 26);
  EXPECT_EQ(rest.find("http:"), std::string::npos);
  EXPECT_EQ(rest.find("https:"), std::string::npos);
  EXPECT_EQ(rest.find("//cdn"), std::string::npos);
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src 'none'"), std::string::npos);

  // One circle per path point in each view, the start marked in both, the mesh's silhouette drawn.
  const Json report = Json::parse(read_file(out / "report.json"));
  const std::size_t points = report["path"]["points"].get<std::size_t>();
  const std::string top = between(html, "id=\"view-top\"", "</svg>");
  const std::string side = between(html, "id=\"view-side\"", "</svg>");
  EXPECT_EQ(count(between(top, "class=\"points\"", "</g>"), "<circle"), points);
  EXPECT_EQ(count(between(side, "class=\"points\"", "</g>"), "<circle"), points);
  for (const std::string* view : {&top, &side}) {
    EXPECT_EQ(count(*view, "class=\"start\""), 1u);
    EXPECT_EQ(count(*view, "class=\"direction\""), 1u);
    EXPECT_GT(between(*view, "class=\"silhouette\"", "/>").size(), 200u);
  }
  EXPECT_EQ(count(top, "class=\"outline\""), 1u);
  EXPECT_EQ(count(top, "class=\"inset\""), 1u);
  // The summary table shows report.json's numbers; the config section the effective config.
  EXPECT_NE(html.find("<caption>rim</caption>"), std::string::npos);
  EXPECT_NE(html.find("&quot;inset_mm&quot;: 5.0"), std::string::npos);
  for (const char* stage : {"import", "extract_rim", "ik", "simulate", "export"}) {
    EXPECT_NE(between(html, "id=\"timings\"", "</section>").find(std::string("<td>") + stage + "</td>"),
              std::string::npos)
        << stage;
  }
}

TEST(Report, ReportFlagDrawsTheSameViewsWithoutDumps) {
  const fs::path dumped = own_dir("report_dumped"), alone = own_dir("report_alone");
  ASSERT_EQ(cli("run samples/paper_sole.stl -c samples/paper.yaml --dump -o '" + dumped.string() + "'",
                    "report_dumped").code,
            0);
  const CliResult r = cli("run samples/paper_sole.stl -c samples/paper.yaml --report -o '" + alone.string() + "'",
                              "report_alone");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(alone / "debug"));
  const std::string a = read_file(dumped / "report.html"), b = read_file(alone / "report.html");
  // Everything but the timings is the same page.
  for (const char* section : {"id=\"views\"", "id=\"plots\"", "id=\"config\"", "id=\"solepath-data\""}) {
    const std::string sa = between(a, section, "</section>"), sb = between(b, section, "</section>");
    EXPECT_FALSE(sa.empty()) << section;
    EXPECT_TRUE(sa == sb) << section << " differs between --dump and --report";
  }
  // Without either flag there is no page (and none left from an earlier run).
  ASSERT_EQ(cli("run samples/paper_sole.stl -c samples/paper.yaml -o '" + alone.string() + "'",
                    "report_none").code,
            0);
  EXPECT_FALSE(fs::exists(alone / "report.html"));
}

TEST(Report, FailedRunPageSaysWhyAndShowsWhatItHas) {
  const fs::path out = own_dir("report_failed");
  const CliResult r = cli("run samples/paper_sole.stl -c samples/paper.yaml --report --set "
                              "'cell.part_pose=[3000, 0, 0, 0, 0, 0]' -o '" + out.string() + "'",
                              "report_failed");
  ASSERT_EQ(r.code, 4) << r.err;
  const std::string html = read_file(out / "report.html");
  ASSERT_FALSE(html.empty());
  const Json report = Json::parse(read_file(out / "report.json"));
  const std::string error = report["error"].get<std::string>();
  EXPECT_NE(html.find("failed: "), std::string::npos);
  // The error as the page prints it (HTML-escaped), and the path that was made before ik failed.
  std::string escaped;
  for (char c : error) {
    switch (c) {
      case '"': escaped += "&quot;"; break;
      case '\'': escaped += "&#39;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '&': escaped += "&amp;"; break;
      default: escaped += c;
    }
  }
  EXPECT_NE(html.find(escaped), std::string::npos) << error;
  EXPECT_EQ(count(between(between(html, "id=\"view-top\"", "</svg>"), "class=\"points\"", "</g>"), "<circle"),
            report["path"]["points"].get<std::size_t>());
  EXPECT_NE(html.find("did not get to a trajectory"), std::string::npos);
}

TEST(Report, JointMarginAgainstHandValues) {
  const kinematics::Robot robot = io::load_robot("paper2014");
  constexpr double kPi = std::numbers::pi;
  // Robot joint for an OPW model joint: robot = (model + offset) * sign (robot.hpp).
  auto robot_joint = [&](int j, double model) { return (model + robot.offsets[j]) * robot.signs[j]; };
  auto limit_part = [&](int j, double value) {
    return 2 * std::min(value - robot.lower[j], robot.upper[j] - value) / (robot.upper[j] - robot.lower[j]);
  };
  // The elbow at 90 deg from stretched: OPW gamma = q3 + atan2(a2, c3) = pi / 2 (robot.hpp).
  const double elbow_90 = robot_joint(2, kPi / 2 - std::atan2(robot.opw.a2, robot.opw.c3));

  // Mid-range joints but J3 with the elbow at 90 deg and J5 with the wrist at 90 deg.
  kinematics::Joints q{};
  for (int j = 0; j < 6; ++j) q[j] = 0.5 * (robot.lower[j] + robot.upper[j]);
  q[2] = elbow_90;
  q[4] = robot_joint(4, kPi / 2);
  pipeline::JointMargin m = pipeline::joint_margin(robot, q);
  EXPECT_NEAR(m.elbow, 1, tol::exact_zero);
  EXPECT_NEAR(m.wrist, 1, tol::exact_zero);
  const double expected_limit = std::min(limit_part(2, q[2]), limit_part(4, q[4]));
  EXPECT_NEAR(m.limit, expected_limit, tol::exact_zero);
  EXPECT_EQ(m.joint, limit_part(2, q[2]) < limit_part(4, q[4]) ? 2 : 4);
  EXPECT_NEAR(m.margin, expected_limit, tol::exact_zero);

  // J2 a tenth of its range above its lower limit: limit part 0.2, at J2, and the margin.
  kinematics::Joints low = q;
  low[1] = robot.lower[1] + 0.1 * (robot.upper[1] - robot.lower[1]);
  ASSERT_GT(expected_limit, 0.2);
  m = pipeline::joint_margin(robot, low);
  EXPECT_NEAR(m.limit, 0.2, tol::exact_zero);
  EXPECT_EQ(m.joint, 1);
  EXPECT_NEAR(m.margin, 0.2, tol::exact_zero);

  // The wrist 18 deg from straight: wrist part 0.2; straight: 0 (singular).
  for (const auto& [degrees, expected] : {std::pair{18.0, 0.2}, std::pair{-18.0, 0.2}, std::pair{0.0, 0.0}}) {
    kinematics::Joints w = q;
    w[4] = robot_joint(4, degrees * kPi / 180);
    m = pipeline::joint_margin(robot, w);
    EXPECT_NEAR(m.wrist, expected, tol::exact_zero) << degrees;
    EXPECT_NEAR(m.margin, std::min({m.limit, m.wrist, m.elbow}), tol::exact_zero) << degrees;
  }
  // The arm stretched (gamma = 0): elbow 0.
  kinematics::Joints stretched = q;
  stretched[2] = robot_joint(2, -std::atan2(robot.opw.a2, robot.opw.c3));
  EXPECT_NEAR(pipeline::joint_margin(robot, stretched).elbow, 0, tol::exact_zero);
  // J1 at its upper limit: margin 0 at J1.
  kinematics::Joints at_limit = q;
  at_limit[0] = robot.upper[0];
  m = pipeline::joint_margin(robot, at_limit);
  EXPECT_NEAR(m.margin, 0, tol::exact_zero);
  EXPECT_EQ(m.joint, 0);
}

/// The page's margins are ik's clearance: their least over the path is report.json's
/// ik.min_clearance, which the kinematics module computes on its own.
TEST(Report, SmallestMarginIsIksClearance) {
  const fs::path out = own_dir("report_margin");
  ASSERT_EQ(cli("run samples/paper_sole.stl -c samples/paper.yaml --dump -o '" + out.string() + "'",
                    "report_margin").code,
            0);
  const Json report = Json::parse(read_file(out / "report.json"));
  const kinematics::Robot robot = io::load_robot(report["robot"]["name"].get<std::string>());
  const io::CsvTable joints = io::read_csv(out / "debug/06_ik/state_joints.csv");
  double least = INFINITY;
  const std::size_t j1 = joints.column("j1_rad");  // j1_rad .. j6_rad follow each other
  for (std::size_t r = 0; r < joints.rows(); ++r) {
    kinematics::Joints q{};
    for (int j = 0; j < 6; ++j) q[j] = joints.number(r, j1 + j);
    least = std::min(least, pipeline::joint_margin(robot, q).margin);
  }
  EXPECT_NEAR(least, report["ik"]["min_clearance"].get<double>(), tol::exact_zero);
  const std::string html = read_file(out / "report.html");
  char card[64];
  std::snprintf(card, sizeof card, "%.3f", least);
  EXPECT_NE(between(html, "smallest margin", "</div></div>").find(card), std::string::npos) << card;
}

/// The page's script and style sheet are pipeline/assets/report.js and report.css byte for byte
/// (embedded at build time by cmake/embed_files.cmake).
TEST(Report, PageCarriesItsScriptAndStyleSheetAsTheyAre) {
  const std::string page = pipeline::report_html(pipeline::ReportData{});
  const std::string script = read_file(source_dir() / "pipeline/assets/report.js");
  const std::string style = read_file(source_dir() / "pipeline/assets/report.css");
  ASSERT_FALSE(script.empty());
  ASSERT_FALSE(style.empty());
  EXPECT_NE(page.find("<script>\n" + script + "</script>"), std::string::npos);
  EXPECT_NE(page.find("<style>\n" + style + "</style>"), std::string::npos);
}

TEST(Report, PageFromPartialDataNeverThrows) {
  pipeline::ReportData empty;
  const std::string page = pipeline::report_html(empty);
  EXPECT_NE(page.find("id=\"views\""), std::string::npos);
  EXPECT_NE(page.find("stopped before the mesh was read"), std::string::npos);
  pipeline::ReportHtmlOptions options;
  options.raster_cells = 0;
  EXPECT_THROW(pipeline::report_html(empty, options), std::invalid_argument);
  try {
    pipeline::report_html(empty, options);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("raster_cells = 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace solepath::test
