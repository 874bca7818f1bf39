// The corpus of broken inputs (tests/data/broken/): every file is rejected before anything is simulated,
// with its exact exit status and a diagnostic naming the file, the key and what was wrong.
//
// Each corpus file starts with
//   # expect: status=N [in=NAME|-] [key=KEY] [errors=N] [message=TEXT TO THE END OF THE LINE]
//   # command: ARGUMENTS           (optional; default "run {file} --out {out}")
//   # setup: SHELL COMMAND         (optional, after the command: makes the folders a case needs)
// in the command and the setup, {file} is the corpus file, {data} the shipped data folder and {out} a
// fresh output folder. The output must have exactly `errors` (default 1) error lines, one of which starts
// with the file `in` (default the corpus file; "-" for a command-line option), names `key` and holds
// `message`. The output folder must not exist afterwards (the run was rejected before it touched it) or,
// when the setup made it, hold exactly what the setup left there; and the command runs in an empty
// working folder that must stay empty (nothing written beside it, such as a default out/<name>).

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run_cli.h"
#include "core/paths.h"
#include "support/scratch_path.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = RIDERSIM_BROKEN_INPUTS;

/// What one corpus file expects.
struct Expectation {
  int status = -1;
  std::string in;       ///< file named by the error ("" = the corpus file, "-" = none)
  std::string key;
  std::string message;
  int errors = 1;
  std::string command = "run {file} --out {out}";
  std::string setup;
};

Expectation readExpectation(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first, second, third;
  std::getline(in, first);
  std::getline(in, second);
  std::getline(in, third);
  static const std::regex head(R"(^# expect: status=(\d+)(?: in=(\S+))?(?: key=(\S+))?(?: errors=(\d+))?(?: message=(.*))?$)");
  std::smatch m;
  Expectation e;
  if (!std::regex_match(first, m, head)) return e;  // status -1: reported by the test
  e.status = std::stoi(m[1]);
  e.in = m[2];
  e.key = m[3];
  if (m[4].matched) e.errors = std::stoi(m[4]);
  e.message = m[5];
  const std::string commandTag = "# command: ";
  if (second.rfind(commandTag, 0) == 0) e.command = second.substr(commandTag.size());
  const std::string setupTag = "# setup: ";
  for (const std::string& line : {second, third})
    if (line.rfind(setupTag, 0) == 0) e.setup = line.substr(setupTag.size());
  return e;
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

std::string substitute(std::string command, const std::string& placeholder, const std::string& value) {
  for (std::size_t at; (at = command.find(placeholder)) != std::string::npos;)
    command.replace(at, placeholder.size(), value);
  return command;
}

std::vector<std::string> errorLines(const std::string& out) {
  std::vector<std::string> lines;
  std::istringstream s(out);
  for (std::string line; std::getline(s, line);)
    if (line.find("error: ") != std::string::npos) lines.push_back(line);
  return lines;
}

/// Every file under `folder` with its contents, or empty when there is no folder.
std::map<std::string, std::string> contentsOf(const fs::path& folder) {
  std::map<std::string, std::string> files;
  if (!fs::exists(folder)) return files;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    std::ifstream in(e.path(), std::ios::binary);
    files[fs::relative(e.path(), folder).string()] =
        e.is_directory() ? "(folder)" : std::string(std::istreambuf_iterator<char>(in), {});
  }
  return files;
}

std::vector<std::string> corpusFiles() {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(kCorpus))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), kCorpus).string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string outputFolderFor(const std::string& relative) {
  std::string name = relative;
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return test::scratchPath("broken_" + name).string();
}

class BrokenInput : public ::testing::TestWithParam<std::string> {};

TEST_P(BrokenInput, IsRejectedWithItsStatusFileKeyAndMessage) {
  const fs::path file = kCorpus / GetParam();
  const Expectation e = readExpectation(file);
  ASSERT_GE(e.status, 0) << file << ": the first line must be '# expect: status=N ...'";
  ASSERT_FALSE(e.key.empty() && e.message.empty()) << file << ": expect names neither a key nor a message";

  const std::string out = outputFolderFor(GetParam());
  fs::remove_all(out);
  const auto expanded = [&](std::string text) {
    text = substitute(text, "{file}", quoted(file.string()));
    text = substitute(text, "{data}", quoted(dataDirectory()));
    return substitute(text, "{out}", quoted(out));
  };
  const std::string command = expanded(e.command);
  const std::string cwd = out + "-cwd";
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  if (!e.setup.empty()) ASSERT_EQ(std::system(("cd " + quoted(cwd) + " && " + expanded(e.setup)).c_str()), 0) << e.setup;
  const std::map<std::string, std::string> before = contentsOf(out);
  const test::CliResult r = test::runCommand("cd " + quoted(cwd) + " && " + quoted(RIDERSIM_CLI) + " " + command);
  SCOPED_TRACE("ridersim " + command + "\n" + r.out);

  EXPECT_EQ(r.status, e.status);
  EXPECT_EQ(r.out.find("internal error"), std::string::npos);
  const std::vector<std::string> errors = errorLines(r.out);
  EXPECT_EQ(static_cast<int>(errors.size()), e.errors);
  const std::string in = e.in.empty() ? file.filename().string() : e.in;
  const auto matches = [&](const std::string& line) {
    const bool namesFile = in == "-" || line.find(in) < line.find("error: ");
    const bool namesKey = e.key.empty() || line.find("error: " + e.key + ": ") != std::string::npos;
    return namesFile && namesKey && line.find(e.message) != std::string::npos;
  };
  EXPECT_TRUE(std::any_of(errors.begin(), errors.end(), matches))
      << "no error line names file '" << in << "', key '" << e.key << "' and message '" << e.message << "'";
  if (e.setup.empty()) EXPECT_FALSE(fs::exists(out)) << "the output folder was created: the run got past validation";
  else EXPECT_EQ(contentsOf(out), before) << "the output folder the setup made was changed";
  EXPECT_TRUE(fs::is_empty(cwd)) << "something was written into the working folder";
  fs::remove_all(out);
  fs::remove_all(cwd);
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(0, info.param.size() - fs::path(info.param).extension().string().size());
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BrokenInput, ::testing::ValuesIn(corpusFiles()), testName);

