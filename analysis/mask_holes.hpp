#pragma once
// Filling holes: background regions enclosed by foreground (not touching the image border).
#include <opencv2/core.hpp>

namespace rootdem::analysis {

// Sets to 255 every background region of `mask` (CV_8UC1, 0/255) enclosed by foreground - not
// touching the image border - whose boundary encloses at most `max_area_px` (negative: no limit).
void fill_holes(cv::Mat& mask, double max_area_px);

// The mask with its solid holes filled: holes up to `max_area` whose mean `feature` value (the
// 8-bit image segmentation thresholded, roots bright) is at least 60 % of the way from the
// background's (the mean off the mask) to the mask's; the haze of root hairs between two roots
// stays below that. The line filter sees a thick object's rim, not its inside. Returns the mask
// itself (the same data) when it has no hole of that size.
cv::Mat fill_solid_holes(const cv::Mat& mask, const cv::Mat& feature, double max_area);

}  // namespace rootdem::analysis
