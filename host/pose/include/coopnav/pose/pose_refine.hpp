// coopnav/pose/pose_refine.hpp — a small Gauss–Newton refinement of a marker
// pose on the four reprojection errors (used when Kamata's closed form,
// which uses only part of the eight image coordinates' information, is less
// accurate than OpenCV's IPPE).
//
// Minimises sum_i |pi(T · p_i) - x_i|^2 over the six pose parameters (left
// perturbation T <- exp(xi) · T), in normalised image coordinates, with
// Levenberg–Marquardt damping (undamped Gauss–Newton stalls on the first
// rejected step; measured in tests/bench/bench_p4p.cpp). A fixed number of
// iterations, each: 8x6 Jacobian, 6x6 normal equations solved by LDLT.
// O(iterations), no allocation, no exceptions, real-time safe.
#pragma once

#include <Eigen/Geometry>

#include "coopnav/pose/kamata_p4p.hpp"

namespace coopnav::pose {

inline constexpr int kDefaultRefineIterations = 10;

// Root-mean-square reprojection error (normalised units) of T_camera_marker;
// +infinity if a point is not in front of the camera. O(1).
double reprojection_rms(const ModelPoints& p_marker_m, const ImagePoints& xn,
                        const Eigen::Isometry3d& T_camera_marker) noexcept;

// Refines T_camera_marker in place. A step that would put a point behind the
// camera or raise the error is not taken (the damping grows instead). Returns
// the final reprojection RMS (normalised units); it never exceeds the initial one.
double refine_pose_gauss_newton(const ModelPoints& p_marker_m, const ImagePoints& xn,
                                Eigen::Isometry3d& T_camera_marker, int iterations = kDefaultRefineIterations) noexcept;

}  // namespace coopnav::pose
