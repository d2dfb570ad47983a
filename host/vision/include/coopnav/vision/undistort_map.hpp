// coopnav/vision/undistort_map.hpp — remove lens distortion from gray frames
// with a map built once: the distorted frame of a camera (OpenCV model k1, k2,
// p1, p2, k3) becomes the frame of its pinhole part (same fx, fy, cx, cy, same
// size), in which floor joints are straight lines again and the floor
// homography (floor_lines.hpp, Eq. 3.28) holds.
//
// Each output pixel (u, v) samples the input at the distorted position of its
// ray, K · distort_normalized(K^-1 (u, v)), bilinearly with 1/32-pixel weights
// (the same quantisation as cv::remap with a CV_16SC2 map from
// cv::initUndistortRectifyMap; results within one gray level of it, see
// tests/host/vision/test_undistort_map.cpp). Neighbours outside the input take
// `fill` (cv::BORDER_CONSTANT): choose a value the next step ignores (bright
// for dark joints). A row range limits the work to the rows a pipeline needs.
//
// Decimation d (1, 2, 3 ...): the output is (width / d) x (height / d), pixel
// (u', v') sampling the full-resolution position (d u' + (d - 1) / 2, d v' +
// (d - 1) / 2), i.e. the centre of its d x d block (for d = 2 the bilinear
// sample there is the block's mean). Its pinhole camera is decimated_pinhole();
// decimation_matrix() maps its pixels to full-resolution pixels. Without
// distortion the map is a plain decimation (a large webcam frame for a
// pipeline that does not need every pixel).
//
// Memory: 6 bytes per pixel (source column and row as int16, the 1/32 fraction
// pair as uint16) plus a 4 KiB weight table: 1.8 MiB at 640x480, 5.5 MiB at
// 1280x720. The constructor allocates and throws std::invalid_argument on a
// size outside [1, 32767] or a non-positive focal length (start-up code).
// apply(): O(pixels in the rows), no allocation, noexcept, real-time safe.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "coopnav/common/camera_model.hpp"

namespace coopnav::vision {

// Whether `k` has any distortion coefficient (k1, k2, p1, p2, k3) other than 0.
bool has_lens_distortion(const CameraIntrinsics& k) noexcept;

// `k` without its distortion: the pinhole camera an undistorted frame comes from.
CameraIntrinsics pinhole_part(const CameraIntrinsics& k) noexcept;

// The pinhole camera of a frame decimated by d from `k`'s pinhole part:
// fx / d, fy / d, (cx - (d - 1) / 2) / d, (cy - (d - 1) / 2) / d, size / d.
CameraIntrinsics decimated_pinhole(const CameraIntrinsics& k, int decimation) noexcept;

// Decimated pixel (u', v', 1) -> full-resolution pixel: [[d, 0, (d-1)/2], [0, d, (d-1)/2], [0, 0, 1]].
Eigen::Matrix3d decimation_matrix(int decimation) noexcept;

class UndistortMap {
 public:
  // decimation in [1, 8]; throws std::invalid_argument otherwise.
  UndistortMap(const CameraIntrinsics& k, std::uint8_t fill, int decimation = 1);

  // src: CV_8UC1 distorted frame of the camera's size; dst: CV_8UC1 of the
  // output size (the camera's / decimation), already allocated, not src. Rows [row_begin, row_end) of dst
  // are written (clamped to the image). False (nothing written) on a wrong
  // type or size.
  bool apply(const cv::Mat& src, cv::Mat& dst, int row_begin = 0, int row_end = 1 << 30) const noexcept;

  int width_px() const noexcept { return width_; }  // output
  int height_px() const noexcept { return height_; }

 private:
  int src_width_ = 0, src_height_ = 0;
  int width_ = 0, height_ = 0;
  std::uint8_t fill_ = 0;
  std::vector<std::int16_t> x0_, y0_;                            // top-left source neighbour of each output pixel
  std::vector<std::uint16_t> frac_;                              // (row fraction << 5) | column fraction, in 1/32 px
  std::array<std::array<std::uint16_t, 4>, 32 * 32> weights_{};  // w00 w01 w10 w11, sum 1024
};

}  // namespace coopnav::vision
