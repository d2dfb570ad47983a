#include <CppUTest/TestHarness.h>

#include "coopnav/common/camera_model.hpp"

using coopnav::CameraIntrinsics;

namespace {
CameraIntrinsics distortedCamera() {
  CameraIntrinsics k;
  k.fx = 500;
  k.fy = 510;
  k.cx = 320;
  k.cy = 240;
  k.k1 = -0.2;
  k.k2 = 0.05;
  k.p1 = 0.001;
  k.p2 = -0.0015;
  k.width_px = 640;
  k.height_px = 480;
  return k;
}
}  // namespace

TEST_GROUP(CameraModel){};

TEST(CameraModel, ProjectsThePrincipalRayToThePrincipalPoint) {
  Eigen::Vector2d uv;
  CHECK_TRUE(coopnav::project(distortedCamera(), {0, 0, 2}, uv));
  DOUBLES_EQUAL(320, uv.x(), 1e-12);
  DOUBLES_EQUAL(240, uv.y(), 1e-12);
}

TEST(CameraModel, RefusesPointsBehindTheCamera) {
  Eigen::Vector2d uv(-1, -1);
  CHECK_FALSE(coopnav::project(distortedCamera(), {0.1, 0.1, -1}, uv));
  DOUBLES_EQUAL(-1, uv.x(), 0);
}

TEST(CameraModel, UnprojectInvertsProjectWithDistortion) {
  const CameraIntrinsics k = distortedCamera();
  const Eigen::Vector3d p(0.3, -0.2, 1.5);
  Eigen::Vector2d uv;
  CHECK_TRUE(coopnav::project(k, p, uv));
  const Eigen::Vector3d ray = coopnav::unproject(k, uv);
  DOUBLES_EQUAL(p.x() / p.z(), ray.x(), 1e-9);
  DOUBLES_EQUAL(p.y() / p.z(), ray.y(), 1e-9);
}
