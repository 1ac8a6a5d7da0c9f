// Loading images of every kind the analysis accepts, refusing the ones it must, writing PNGs.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "analysis/image_io.hpp"
#include "common/error.hpp"
#include "tests/support/temp_dir.hpp"

namespace rootdem::analysis {
namespace {

using test::TempDir;
using test::read_bytes;
using test::write_bytes;

std::string encode(const std::string& ext, const cv::Mat& img, const std::vector<int>& params = {}) {
  std::vector<unsigned char> buf;
  EXPECT_TRUE(cv::imencode(ext, img, buf, params));
  return std::string(buf.begin(), buf.end());
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char c : bytes) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string png_chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// The error must name the file and say what is allowed.
void expect_input_error(const std::filesystem::path& path, const std::string& what) {
  try {
    (void)load_image(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path.string() + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

cv::Mat gradient(int w, int h, int type) {
  cv::Mat g(h, w, CV_32F);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) g.at<float>(y, x) = static_cast<float>(x + y) / static_cast<float>(w + h - 2);
  cv::Mat out;
  g.convertTo(out, type, type == CV_16U ? 4095.0 : 255.0);
  return out;
}

TEST(LoadImage, EightBitGreyPng) {
  TempDir dir("io");
  write_bytes(dir / "g.png", encode(".png", gradient(40, 30, CV_8U)));
  const LoadedImage img = load_image(dir / "g.png");
  EXPECT_EQ(img.format, "png");
  EXPECT_EQ(img.pixels.type(), CV_8UC1);
  EXPECT_EQ(img.pixels.size(), cv::Size(40, 30));
  EXPECT_FALSE(img.px_per_mm);
}

TEST(LoadImage, SixteenBitIsStretchedToItsRange) {
  TempDir dir("io");
  write_bytes(dir / "g16.png", encode(".png", gradient(64, 64, CV_16U)));  // 12-bit data in 16 bits
  const LoadedImage img = load_image(dir / "g16.png");
  EXPECT_EQ(img.source_bit_depth, 16);
  EXPECT_EQ(img.pixels.type(), CV_8UC1);
  double lo, hi;
  cv::minMaxLoc(img.pixels, &lo, &hi);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 255);
}

TEST(LoadImage, ColourJpegAndAlphaPng) {
  TempDir dir("io");
  cv::Mat colour(50, 60, CV_8UC3, cv::Scalar(200, 60, 40));
  write_bytes(dir / "c.jpg", encode(".jpg", colour));
  const LoadedImage jpg = load_image(dir / "c.jpg");
  EXPECT_EQ(jpg.format, "jpeg");
  EXPECT_EQ(jpg.pixels.type(), CV_8UC3);
  cv::Mat rgba(20, 30, CV_8UC4, cv::Scalar(10, 20, 30, 128));
  write_bytes(dir / "a.png", encode(".png", rgba));
  const LoadedImage png = load_image(dir / "a.png");
  EXPECT_EQ(png.source_channels, 4);
  EXPECT_EQ(png.pixels.type(), CV_8UC3);
}

TEST(LoadImage, SixteenBitTiffWithResolution) {
  TempDir dir("io");
  const std::vector<int> params{cv::IMWRITE_TIFF_RESUNIT, 2, cv::IMWRITE_TIFF_XDPI, 600, cv::IMWRITE_TIFF_YDPI, 600};
  ASSERT_TRUE(cv::imwrite((dir / "t.tif").string(), gradient(32, 32, CV_16U), params));
  const LoadedImage img = load_image(dir / "t.tif");
  EXPECT_EQ(img.format, "tiff");
  EXPECT_EQ(img.source_bit_depth, 16);
  ASSERT_TRUE(img.px_per_mm);
  EXPECT_NEAR(*img.px_per_mm, 600 / 25.4, 1e-6);
}

TEST(LoadImage, PngPhysChunkGivesTheScale) {
  TempDir dir("io");
  std::string png = encode(".png", gradient(16, 16, CV_8U));
  const std::string phys = png_chunk("pHYs", be32(11811) + be32(11811) + std::string(1, '\x01'));  // 300 dpi
  png.insert(8 + 25, phys);  // after the signature and IHDR
  write_bytes(dir / "p.png", png);
  const LoadedImage img = load_image(dir / "p.png");
  ASSERT_TRUE(img.px_per_mm);
  EXPECT_NEAR(*img.px_per_mm, 11.811, 1e-9);
}

TEST(LoadImage, JfifDensityGivesTheScale) {
  TempDir dir("io");
  std::string jpg = encode(".jpg", gradient(16, 16, CV_8U));
  ASSERT_EQ(jpg.substr(6, 5), std::string("JFIF\0", 5));
  jpg[13] = 1;                          // dots per inch
  jpg[14] = 0, jpg[15] = char(200);     // 200 x 200 dpi
  jpg[16] = 0, jpg[17] = char(200);
  write_bytes(dir / "d.jpg", jpg);
  const LoadedImage img = load_image(dir / "d.jpg");
  ASSERT_TRUE(img.px_per_mm);
  EXPECT_NEAR(*img.px_per_mm, 200 / 25.4, 1e-9);
}

TEST(LoadImage, HugeImageIsRefusedFromItsHeader) {
  TempDir dir("io");
  // A PNG header claiming 20000 x 10000 px (200 MP) with no pixel data: nothing is decoded.
  std::string ihdr = be32(20000) + be32(10000) + std::string("\x08\x00\x00\x00\x00", 5);
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IEND", "");
  write_bytes(dir / "huge.png", png);
  expect_input_error(dir / "huge.png", "(200.0 MP), allowed at most 100.0 MP");
  ImageLimits roomy;
  roomy.max_megapixels = 500;
  EXPECT_THROW(load_image(dir / "huge.png", roomy), InputError);  // passes the size check, has no data
}

TEST(LoadImage, TruncatedJpegIsRefused) {
  TempDir dir("io");
  const std::string jpg = encode(".jpg", gradient(200, 200, CV_8U));
  write_bytes(dir / "cut.jpg", jpg.substr(0, jpg.size() / 2));
  expect_input_error(dir / "cut.jpg", "truncated jpeg file");
}

TEST(LoadImage, BytesAfterTheJpegEndAreAccepted) {
  TempDir dir("io");
  write_bytes(dir / "tail.jpg", encode(".jpg", gradient(64, 64, CV_8U)) + std::string(10000, '\0'));
  EXPECT_EQ(load_image(dir / "tail.jpg").pixels.size(), cv::Size(64, 64));
}

TEST(LoadImage, TruncatedPngIsRefused) {
  TempDir dir("io");
  const std::string png = encode(".png", gradient(200, 200, CV_8U));
  write_bytes(dir / "cut.png", png.substr(0, png.size() - 30));
  expect_input_error(dir / "cut.png", "truncated png file");
}

TEST(LoadImage, CorruptJpegHeaderIsRefused) {
  TempDir dir("io");
  std::string jpg = encode(".jpg", gradient(64, 64, CV_8U));
  for (std::size_t i = 2; i + 1 < jpg.size(); ++i)
    if (static_cast<unsigned char>(jpg[i]) == 0xFF && static_cast<unsigned char>(jpg[i + 1]) == 0xC0) {
      jpg[i] = 0x12;  // destroy the frame header's marker
      break;
    }
  write_bytes(dir / "bad.jpg", jpg);
  expect_input_error(dir / "bad.jpg", "malformed JPEG file");
  write_bytes(dir / "junk.jpg", std::string("\xFF\xD8\xFF", 3) + std::string(500, '\x37'));
  expect_input_error(dir / "junk.jpg", "malformed JPEG file");
}

TEST(LoadImage, NonImageEmptyMissingAndDirectory) {
  TempDir dir("io");
  write_bytes(dir / "notes.png", "these are not pixels\n");
  expect_input_error(dir / "notes.png", "not a readable image, allowed PNG, JPEG or TIFF");
  write_bytes(dir / "empty.png", "");
  expect_input_error(dir / "empty.png", "empty file");
  expect_input_error(dir / "missing.png", "file not found");
  expect_input_error(dir.path(), "is a directory");
}

// Fuzz finding (image_decode harness): a malformed DICOM file made OpenCV's GDCM decoder fail an
// assertion and abort the process. Formats the analysis does not read never reach a decoder.
TEST(LoadImage, UnreadFormatsAreRefusedBeforeAnyDecoderSeesThem) {
  TempDir dir("io");
  std::string dicom(128, '\0');
  dicom += "DICM";
  dicom += std::string("\x02\x00\x10\x00UI\xff\x7f", 8);
  write_bytes(dir / "scan.dcm", dicom);
  expect_input_error(dir / "scan.dcm", "not a readable image, allowed PNG, JPEG or TIFF");
  write_bytes(dir / "fuzzed.png", read_bytes(std::filesystem::path(ROOTDEM_SOURCE_DIR) /
                                             "tests/fuzz/regressions/image_decode/gdcm_assertion_abort"));
  expect_input_error(dir / "fuzzed.png", "not a readable image, allowed PNG, JPEG or TIFF");
  // BMP and PNM are still read.
  write_bytes(dir / "grey.pgm", encode(".pgm", gradient(8, 6, CV_8U)));
  EXPECT_EQ(load_image(dir / "grey.pgm").pixels.cols, 8);
  write_bytes(dir / "grey.bmp", encode(".bmp", gradient(8, 6, CV_8UC1)));
  EXPECT_EQ(load_image(dir / "grey.bmp").pixels.rows, 6);
}

TEST(MaskForeground, MidpointOfTheImagesRange) {
  cv::Mat m = (cv::Mat_<unsigned char>(1, 4) << 0, 1, 1, 0);
  EXPECT_EQ(cv::countNonZero(mask_foreground(m)), 2);
  EXPECT_EQ(cv::countNonZero(mask_foreground(m, true)), 2);
  cv::Mat lossy = (cv::Mat_<unsigned char>(1, 4) << 3, 250, 120, 140);
  EXPECT_EQ(cv::countNonZero(mask_foreground(lossy)), 2);
  EXPECT_EQ(cv::countNonZero(mask_foreground(cv::Mat(3, 3, CV_8UC1, cv::Scalar(255)))), 9);
  EXPECT_EQ(cv::countNonZero(mask_foreground(cv::Mat::zeros(3, 3, CV_8UC1))), 0);
}

TEST(WritePng, AtomicAndReadable) {
  TempDir dir("io");
  const cv::Mat img = gradient(20, 10, CV_8U);
  write_png_atomic(dir / "out.png", img);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);  // no temporary left behind
  const cv::Mat back = cv::imread((dir / "out.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(cv::countNonZero(back != img), 0);
  EXPECT_THROW(write_png_atomic(dir / "no" / "such" / "dir" / "x.png", cv::Mat()), InputError);
}

}  // namespace
}  // namespace rootdem::analysis