TEST(BrokenInputs, TheCorpusCoversEveryKindOfFile) {
  const std::vector<std::string> files = corpusFiles();
  EXPECT_GE(files.size(), 190u);
  for (const char* kind : {"scenarios/", "vehicles/", "motions/", "anthropometry/", "posture/", "joints/", "interface/", "cli/",
                           "studies/"})
    EXPECT_TRUE(std::any_of(files.begin(), files.end(), [&](const std::string& f) { return f.rfind(kind, 0) == 0; }))
        << kind;
}

// Files that are not files, made in a temporary folder: a named pipe (which must not block the run
// waiting for a writer), a loop of links, a dangling link and a file above the size cap, as the scenario
// and as the vehicle file it names. Each is exit status 2 naming the file, before the output folder.
TEST(BrokenInputs, SpecialFilesAreRejectedNamingTheFile) {
  const fs::path dir = test::scratchPath("special");
  fs::create_directories(dir);
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);
  fs::create_symlink(dir / "loop-b.yaml", dir / "loop-a.yaml");
  fs::create_symlink(dir / "loop-a.yaml", dir / "loop-b.yaml");
  fs::create_symlink(dir / "missing.yaml", dir / "dangling.yaml");
  {
    std::ofstream big(dir / "big.yaml");
    big << "name: big\n";
    for (int i = 0; i < 200000; ++i) big << "# a comment line that makes the file larger than its cap\n";
  }
  const std::string scenario = dataPath("scenarios/A-setpoint-still-driver.yaml");
  struct Case {
    std::string arguments, file, message;
  };
  const std::vector<Case> cases = {
      {quoted((dir / "fifo.yaml").string()), "fifo.yaml", "is a named pipe (FIFO)"},
      {quoted((dir / "loop-a.yaml").string()), "loop-a.yaml", "too many levels of symbolic links"},
      {quoted((dir / "dangling.yaml").string()), "dangling.yaml", "no such file"},
      {quoted((dir / "big.yaml").string()), "big.yaml", "larger than the 4 MiB accepted"},
      {quoted(scenario) + " --set vehicle.file=" + quoted((dir / "fifo.yaml").string()), "--set vehicle.file=",
       "is a named pipe (FIFO)"},
      {quoted(scenario) + " --set vehicle.file=" + quoted((dir / "loop-a.yaml").string()), "--set vehicle.file=",
       "too many levels of symbolic links"},
      {quoted(scenario) + " --set driver.motion=" + quoted((dir / "big.yaml").string()), "--set driver.motion=",
       "larger than the 4 MiB accepted"},
  };
  const std::string out = outputFolderFor("special-files");
  for (const Case& c : cases) {
    fs::remove_all(out);
    const test::CliResult r = test::runCli("run " + c.arguments + " --out " + quoted(out));
    SCOPED_TRACE(c.arguments + "\n" + r.out);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out.find("internal error"), std::string::npos);
    const std::vector<std::string> errors = errorLines(r.out);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_LT(errors[0].find(c.file), errors[0].find("error: "));
    EXPECT_NE(errors[0].find(c.message), std::string::npos);
    EXPECT_FALSE(fs::exists(out));
  }
  fs::remove_all(dir);
}

// Bad input is found before the output folder is touched: a previous run there stays whole.
TEST(BrokenInputs, BadInputLeavesAPreviousRunInTheOutputFolderUntouched) {
  const std::string out = outputFolderFor("previous-run");
  fs::remove_all(out);
  fs::create_directories(out);
  { std::ofstream(out + "/summary.json") << "{\"status\": \"complete\"}\n"; }
  { std::ofstream(out + "/timeseries.csv") << "t\n0\n"; }
  const test::CliResult r = test::runCli("run " + quoted((kCorpus / "scenarios/bmi-90.yaml").string()) +
                                         " --out " + quoted(out));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
  EXPECT_TRUE(fs::exists(out + "/timeseries.csv"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace ridersim
