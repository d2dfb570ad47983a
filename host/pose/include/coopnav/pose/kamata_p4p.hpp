// coopnav/pose/kamata_p4p.hpp — Kamata's analytic P4P (thesis §2.6, Eq. 2.34–2.74)
// followed by the SVD re-orthonormalisation of the rotation (Eq. 4.1–4.2).
//
// Given four coplanar, non-collinear model points p_marker_m[0..3] (metres, in the
// marker frame) and their undistorted normalised image coordinates (x/z, y/z in
// the OpenCV camera frame: z forward, x right, y down), returns T_camera_marker,
// the pose of the marker in the camera frame. One closed-form solution, no
// iteration, no choice between candidate solutions.
//
// Sign convention. The thesis's camera looks along -z: its ideal image point is
// J = -k·B/Bz and an image point (Fx, Fy) is the ray (Fx, Fy, -k). OpenCV's camera
// looks along +z with unit focal length in normalised coordinates. Substituting
// k = -1 makes every formula of Eq. 2.52–2.74 hold verbatim for OpenCV's camera,
// so the code below uses the thesis's formulas and symbols with kThesisFocal = -1.
//
// All calls: O(1) (a fixed number of flops and one 3x3 SVD), no allocation, no
// exceptions, real-time safe (may run in the host's RT loop).
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace coopnav::pose {

inline constexpr std::size_t kP4PPointCount = 4;

using ModelPoints = std::array<Eigen::Vector3d, kP4PPointCount>;  // marker frame, metres
using ImagePoints = std::array<Eigen::Vector2d, kP4PPointCount>;  // normalised (x/z, y/z)

// Every outcome of solve_kamata_p4p(). Only kOk comes with a pose.
enum class P4PStatus : std::uint8_t {
  kOk = 0,
  kNonFiniteInput,      // a coordinate is NaN or infinite
  kModelCollinear,      // three of the four model points are (nearly) collinear or coincide
  kModelNotPlanar,      // the fourth model point is off the plane of the first three
  kMarkerEdgeOn,        // all image rays lie in one plane through the camera centre
  kDegenerateB9,        // b9 ≈ 0 (Eq. 2.64), e.g. P0 and P1 have the same image
  kFieldOfViewTooWide,  // an image ray is >= 90° from P0's ray: the ideal camera {B} cannot see it
  kPointBehindCamera,   // the solution puts a model point at depth <= 0
};

const char* to_string(P4PStatus s) noexcept;

// Thresholds of the degeneracy tests (dimensionless).
struct P4PTolerances {
  // Model triangle area / (longest side)^2 below this: collinear.
  double min_model_triangle_shape = 1e-6;
  // |distance of P3 from the plane P0 P1 P2| / (longest side) above this: not planar.
  double max_model_plane_offset = 1e-6;
  // max over triples of |det[r_i r_j r_k]| / (|r_i||r_j||r_k|) below this: edge-on.
  double min_image_ray_volume = 1e-9;
  // b9 ≈ 0 (Eq. 2.64) when |b9| / (|b8| + |b9|) is below min_b9_ratio, or when
  // its factor |Bx1| (P1's ideal image, the tangent of the angle between the
  // rays of P0 and P1) is below min_b9_factor_Bx1.
  double min_b9_ratio = 1e-9;
  double min_b9_factor_Bx1 = 1e-7;
  // Model points must lie at least this deep in front of the camera (metres).
  double min_depth_m = 1e-6;
};

// Kamata's P4P: T_camera_marker = CTB · BTA · ATR (Eq. 2.34), rotation
// re-orthonormalised by SVD (Eq. 4.1–4.2). On any status but kOk,
// T_camera_marker is left untouched.
P4PStatus solve_kamata_p4p(const ModelPoints& p_marker_m, const ImagePoints& xn, Eigen::Isometry3d& T_camera_marker,
                           const P4PTolerances& tol = P4PTolerances{}) noexcept;

// The nearest rotation (Frobenius norm) to a 3x3 matrix: R = U D V^T (Eq. 4.1)
// with D forced to the identity (Eq. 4.2); if det(U V^T) < 0 the last column of
// U is negated so the result is a proper rotation. O(1), no allocation.
Eigen::Matrix3d orthonormalize_rotation(const Eigen::Matrix3d& m) noexcept;

}  // namespace coopnav::pose
