// report.html in a real browser: headless Chromium, driven by chromedriver from
// tests/pipeline/browser/check_pages.py (a small W3C WebDriver client), loads the paper case's
// page from disk, takes a screenshot and reports the console and every request. The page must
// run its script, show every section, log no error and fetch nothing. Two control pages prove
// the checks see what they are meant to see. A missing browser fails the test; it never skips.
#include "pipeline/run_cli.hpp"

#include <nlohmann/json.hpp>

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

TEST(Browser, ReportOpensOfflineWithEverySectionAndNoError) {
  const fs::path out = own_dir("browser_report");
  const CliResult run = cli("run samples/paper_sole.stl -c samples/paper.yaml --dump -o '" + out.string() + "'",
                                "browser_run");
  ASSERT_EQ(run.code, 0) << run.err;
  const std::string page = read_file(out / "report.html");
  ASSERT_FALSE(page.empty());

  // Controls: a page that logs an error and loads an image from elsewhere (a closed local port,
  // so nothing leaves the machine), and the report with such an image added, which its CSP refuses.
  {
    std::ofstream bad(out / "control_bad.html");
    bad << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>control</title></head><body>"
           "<img src=\"http://127.0.0.1:9/outside.png\"><script>console.error('control error');"
           "document.body.setAttribute('data-ready','1');</script></body></html>\n";
    std::string guarded = page;
    guarded.insert(guarded.find("<main>"), "<img src=\"http://127.0.0.1:9/blocked.png\">");
    std::ofstream(out / "control_csp.html") << guarded;
  }

  // The screenshot stays beside the test binaries, where a person can look at it.
  const fs::path shots = fs::path(SOLEPATH_BINARY).parent_path() / "test_artifacts";
  fs::create_directories(shots);
  const fs::path screenshot = shots / "report_paper.png";
  fs::remove(screenshot);
  const fs::path result = out / "browser.json";
  const std::string ids = "summary,warnings,views,view3d,plots,timings,config,view-top,view-side,view3d-canvas";
  const CliResult check = run_shell(
      "python3 '" + (source_dir() / "tests/pipeline/browser/check_pages.py").string() + "' --out '" + result.string() +
          "' --ids " + ids + " '" + (out / "report.html").string() + "=" + screenshot.string() + "' '" +
          (out / "control_bad.html").string() + "=" + (out / "control_bad.png").string() + "' '" +
          (out / "control_csp.html").string() + "=" + (out / "control_csp.png").string() + "'",
      own("browser_check"));
  // No browser, no driver, no Python: a failure with the reason, not a skip.
  ASSERT_EQ(check.code, 0) << "the browser check did not run (exit " << check.code << "):\n" << check.err;
  const Json pages = Json::parse(read_file(result))["pages"];
  ASSERT_EQ(pages.size(), 3u);

  const Json& report = pages[0];
  RecordProperty("screenshot", screenshot.string());
  std::cout << "report.html screenshot: " << screenshot.string() << "\n";
  const Json& state = report["state"];
  EXPECT_TRUE(state["ready"].get<bool>()) << "the page's script did not finish";
  for (auto it = state["found"].begin(); it != state["found"].end(); ++it) {
    EXPECT_TRUE(it->get<bool>()) << "#" << it.key() << " is missing or not drawn";
  }
  EXPECT_EQ(state["views"].get<int>(), 2);
  EXPECT_EQ(state["silhouettes"].get<int>(), 2);
  EXPECT_EQ(state["plots"].get<int>(), 6);
  EXPECT_GE(state["plot_lines"].get<int>(), 6 + 6 + 1 + 4 + 1 + 2);
  const Json summary = Json::parse(read_file(out / "report.json"));
  EXPECT_EQ(state["path_points"].get<int>(), 2 * summary["path"]["points"].get<int>());
  EXPECT_GT(state["canvas_drawn"].get<int>(), 1000) << "the 3D view drew nothing";
  EXPECT_TRUE(report["console_errors"].empty()) << report["console_errors"].dump(2);
  EXPECT_TRUE(report["outside_requests"].empty()) << report["outside_requests"].dump(2);
  EXPECT_GE(report["requests_seen"].get<int>(), 1) << "the performance log saw not even the page itself";
  EXPECT_TRUE(report["png_signature"].get<bool>());
  EXPECT_GT(report["screenshot_bytes"].get<int>(), 20000);
  EXPECT_TRUE(fs::exists(screenshot));

  const Json& bad = pages[1];
  EXPECT_FALSE(bad["console_errors"].empty()) << "the console check saw no error on the control page";
  ASSERT_FALSE(bad["outside_requests"].empty()) << "the request check saw nothing on the control page";
  EXPECT_EQ(bad["outside_requests"][0]["url"].get<std::string>(), "http://127.0.0.1:9/outside.png");
  EXPECT_TRUE(bad["outside_requests"][0]["blocked"].is_null()) << "nothing refused it: it went out";

  // The report's CSP refuses what an edit might add: the browser blocks it before it is sent.
  const Json& csp = pages[2];
  ASSERT_EQ(csp["outside_requests"].size(), 1u) << csp["outside_requests"].dump(2);
  EXPECT_EQ(csp["outside_requests"][0]["url"].get<std::string>(), "http://127.0.0.1:9/blocked.png");
  EXPECT_EQ(csp["outside_requests"][0]["blocked"], "csp") << "the report's CSP let a request through";
  bool refused = false;
  for (const auto& message : csp["console_errors"]) {
    refused |= message.get<std::string>().find("Content Security Policy") != std::string::npos;
  }
  EXPECT_TRUE(refused) << csp["console_errors"].dump(2);
  EXPECT_TRUE(csp["state"]["ready"].get<bool>());
}

}  // namespace
}  // namespace solepath::test
