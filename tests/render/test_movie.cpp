// The growth movie from frame files.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/error.hpp"
#include "render/movie_writer.hpp"
#include "tests/support/render_builders.hpp"

namespace rootdem::render {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::vector<fs::path> frames(const fs::path& dir, int n, cv::Size size) {
  std::vector<fs::path> out;
  for (int i = 0; i < n; ++i) {
    cv::Mat img(size, CV_8UC3, cv::Scalar(30, 40, 50));
    cv::circle(img, {size.width / 2, 5 + 10 * i}, 6, cv::Scalar(230, 240, 245), cv::FILLED);
    out.push_back(dir / cv::format("f%d.png", i));
    cv::imwrite(out.back().string(), img);
  }
  return out;
}

TEST(Movie, WritesAllFrames) {
  TempDir tmp("movie");
  const auto files = frames(tmp.path(), 5, {81, 63});  // odd sizes get padded
  const MovieInfo info = write_movie(files, tmp.path() / "growth.mp4", 4);
  EXPECT_EQ(info.frames, 5);
  EXPECT_EQ(info.width_px % 2, 0);
  EXPECT_EQ(info.height_px % 2, 0);
  ASSERT_TRUE(fs::exists(tmp.path() / "growth.mp4"));
  cv::VideoCapture cap((tmp.path() / "growth.mp4").string());
  ASSERT_TRUE(cap.isOpened());
  int read = 0;
  for (cv::Mat f; cap.read(f);) ++read;
  EXPECT_EQ(read, 5);
  for (const auto& e : fs::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Movie, BadInputIsRefusedAndLeavesNoFile) {
  TempDir tmp("movie_bad");
  const auto files = frames(tmp.path(), 2, {40, 40});
  EXPECT_THROW(write_movie({}, tmp.path() / "m.mp4"), InputError);
  EXPECT_THROW(write_movie(files, tmp.path() / "m.mp4", 0), InputError);
  EXPECT_THROW(write_movie(files, tmp.path() / "m.avi"), InputError);
  auto mixed = files;
  mixed.push_back(frames(tmp.path() / "big", 1, {60, 60}).front());
  EXPECT_THROW(write_movie(mixed, tmp.path() / "m.mp4"), InputError);
  EXPECT_THROW(write_movie({tmp.path() / "missing.png"}, tmp.path() / "m.mp4"), InputError);
  for (const auto& e : fs::directory_iterator(tmp.path())) EXPECT_NE(e.path().extension(), ".mp4") << e.path();
}

}  // namespace
}  // namespace rootdem::render
