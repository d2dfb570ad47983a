// coopnav/pose/rhombus_marker_model.hpp — the rhombus marker's geometry and
// where it sits on the humanoid. The one definition the renderer (host/sim),
// the P4P model points and the humanoid pose share.
//
// Marker frame: origin at the rhombus centre, x to the right and y up as seen
// by someone facing the marker, z out of its face (towards that viewer).
// Humanoid frame: origin on the floor between the feet, x forward, y left, z up.
// The marker is on the humanoid's back, so it faces -x_humanoid.
//
// Header only; O(1), no allocation, real-time safe.
#pragma once

#include <Eigen/Geometry>

#include "coopnav/pose/kamata_p4p.hpp"

namespace coopnav::pose {

struct RhombusGeometry {
  double width_m = 0.20;   // horizontal diagonal (left vertex to right vertex)
  double height_m = 0.16;  // vertical diagonal (bottom vertex to top vertex)
};

// Vertices in the marker frame in perimeter order left, top, right, bottom —
// the order RhombusDetection reports them in the image.
inline ModelPoints rhombus_model_points(const RhombusGeometry& g) noexcept {
  return {Eigen::Vector3d(-g.width_m / 2, 0, 0), Eigen::Vector3d(0, g.height_m / 2, 0),
          Eigen::Vector3d(g.width_m / 2, 0, 0), Eigen::Vector3d(0, -g.height_m / 2, 0)};
}

struct MarkerMount {
  double centre_height_m = 0.35;  // marker centre above the floor
  double back_offset_m = 0.06;    // behind the humanoid's origin (the back's surface)
};

// T_humanoid_marker: marker x = -y_humanoid (the viewer's right), marker y =
// z_humanoid (up), marker z = -x_humanoid (out of the back).
inline Eigen::Isometry3d T_humanoid_marker(const MarkerMount& m) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, -1, -1, 0, 0, 0, 1, 0;
  T.translation() = Eigen::Vector3d(-m.back_offset_m, 0.0, m.centre_height_m);
  return T;
}

}  // namespace coopnav::pose
