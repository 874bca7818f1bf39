// Output writers: nothing looks complete before commit, numbers are formatted reproducibly, a write
// that fails names its file. (The run folder: run_folder_test.cpp.)

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "core/diagnostics.h"
#include "report/csv_writer.h"
#include "report/mot_writer.h"
#include "sim/sim_test_support.h"

namespace ridersim::report {
namespace {

namespace fs = std::filesystem;
using test::readAll;

std::string freshFolder(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("ridersim_" + name);
  fs::remove_all(p);
  return p.string();
}

TEST(OutputFile, IsOnlyVisibleUnderItsNameAfterCommit) {
  const std::string dir = freshFolder("outfile");
  fs::create_directories(dir);
  const std::string path = dir + "/a.csv";
  {
    OutputFile f(path);
    f.stream() << "x\n";
    f.flush();
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(fs::exists(path + ".part"));
    f.commit();
  }
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_EQ(readAll(path), "x\n");
  {
    OutputFile abandoned(dir + "/b.csv");
    abandoned.stream() << "half";
  }
  EXPECT_FALSE(fs::exists(dir + "/b.csv"));
}

TEST(CsvWriter, WritesHeaderAndRowsWithAFixedFormat) {
  const std::string dir = freshFolder("csv");
  fs::create_directories(dir);
  CsvWriter w(dir + "/t.csv", {"time_s", "speed_m_s"});
  w.row({0.0, -0.0});
  w.row({0.005, 1.23456789012345});
  w.row({1e-12, std::nan("")});
  EXPECT_THROW(w.row({1.0}), std::logic_error);
  w.commit();
  EXPECT_EQ(readAll(dir + "/t.csv"), "time_s,speed_m_s\n0,0\n0.005,1.23456789\n1e-12,nan\n");
}

TEST(MotWriter, WritesTheOpenSimStorageHeader) {
  const std::string dir = freshFolder("mot");
  fs::create_directories(dir);
  MotTable t{"joint_angles", true, {"time", "knee_r"}, {{0, 10}, {0.005, 10.5}}};
  writeMot(dir + "/a.mot", t);
  EXPECT_EQ(readAll(dir + "/a.mot"),
            "joint_angles\nversion=1\nnRows=2\nnColumns=2\ninDegrees=yes\nendheader\n"
            "time\tknee_r\n0\t10\n0.005\t10.5\n");
}

}  // namespace
}  // namespace ridersim::report
