#include "analysis/image_io.hpp"

#include <fstream>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <system_error>
#include <vector>

#include "analysis/image_header.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace rootdem::analysis {

namespace fs = std::filesystem;

namespace {

std::string one_decimal(double v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << v;
  return out.str();
}

constexpr const char* kAllowed = "allowed PNG, JPEG or TIFF images (8 or 16 bit, grey or colour)";

std::vector<unsigned char> read_file(const fs::path& path, const ImageLimits& limits) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string() + ": file not found");
  if (fs::is_directory(path, ec)) throw InputError(path.string() + ": is a directory, " + kAllowed);
  const auto size = fs::file_size(path, ec);
  if (ec) throw EnvironmentError(path.string() + ": cannot read (" + ec.message() + ")");
  if (size == 0) throw InputError(path.string() + ": empty file, " + kAllowed);
  const double megabytes = static_cast<double>(size) / (1024.0 * 1024.0);
  if (megabytes > limits.max_file_megabytes)
    throw InputError(path.string() + ": file is " + one_decimal(megabytes) + " MB, allowed at most " +
                     one_decimal(limits.max_file_megabytes) + " MB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw EnvironmentError(path.string() + ": cannot open file");
  std::vector<unsigned char> bytes(size);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in) throw EnvironmentError(path.string() + ": read error");
  return bytes;
}

void check_pixel_count(const fs::path& path, long long width, long long height, const ImageLimits& limits) {
  if (width < 1 || height < 1)
    throw InputError(path.string() + ": image is " + std::to_string(width) + " x " + std::to_string(height) +
                     " px, allowed at least 1 x 1 px");
  const double megapixels = static_cast<double>(width) * static_cast<double>(height) / 1e6;
  if (megapixels > limits.max_megapixels)
    throw InputError(path.string() + ": image is " + std::to_string(width) + " x " + std::to_string(height) +
                     " px (" + one_decimal(megapixels) + " MP), allowed at most " + one_decimal(limits.max_megapixels) +
                     " MP (--max-megapixels)");
}

cv::Mat stretch_to_8bit(const cv::Mat& image) {
  double lo = 0, hi = 0;
  cv::minMaxLoc(image.reshape(1), &lo, &hi);
  cv::Mat out;
  if (!(hi > lo)) {
    image.convertTo(out, CV_8U, 0.0, hi > 0 ? 255.0 : 0.0);
  } else {
    image.convertTo(out, CV_8U, 255.0 / (hi - lo), -lo * 255.0 / (hi - lo));
  }
  return out;
}

// BMP and PNM, the formats beside PNG, JPEG and TIFF that OpenCV decodes with its own code. Every
// other signature is refused before any decoder sees it: OpenCV would hand it to each of its
// codecs in turn, and some (GDCM's DICOM reader) abort the whole process on a malformed file
// instead of reporting it (fuzz finding, tests/fuzz/regressions/image_decode).
bool is_bmp_or_pnm(const std::vector<unsigned char>& b) {
  if (b.size() < 2) return false;
  return (b[0] == 'B' && b[1] == 'M') || (b[0] == 'P' && b[1] >= '1' && b[1] <= '6');
}

}  // namespace

LoadedImage load_image(const fs::path& path, const ImageLimits& limits) {
  const std::vector<unsigned char> bytes = read_file(path, limits);
  LoadedImage loaded;
  loaded.format = "other";
  if (const std::optional<ImageHeader> header = parse_image_header(bytes, path)) {
    loaded.format = header->format;
    check_pixel_count(path, header->width, header->height, limits);
    if (!header->complete)
      throw InputError(path.string() + ": truncated " + header->format + " file (ends before its last " +
                       (header->format == "jpeg" ? "marker" : header->format == "png" ? "chunk" : "strip") + "), " +
                       kAllowed);
    loaded.px_per_mm = header->px_per_mm;
  } else if (!is_bmp_or_pnm(bytes)) {
    throw InputError(path.string() + ": not a readable image, " + kAllowed);
  }
  cv::Mat decoded;
  try {
    decoded = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(path.string() + ": cannot decode (" + e.err + "), " + kAllowed);
  }
  if (decoded.empty()) throw InputError(path.string() + ": not a readable image, " + kAllowed);
  check_pixel_count(path, decoded.cols, decoded.rows, limits);
  loaded.source_channels = decoded.channels();
  loaded.source_bit_depth = decoded.depth() == CV_8U || decoded.depth() == CV_8S ? 8
                            : decoded.depth() == CV_16U || decoded.depth() == CV_16S ? 16
                                                                                     : 32;

  cv::Mat colour;
  switch (decoded.channels()) {
    case 1: colour = decoded; break;
    case 2: cv::extractChannel(decoded, colour, 0); break;
    case 3: colour = decoded; break;
    case 4: cv::cvtColor(decoded, colour, cv::COLOR_BGRA2BGR); break;
    default:
      throw InputError(path.string() + ": " + std::to_string(decoded.channels()) + " channels, allowed 1 to 4");
  }
  loaded.pixels = colour.depth() == CV_8U ? colour : stretch_to_8bit(colour);
  return loaded;
}

cv::Mat mask_foreground(const cv::Mat& pixels, bool invert) {
  cv::Mat grey;
  if (pixels.channels() == 3) {
    cv::cvtColor(pixels, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = pixels;
  }
  double lo = 0, hi = 0;
  cv::minMaxLoc(grey, &lo, &hi);
  cv::Mat fg;
  if (hi > lo) {
    const double mid = 0.5 * (lo + hi);
    fg = invert ? grey < mid : grey > mid;
  } else {
    fg = cv::Mat(grey.size(), CV_8UC1, cv::Scalar((hi > 0) != invert ? 255 : 0));
  }
  return fg;
}

void write_png_atomic(const fs::path& path, const cv::Mat& image) {
  std::vector<unsigned char> png;
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, png);
  } catch (const cv::Exception& e) {
    throw InputError(path.string() + ": cannot encode PNG (" + e.err + ")");
  }
  if (!ok) throw InputError(path.string() + ": cannot encode PNG");
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace rootdem::analysis
