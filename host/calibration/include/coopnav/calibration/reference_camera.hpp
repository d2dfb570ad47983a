// coopnav/calibration/reference_camera.hpp — the camera `coopnav calibrate
// --render-views` renders its example views with, and the calibration tests'
// ground truth: a 640 x 480 webcam with moderate barrel distortion (OpenCV's
// model, k3 = 0). A plain value, O(1).
#pragma once

#include "coopnav/common/camera_model.hpp"

namespace coopnav::calibration {

inline CameraIntrinsics reference_webcam_640x480() noexcept {
  CameraIntrinsics k;
  k.fx = 520.0;
  k.fy = 515.0;
  k.cx = 322.5;
  k.cy = 236.0;
  k.k1 = -0.12;
  k.k2 = 0.03;
  k.p1 = 0.0008;
  k.p2 = -0.0006;
  k.width_px = 640;
  k.height_px = 480;
  return k;
}

}  // namespace coopnav::calibration
