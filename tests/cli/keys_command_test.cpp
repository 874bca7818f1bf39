// `ridersim keys`: every scenario key from the declarations that read it, and the reference page
// scenarios/KEYS.md, which must be exactly what `ridersim keys --markdown` prints.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cli/run_cli.h"
#include "core/paths.h"

namespace ridersim {
namespace {

using test::runCli;

/// The shipped page `page` (in the data folder) is exactly what `ridersim keys <flag>` prints; returns that.
std::string expectPageIsOutput(const std::string& flag, const std::string& page) {
  const auto r = runCli("keys " + flag);
  EXPECT_EQ(r.status, 0) << r.out;
  std::ifstream in(dataPath(page), std::ios::binary);
  EXPECT_TRUE(in) << page << " is missing";
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(r.out, text.str()) << page << " differs from the declarations: regenerate it with `ridersim keys " << flag
                               << " > " << page << "`";
  return r.out;
}

TEST(KeysCommand, TheReferencePageIsWhatTheCommandPrints) { expectPageIsOutput("--markdown", "scenarios/KEYS.md"); }

TEST(KeysCommand, TheSweepColumnsPageIsWhatTheCommandPrints) {
  const std::string out = expectPageIsOutput("--columns", "scenarios/studies/COLUMNS.md");
  // A column with its source and a meaning that says what it is, not "its time".
  EXPECT_NE(out.find("| `trigger_time_s` | `safety.trigger_time_s` | the first trigger: its time |"), std::string::npos) << out;
}

TEST(KeysCommand, ListsNestedKeysWithTheirUnitRangeAndDefault) {
  const auto r = runCli("keys");
  ASSERT_EQ(r.status, 0) << r.out;
  // A row: key, kind, unit, range, default, meaning, in aligned columns.
  auto hasRow = [&](const std::string& key, const std::string& rest) {
    const std::size_t at = r.out.find("\n" + key + " ");
    if (at == std::string::npos) return false;
    const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
    std::istringstream words(line);
    std::string joined, w;
    while (words >> w) joined += (joined.empty() ? "" : " ") + w;
    return joined.rfind(key + " " + rest, 0) == 0;
  };
  EXPECT_TRUE(hasRow("safety.force_rise_threshold_N", "number N a number in [1, 10000] 150")) << r.out;
  EXPECT_TRUE(hasRow("safety.tilt_back.max_tilt_deg", "number deg a number in [0.1, 15] 8")) << r.out;
  EXPECT_TRUE(hasRow("subject.height_m", "number m a number in [0.5, 2.5] required")) << r.out;
  EXPECT_TRUE(hasRow("driver.step_off.time_s", "number s a number in [0, 3600] required")) << r.out;
  EXPECT_TRUE(hasRow("safety.detectors", "list of: absolute, relative, rate [absolute]")) << r.out;
}

}  // namespace
}  // namespace ridersim
