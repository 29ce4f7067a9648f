// The option field tables: that they cover every key of the job, that `help config` and the docs
// tables say what the tables say, that derived fields take their source's value and name it in
// errors, and that values the readers cannot take are exit 2 naming the key.
#include "pipeline/run_cli.hpp"
#include "solepath/pipeline/config.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

namespace solepath::test {
namespace {

using pipeline::ConfigError;
using pipeline::load_job;

/// Dotted keys of every leaf of a JSON tree.
void leaves(const nlohmann::ordered_json& tree, const std::string& prefix, std::set<std::string>& out) {
  for (auto it = tree.begin(); it != tree.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) leaves(*it, key, out);
    else out.insert(key);
  }
}

TEST(Options, HelpListsEveryKeyOfTheEffectiveConfigWithUnitDefaultValuesAndHelp) {
  const auto effective =
      nlohmann::ordered_json::parse(pipeline::effective_config_json(load_job(std::nullopt, {})));
  std::set<std::string> keys;
  leaves(effective, "", keys);
  std::set<std::string> listed;
  for (const auto& row : pipeline::option_rows()) {
    EXPECT_TRUE(listed.insert(row.key).second) << row.key << " listed twice";
    EXPECT_FALSE(row.help.empty()) << row.key;
    EXPECT_FALSE(row.values.empty()) << row.key;
    // The default shown is the effective config's value for an empty job.
    nlohmann::ordered_json value = effective;
    std::size_t start = 0;
    while (true) {
      const auto dot = row.key.find('.', start);
      value = value.at(row.key.substr(start, dot == std::string::npos ? dot : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    EXPECT_EQ(row.default_value, value.dump()) << row.key;
  }
  EXPECT_EQ(listed, keys);
  EXPECT_GT(keys.size(), 60u);

  // The command: one line per option, each starting with its dotted key.
  const CliResult r = run_cli("help config", "help_config");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count_lines(r.out), static_cast<int>(keys.size()));
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    EXPECT_TRUE(keys.count(line.substr(0, line.find(' ')))) << line;
  }
  const CliResult stage = run_cli("help config resample", "help_config_resample");
  EXPECT_EQ(stage.code, 0) << stage.err;
  EXPECT_EQ(count_lines(stage.out), 3) << stage.out;  // spacing_mm, points, start
  const CliResult unknown = run_cli("help config nowhere", "help_config_unknown");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("nowhere"), std::string::npos) << unknown.err;
}

/// The block of `section` in a docs file, between its markers.
std::string docs_block(const std::filesystem::path& file, const std::string& section) {
  const std::string text = read_file(file);
  const std::string begin = "<!-- options " + section + ":", end = "<!-- end options " + section + " -->";
  const auto a = text.find(begin);
  if (a == std::string::npos) return "(no block for " + section + " in " + file.string() + ")";
  const auto body = text.find('\n', a) + 1;
  const auto b = text.find(end, body);
  if (b == std::string::npos) return "(unterminated block for " + section + ")";
  return text.substr(body, b - body);
}

TEST(DocsOptions, EveryDocsTableEqualsItsFieldTable) {
  const std::pair<const char*, const char*> blocks[] = {
      {"import", "docs/stages/import.md"},           {"orient", "docs/stages/orient.md"},
      {"extract_rim", "docs/stages/extract_rim.md"}, {"resample", "docs/stages/resample.md"},
      {"frames", "docs/stages/frames.md"},           {"ik", "docs/stages/ik.md"},
      {"trajectory", "docs/stages/trajectory.md"},   {"simulate", "docs/stages/simulate.md"},
      {"export", "docs/stages/export.md"},           {"robot", "docs/configuration.md"},
      {"cell", "docs/configuration.md"},             {"tool", "docs/configuration.md"}};
  for (const auto& [section, file] : blocks) {
    EXPECT_EQ(docs_block(source_dir() / file, section), pipeline::options_markdown(section))
        << file << ": regenerate with `solepath help config " << section << " --markdown`";
  }
}

TEST(Options, DerivedFieldsTakeTheirSourceAndErrorsNameIt) {
  const pipeline::JobConfig c = load_job(std::nullopt, {"tool.body_radius_mm=21", "tool.standoff_mm=2",
                                                        "extract_rim.normal_radius_mm=4", "ik.max_step_deg=7",
                                                        "export.joint_margin_deg=3"});
  EXPECT_EQ(c.frames.body_radius_mm, 21);
  EXPECT_EQ(c.safety.body_radius_mm, 21);
  EXPECT_EQ(c.frames.standoff_mm, 2);
  EXPECT_EQ(c.resample.normal_radius_mm, 4);
  EXPECT_EQ(c.safety.max_step_deg, 7);
  EXPECT_EQ(c.safety.joint_margin_deg, 3);
  // Defaults flow too: the safety gate's body is the tool's default, not its own zero.
  const pipeline::JobConfig d = load_job(std::nullopt, {});
  EXPECT_EQ(d.safety.body_length_mm, d.tool.body_length_mm);
  EXPECT_EQ(d.safety.nozzle_length_mm, d.tool.nozzle_length_mm);
  try {
    load_job(std::nullopt, {"tool.body_length_mm=-5"});
    FAIL() << "a negative body length was taken";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("tool.body_length_mm = -5", 0), 0u) << e.what();
  }
}

