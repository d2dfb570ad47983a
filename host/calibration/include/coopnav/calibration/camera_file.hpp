// coopnav/calibration/camera_file.hpp — the calibrated camera as OpenCV
// FileStorage YAML: camera_matrix (3x3), distortion_coefficients (1x5:
// k1 k2 p1 p2 k3), image_width, image_height, rms (px), the keys
// cv::FileStorage and OpenCV's own calibration samples use.
//
// Not real-time code (file I/O); start-up only.
#pragma once

#include <string>

#include "coopnav/common/camera_model.hpp"

namespace coopnav::calibration {

// Writes `camera` and `rms_px`; throws std::runtime_error naming the path when
// the file cannot be written.
void write_camera_file(const std::string& path, const CameraIntrinsics& camera, double rms_px);

// Reads a file written by write_camera_file (or by OpenCV's samples); throws
// std::runtime_error naming the path and the missing or malformed key.
CameraIntrinsics read_camera_file(const std::string& path, double* rms_px = nullptr);

}  // namespace coopnav::calibration
