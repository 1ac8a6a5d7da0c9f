#pragma once
// Why segmentation dropped a thresholded object: every pixel the threshold found and the filters
// removed carries one reason, shown by the debug overlay and counted in the JSON.
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>

namespace rootdem::analysis {

enum class RemovalReason : std::uint8_t {
  kept = 0,
  speck,         // smaller than a few root widths
  debris,        // far smaller than the largest root-like object
  compact,       // not elongated (a blob, a ring), not recognised as anything else
  border,        // runs along the image border (the edge of a scan)
  frame,         // runs along the edge of the substrate (tray, box or paper edge)
  straight_edge, // a long straight line: a scan edge, a frame bar, the surface of agar
  disc_marker,   // a calibration disc, whole or cut by the image border
  label,         // a label, a ruler or handwriting
  seed,          // a thick compact blob (a seed, a root crown)
  shoot,         // green plant tissue
  above_surface, // above the surface line of agar or soil: cotyledons, shoots, the lid
  excluded,      // outside the --roi or above --exclude-above-y
  stem,          // a cut stem on a root crown: a thick even ribbon at the crown's top
};
inline constexpr int kRemovalReasons = 14;

const char* to_string(RemovalReason r);
// BGR colour of the reason in the debug overlay.
cv::Scalar overlay_colour(RemovalReason r);

// Objects (8-connected groups of removed pixels) per reason; index = static_cast<int>(reason).
using RemovalCounts = std::array<int, kRemovalReasons>;

// Sets `reasons` to `why` wherever `pixels` is set and no reason has been given yet.
void mark_removed(cv::Mat& reasons, const cv::Mat& pixels, RemovalReason why);

// Copies the reasons of `more` where `reasons` has none yet.
void merge_removed(cv::Mat& reasons, const cv::Mat& more);

// Objects (8-connected) of each reason in a reason image.
RemovalCounts count_removed_objects(const cv::Mat& reasons);

}  // namespace rootdem::analysis
