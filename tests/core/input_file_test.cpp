// Files that are not files: devices, named pipes, folders, loops of links and oversized files are
// input errors naming the file, never a read until memory runs out or an internal error.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/diagnostics.h"
#include "core/input_file.h"
#include "core/utf8.h"
#include "core/yaml_reader.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("ridersim_input_file_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The message of the InputError that loading `path` as a YAML document throws.
  static std::string loadError(const std::string& path) {
    try {
      yaml::Document::load(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostics().size(), 1u);
      EXPECT_EQ(e.diagnostics().front().file, path);
      return e.diagnostics().front().message;
    }
    ADD_FAILURE() << path << " was accepted";
    return {};
  }

  fs::path dir_;
};

TEST_F(InputFile, AcceptsARegularFileAndALinkToOne) {
  const fs::path file = dir_ / "a.yaml";
  std::ofstream(file) << "a: 1\n";
  fs::create_symlink(file, dir_ / "link.yaml");
  EXPECT_EQ(readInputFile((dir_ / "link.yaml").string(), kMaxYamlBytes, "a YAML file"), "a: 1\n");
  EXPECT_EQ(inputFileProblem(file.string(), kMaxYamlBytes, "a YAML file"), "");
}

TEST_F(InputFile, RefusesADeviceWithoutReadingIt) {
  EXPECT_NE(loadError("/dev/zero").find("is a device"), std::string::npos);
  EXPECT_NE(loadError("/dev/null").find("is a device"), std::string::npos);
}

TEST_F(InputFile, RefusesANamedPipeWithoutWaitingForAWriter) {
  const fs::path fifo = dir_ / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(loadError(fifo.string()).find("named pipe (FIFO)"), std::string::npos);
}

TEST_F(InputFile, RefusesALoopOfLinks) {
  fs::create_symlink(dir_ / "b.yaml", dir_ / "a.yaml");
  fs::create_symlink(dir_ / "a.yaml", dir_ / "b.yaml");
  EXPECT_NE(loadError((dir_ / "a.yaml").string()).find("loop of links"), std::string::npos);
  EXPECT_NE(inputFileProblem((dir_ / "a.yaml").string(), kMaxYamlBytes, "a YAML file").find("loop"), std::string::npos);
}

TEST_F(InputFile, RefusesAFolderAMissingFileAndADanglingLink) {
  EXPECT_NE(loadError(dir_.string()).find("is a folder"), std::string::npos);
  EXPECT_NE(loadError((dir_ / "missing.yaml").string()).find("no such file"), std::string::npos);
  fs::create_symlink(dir_ / "missing.yaml", dir_ / "dangling.yaml");
  EXPECT_NE(loadError((dir_ / "dangling.yaml").string()).find("no such file"), std::string::npos);
}

TEST_F(InputFile, RefusesAFileAboveTheSizeCap) {
  const fs::path big = dir_ / "big.yaml";
  {
    std::ofstream out(big);
    out << "a: \"" << std::string(kMaxYamlBytes, 'x') << "\"\n";
  }
  EXPECT_NE(loadError(big.string()).find("larger than the 4 MiB accepted for a YAML file"), std::string::npos);
  EXPECT_EQ(readInputFile(big.string(), kMaxYamlBytes + 16, "a YAML file").size(), fs::file_size(big));
}

TEST(Utf8, AcceptsValidTextAndFindsTheFirstBadByte) {
  EXPECT_TRUE(utf8::valid("plain ascii"));
  EXPECT_TRUE(utf8::valid("\xC2\xB1 \xE2\x82\xAC \xF0\x9F\x9A\xB2"));  // ±, €, a bicycle
  EXPECT_EQ(utf8::firstInvalid("ab\xFF"), 2u);
  EXPECT_EQ(utf8::firstInvalid("\xC0\xAF"), 0u);          // overlong '/'
  EXPECT_EQ(utf8::firstInvalid("x\xED\xA0\x80"), 1u);     // a UTF-16 surrogate
  EXPECT_EQ(utf8::firstInvalid("\xF4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(utf8::firstInvalid("\xE2\x82"), 0u);          // cut short
  EXPECT_EQ(utf8::printable("a\xFF" "b"), "a\\xFFb");
}

}  // namespace
}  // namespace ridersim
