// coopnav/vision/rhombus_membership.hpp — "does this pixel belong to the
// rhombus marker?" (thesis §4.4: the marker has a characteristic colour).
//
// The membership score is linear in the pixel value,
//   score = w_b·B + w_g·G + w_r·R + bias   (CV_8UC3, BGR)
//   score = w_gray·I + bias                (CV_8UC1),
// and a pixel is inside when score > threshold. Linearity matters: a pixel
// that an edge crosses has a score that is the coverage-weighted mean of the
// two sides', which is what the sub-pixel boundary search interpolates.
//
// Header only; every call O(1), no allocation, real-time safe.
#pragma once

#include <opencv2/core.hpp>

namespace coopnav::vision {

struct RhombusMembership {
  float weight_b = -0.5f, weight_g = -0.5f, weight_r = 1.0f;  // for CV_8UC3
  float weight_gray = 1.0f;                                   // for CV_8UC1
  float bias = 0.0f;
  float threshold = 60.0f;  // gray levels of score

  // A saturated red marker on any neutral (gray, white, black) surround:
  // score = R - (G + B) / 2, which a lighting gain scales but does not move across 0.
  static RhombusMembership red_on_neutral(float threshold = 60.0f) noexcept {
    return {-0.5f, -0.5f, 1.0f, 1.0f, 0.0f, threshold};
  }
  // A dark marker on a light surround in a gray image: score = 255 - I.
  static RhombusMembership dark_on_light_gray(float threshold = 128.0f) noexcept {
    return {0.0f, 0.0f, 0.0f, -1.0f, 255.0f, threshold};
  }
};

// Score of pixel (u, v); the caller guarantees 0 <= u < cols, 0 <= v < rows and
// an image of type CV_8UC3 or CV_8UC1.
inline float membership_score(const cv::Mat& image, int u, int v, const RhombusMembership& m) noexcept {
  if (image.type() == CV_8UC3) {
    const cv::Vec3b& p = image.ptr<cv::Vec3b>(v)[u];
    return m.weight_b * static_cast<float>(p[0]) + m.weight_g * static_cast<float>(p[1]) +
           m.weight_r * static_cast<float>(p[2]) + m.bias;
  }
  return m.weight_gray * static_cast<float>(image.ptr<unsigned char>(v)[u]) + m.bias;
}

inline bool is_member(const cv::Mat& image, int u, int v, const RhombusMembership& m) noexcept {
  return membership_score(image, u, v, m) > m.threshold;
}

inline bool supported_marker_image(const cv::Mat& image) noexcept {
  return (image.type() == CV_8UC3 || image.type() == CV_8UC1) && image.rows > 0 && image.cols > 0;
}

}  // namespace coopnav::vision
