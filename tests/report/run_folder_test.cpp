// The run folder (report/run_folder.h): one run per folder (a lock that names its holder), the new run
// staged and switched in, only the run's own files ever replaced or deleted.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>

#include "core/diagnostics.h"
#include "report/output_file.h"
#include "report/run_folder.h"
#include "sim/sim_test_support.h"
#include "support/temp_folder.h"

namespace ridersim::report {
namespace {

namespace fs = std::filesystem;
using test::readAll;

void write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// A run written into `folder` with `files` (name -> text), then switched in.
void runInto(const std::string& folder, const std::vector<std::pair<std::string, std::string>>& files) {
  RunFolder run(folder);
  for (const auto& [name, text] : files) write(run.file(name), text);
  run.commit();
}

TEST(FolderLock, ASecondHolderIsRefusedWithTheFirstOnesProcess) {
  test::TempFolder tmp;
  const FolderLock first(tmp / "run", "--out");
  const std::string error = errorOf([&] { FolderLock second(tmp / "run", "--out"); });
  EXPECT_NE(error.find("is in use by process " + std::to_string(::getpid())), std::string::npos) << error;
  EXPECT_NE(error.find(tmp / "run"), std::string::npos) << error;
  EXPECT_NE(error.find("--out"), std::string::npos) << error;
}

TEST(FolderLock, IsReleasedWhenItsHolderEnds) {
  test::TempFolder tmp;
  { const FolderLock first(tmp / "run", "--out"); }
  EXPECT_NO_THROW(FolderLock(tmp / "run", "--out"));
}

TEST(RunFolder, ANewRunIsInvisibleUntilCommitThenReplacesThePreviousOneWhole) {
  test::TempFolder tmp;
  const std::string dir = tmp / "run";
  runInto(dir, {{"summary.json", "{\"run\": 1}"}, {"timeseries.csv", "one"}, {"snapshots/side-t1.00.png", "p1"},
                {"frames/frame-00000.png", "f1"}});
  {
    RunFolder second(dir);
    write(second.file("timeseries.csv"), "two");
    write(second.file("snapshots/side-t2.00.png"), "p2");
    write(second.file("summary.json"), "{\"run\": 2}");
    EXPECT_EQ(readAll(dir + "/timeseries.csv"), "one");  // staged: the first run is still whole
    EXPECT_EQ(readAll(dir + "/summary.json"), "{\"run\": 1}");
    second.commit();
  }
  EXPECT_EQ(readAll(dir + "/summary.json"), "{\"run\": 2}");
  EXPECT_EQ(readAll(dir + "/timeseries.csv"), "two");
  EXPECT_EQ(readAll(dir + "/snapshots/side-t2.00.png"), "p2");
  EXPECT_FALSE(fs::exists(dir + "/snapshots/side-t1.00.png"));  // the first run's, not the second's
  EXPECT_FALSE(fs::exists(dir + "/frames"));                    // emptied, so removed
  EXPECT_FALSE(fs::exists(dir + "/" + RunFolder::kStagingName));
}

TEST(RunFolder, ARunThatIsNotCommittedLeavesThePreviousOneAsItWas) {
  test::TempFolder tmp;
  const std::string dir = tmp / "run";
  runInto(dir, {{"summary.json", "first"}, {"events.csv", "e1"}});
  {
    RunFolder failed(dir);
    write(failed.file("events.csv"), "e2");
  }  // an exception on the way: no commit
  EXPECT_EQ(readAll(dir + "/summary.json"), "first");
  EXPECT_EQ(readAll(dir + "/events.csv"), "e1");
  EXPECT_FALSE(fs::exists(dir + "/" + RunFolder::kStagingName));
}

TEST(RunFolder, AUsersOwnFilesStayAndAForeignFileUnderAnOutputNameIsRefused) {
  test::TempFolder tmp;
  const std::string dir = tmp / "mine";
  write(dir + "/notes.txt", "my notes");
  write(dir + "/photos/holiday.png", "png");
  runInto(dir, {{"summary.json", "1"}, {"plots/speed.png", "s"}});
  runInto(dir, {{"summary.json", "2"}});
  EXPECT_EQ(readAll(dir + "/notes.txt"), "my notes");
  EXPECT_EQ(readAll(dir + "/photos/holiday.png"), "png");
  EXPECT_FALSE(fs::exists(dir + "/plots"));

  // A folder with a plots/ of its own (no run wrote it) is refused before anything is written.
  const std::string other = tmp / "other";
  write(other + "/plots/figure1.png", "the user's figure");
  const std::string error = errorOf([&] { RunFolder run(other); });
  EXPECT_NE(error.find("holds 'plots/figure1.png', which no ridersim run wrote there"), std::string::npos) << error;
  EXPECT_EQ(readAll(other + "/plots/figure1.png"), "the user's figure");
  EXPECT_FALSE(fs::exists(other + "/" + RunFolder::kStagingName));
}

TEST(RunFolder, AFolderWrittenBeforeManifestsIsRecognisedByItsSummary) {
  test::TempFolder tmp;
  const std::string dir = tmp / "old";
  write(dir + "/summary.json", "{\"status\": \"complete\"}");
  write(dir + "/timeseries.csv", "old");
  write(dir + "/snapshots/side-t1.00.png", "old");
  runInto(dir, {{"summary.json", "{}"}, {"timeseries.csv", "new"}});
  EXPECT_EQ(readAll(dir + "/timeseries.csv"), "new");
  EXPECT_FALSE(fs::exists(dir + "/snapshots"));
}

TEST(RunFolder, AStagingFolderLeftByAKilledRunIsClearedByTheNextRun) {
  test::TempFolder tmp;
  const std::string dir = tmp / "run";
  write(dir + "/" + RunFolder::kStagingName + "/timeseries.csv.part", "half");
  runInto(dir, {{"summary.json", "{}"}});
  EXPECT_FALSE(fs::exists(dir + "/timeseries.csv.part"));
  EXPECT_FALSE(fs::exists(dir + "/" + RunFolder::kStagingName));
}

TEST(RunFolder, AFolderThatCannotBeCreatedIsAnInputErrorNamingIt) {
  test::TempFolder tmp;
  write(tmp / "file", "x");  // nobody, root included, can create a folder below a regular file
  const std::string error = errorOf([&] { RunFolder run(tmp / "file/run"); });
  EXPECT_NE(error.find("cannot create the output folder"), std::string::npos) << error;
}

TEST(OutputFile, AFailedWriteIsAnIoErrorNamingTheFileAndLeavesNoPartialFile) {
  test::TempFolder tmp;
  // /dev/full: every write fails with ENOSPC, like a full disk.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  fs::create_symlink("/dev/full", tmp / "a.csv.part");
  OutputFile full(tmp / "a.csv");  // opens the symlink: writes go to /dev/full
  full.stream() << std::string(1 << 16, 'x');
  try {
    full.commit();
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), tmp / "a.csv");
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(tmp / "a.csv"));
}

}  // namespace
}  // namespace ridersim::report
