#pragma once
// The Euclidean distance map of a binary mask, exploiting that roots cover a small part of an image.
#include <opencv2/core.hpp>

namespace rootdem::analysis {

// Euclidean distance of every foreground pixel to the nearest background pixel (CV_32F, 0 on the
// background), the image's outside counting as background. Exact: the square root, rounded to
// float, of the smallest integer squared distance (the value of OpenCV's DIST_MASK_PRECISE).
cv::Mat distance_to_background(const cv::Mat& mask);

}  // namespace rootdem::analysis