TEST(Options, EnumsReadTheirWordsAndRefuseOthers) {
  const pipeline::JobConfig c = load_job(std::nullopt, {"extract_rim.method=section", "resample.start=toe",
                                                        "frames.spin=tangent", "simulate.plant=rigid_body",
                                                        "import.units=cm", "import.scan_surface=greedy"});
  EXPECT_EQ(c.extract_rim.method, geometry::RimMethod::section);
  EXPECT_EQ(c.resample.start, geometry::StartRule::toe);
  EXPECT_EQ(c.frames.spin, geometry::SpinRule::tangent);
  EXPECT_EQ(c.simulate.plant, kinematics::Plant::rigid_body);
  EXPECT_EQ(c.import.units, io::Units::cm);
  EXPECT_EQ(c.import.scan_surface, io::ScanSurface::greedy);
  const auto effective = nlohmann::json::parse(pipeline::effective_config_json(c));
  EXPECT_EQ(effective["extract_rim"]["method"], "section");
  EXPECT_EQ(effective["import"]["units"], "cm");
  for (const char* bad : {"extract_rim.method=spiral", "resample.start=middle", "simulate.plant=spring",
                          "import.units=furlong", "import.scan_surface=nurbs", "frames.spin=3"}) {
    try {
      load_job(std::nullopt, {bad});
      ADD_FAILURE() << bad << " was taken";
    } catch (const ConfigError& e) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(Options, ANumberOrAutoReadsBothAndWritesThemBack) {
  // cell.table_z_mm: auto by default (searched), a number fixes it; the effective config writes
  // back what was read, and reading that back gives the same.
  const pipeline::JobConfig by_default = load_job(std::nullopt, {});
  EXPECT_FALSE(by_default.cell.placement.table_z_mm.has_value());
  auto effective = nlohmann::json::parse(pipeline::effective_config_json(by_default));
  EXPECT_EQ(effective["cell"]["table_z_mm"], "auto");
  const pipeline::JobConfig fixed = load_job(std::nullopt, {"cell.table_z_mm=-150.5"});
  ASSERT_TRUE(fixed.cell.placement.table_z_mm.has_value());
  EXPECT_EQ(*fixed.cell.placement.table_z_mm, -150.5);
  effective = nlohmann::json::parse(pipeline::effective_config_json(fixed));
  EXPECT_EQ(effective["cell"]["table_z_mm"], -150.5);
  EXPECT_FALSE(load_job(std::nullopt, {"cell.table_z_mm=auto"}).cell.placement.table_z_mm);
  for (const char* bad : {"cell.table_z_mm=high", "cell.table_z_mm=[1]", "cell.table_z_mm=true"}) {
    try {
      load_job(std::nullopt, {bad});
      ADD_FAILURE() << bad << " was taken";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("'cell.table_z_mm' must be auto or a number"),
                std::string::npos)
          << e.what();
    }
  }
  const CliResult r = run_cli("validate -c samples/paper.yaml --set cell.table_z_mm=.inf", "options_auto_inf");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("cell.table_z_mm"), std::string::npos) << r.err;
}

TEST(Options, NumbersBeyondADoubleAreExitTwoNamingTheKey) {
  const auto dir = scratch_dir("options_overflow");
  const auto job = dir / "job.json";
  std::ofstream(job) << R"({"extract_rim": {"inset_mm": 1e400}})";
  for (const std::string& command :
       {"validate -c '" + job.string() + "'",
        std::string("validate -c samples/paper.yaml --set extract_rim.inset_mm=1e999")}) {
    const CliResult r = run_cli(command, "options_overflow");
    EXPECT_EQ(r.code, 2) << command << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("extract_rim.inset_mm"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("out of range"), std::string::npos) << r.err;
  }
  const auto yaml = dir / "job.yaml";
  std::ofstream(yaml) << "trajectory:\n  speed_mm_s: -1e999\n";
  const CliResult r = run_cli("validate -c '" + yaml.string() + "'", "options_overflow_yaml");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("trajectory.speed_mm_s"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace solepath::test
