// PNG writing and reading: round trip, atomic replacement, clear errors and no partial files.

#include <gtest/gtest.h>

#include <fstream>

#include "core/diagnostics.h"
#include "render/png_io.h"
#include "../support/temp_folder.h"

namespace ridersim::render {
namespace {

class PngIoTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return folder_ / name; }
  std::vector<std::string> entries() const { return folder_.entries(); }

  test::TempFolder folder_;
};

Image gradient(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.set(x, y, {std::uint8_t(x * 7), std::uint8_t(y * 11), std::uint8_t((x + y) * 3), std::uint8_t(200 + x % 50)});
  return image;
}

TEST_F(PngIoTest, RoundTripKeepsEveryPixelAndTheTopRowFirst) {
  const Image original = gradient(37, 23);
  writePng(original, path("a.png"));
  const PngInfo info = readPngInfo(path("a.png"));
  EXPECT_EQ(info.width, 37);
  EXPECT_EQ(info.height, 23);
  const Image read = readPng(path("a.png"));
  EXPECT_TRUE(read == original);
  EXPECT_EQ(read.at(5, 0).g, 0);  // row 0 is the top row as written
  EXPECT_EQ(entries(), std::vector<std::string>{"a.png"});  // no temporary left
}

TEST_F(PngIoTest, ReplacesAnExistingFileWhole) {
  writePng(gradient(10, 10), path("a.png"));
  writePng(Image(4, 3, {1, 2, 3, 255}), path("a.png"));
  const Image read = readPng(path("a.png"));
  EXPECT_EQ(read.width(), 4);
  EXPECT_EQ(read.at(3, 2), (Rgba8{1, 2, 3, 255}));
}

TEST_F(PngIoTest, UnwritablePathIsAClearErrorAndLeavesNoFile) {
  // The parent "folder" is a regular file, which fails even for root.
  std::ofstream(path("not-a-folder")) << "x";
  const std::string target = path("not-a-folder/snapshot.png");
  try {
    writePng(gradient(8, 8), target);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {  // not the user's input: an output that cannot be written (exit 1)
    const std::string message = e.what();
    EXPECT_EQ(e.path(), target);
    EXPECT_NE(message.find(target), std::string::npos) << message;
    EXPECT_NE(message.find("Not a directory"), std::string::npos) << message;
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"not-a-folder"});
  EXPECT_THROW(writePng(gradient(8, 8), path("missing/folder/x.png")), IoError);
  EXPECT_THROW(writePng(Image(), path("empty.png")), std::invalid_argument);  // a caller's mistake
  EXPECT_EQ(entries(), std::vector<std::string>{"not-a-folder"});
}

TEST_F(PngIoTest, ReadingAMissingOrNonPngFileIsAClearError) {
  EXPECT_THROW(readPngInfo(path("absent.png")), InputError);
  std::ofstream(path("text.png")) << "this is not a PNG file at all";
  try {
    readPng(path("text.png"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a PNG"), std::string::npos) << e.what();
  }
}

TEST(ImageTest, RejectsBadSizesAndOutOfRangePixels) {
  EXPECT_THROW(Image(0, 5), std::invalid_argument);
  Image image(3, 2, {9, 8, 7, 6});
  EXPECT_EQ(image.at(2, 1), (Rgba8{9, 8, 7, 6}));
  EXPECT_THROW(image.at(3, 0), std::out_of_range);
  EXPECT_THROW(image.set(0, -1, {}), std::out_of_range);
}

}  // namespace
}  // namespace ridersim::render
