// DLT homography (Eq. 3.28, a33 = 1 of footnote 7, Hartley normalisation)
// against cv::findHomography(method 0).
#include <limits>
#include <random>
#include <vector>

#include <CppUTest/TestHarness.h>
#include <opencv2/calib3d.hpp>

#include "coopnav/vision/homography.hpp"

namespace {

using coopnav::vision::apply_homography;
using coopnav::vision::estimate_homography;
using coopnav::vision::HomographyStatus;

// A floor -> image homography of a tilted camera (metres -> pixels).
Eigen::Matrix3d true_floor_to_image() {
  Eigen::Matrix3d H;
  H << -310.0, 95.0, 410.0, -30.0, -60.0, 520.0, -0.28, 0.05, 1.0;
  return H;
}

std::vector<Eigen::Vector2d> floor_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0.2, 0.9), y(-0.4, 0.4);
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = 0; i < n; ++i) pts.emplace_back(x(rng), y(rng));
  return pts;
}

std::vector<Eigen::Vector2d> mapped(const Eigen::Matrix3d& H, const std::vector<Eigen::Vector2d>& pts) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : pts) {
    Eigen::Vector2d q;
    CHECK(apply_homography(H, p, q));
    out.push_back(q);
  }
  return out;
}

Eigen::Matrix3d opencv_homography(const std::vector<Eigen::Vector2d>& src, const std::vector<Eigen::Vector2d>& dst) {
  std::vector<cv::Point2d> s, d;
  for (const auto& p : src) s.emplace_back(p.x(), p.y());
  for (const auto& p : dst) d.emplace_back(p.x(), p.y());
  const cv::Mat H = cv::findHomography(s, d, 0);
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = H.at<double>(r, c);
  }
  return out;
}

// cv::findHomography converts its input to 32-bit floats; noise-free pairs
// for comparing with it are therefore made exactly representable in float
// (rounding the mapped points moves them by < 1e-4 px, far below any noise).
std::vector<Eigen::Vector2d> float_exact(std::vector<Eigen::Vector2d> pts) {
  for (auto& p : pts)
    p = Eigen::Vector2d(static_cast<double>(static_cast<float>(p.x())), static_cast<double>(static_cast<float>(p.y())));
  return pts;
}

double relative_difference(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).norm() / b.norm(); }

}  // namespace

TEST_GROUP(FloorHomography){};

TEST(FloorHomography, RecoversTheTrueHomographyFromNoiseFreePoints) {
  const Eigen::Matrix3d H_true = true_floor_to_image();
  for (const std::size_t n : {4u, 6u, 30u}) {
    const auto floor = floor_points(n, static_cast<unsigned>(n));
    Eigen::Matrix3d H;
    CHECK(estimate_homography(floor, mapped(H_true, floor), H) == HomographyStatus::kOk);
    CHECK(relative_difference(H, H_true) < 1e-9);
  }
}

TEST(FloorHomography, AgreesWithOpenCvOnNoiseFreePoints) {
  for (const std::size_t n : {4u, 6u, 30u}) {
    const auto floor = float_exact(floor_points(n, static_cast<unsigned>(n)));
    const auto image = float_exact(mapped(true_floor_to_image(), floor));
    Eigen::Matrix3d H;
    CHECK(estimate_homography(floor, image, H) == HomographyStatus::kOk);
    CHECK(relative_difference(H, opencv_homography(floor, image)) < 1e-6);
  }
}

TEST(FloorHomography, ImageToFloorDirectionAgreesWithOpenCvToo) {
  const auto floor = float_exact(floor_points(12, 3));
  const auto image = float_exact(mapped(true_floor_to_image(), floor));
  Eigen::Matrix3d H_floor_image;
  CHECK(estimate_homography(image, floor, H_floor_image) == HomographyStatus::kOk);
  CHECK(relative_difference(H_floor_image, opencv_homography(image, floor)) < 1e-6);
}

TEST(FloorHomography, ScaleIsFixedByA33EqualsOne) {
  const auto floor = floor_points(8, 5);
  const auto image = mapped(2.5 * true_floor_to_image(), floor);  // same map, other scale
  Eigen::Matrix3d H;
  CHECK(estimate_homography(floor, image, H) == HomographyStatus::kOk);
  DOUBLES_EQUAL(1.0, H(2, 2), 1e-15);
}

TEST(FloorHomography, NoisyPointsGiveALeastSquaresFitCloseToOpenCv) {
  const auto floor = floor_points(40, 9);
  auto image = mapped(true_floor_to_image(), floor);
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.3);  // pixels
  for (auto& p : image) p += Eigen::Vector2d(noise(rng), noise(rng));
  Eigen::Matrix3d H;
  CHECK(estimate_homography(floor, image, H) == HomographyStatus::kOk);
  // OpenCV adds a geometric-error refinement; the algebraic fit stays close.
  const Eigen::Matrix3d H_cv = opencv_homography(floor, image);
  for (const auto& p : floor_points(10, 77)) {
    Eigen::Vector2d a, b;
    CHECK(apply_homography(H, p, a));
    CHECK(apply_homography(H_cv, p, b));
    CHECK((a - b).norm() < 0.2);
  }
}

TEST(FloorHomography, FewerThanFourPointsIsAnError) {
  const auto floor = floor_points(3, 1);
  const auto image = mapped(true_floor_to_image(), floor);
  Eigen::Matrix3d H = Eigen::Matrix3d::Constant(7.0);
  CHECK(estimate_homography(floor, image, H) == HomographyStatus::kTooFewPoints);
  DOUBLES_EQUAL(7.0, H(0, 0), 0.0);  // untouched
  const auto four = floor_points(4, 1);
  CHECK(estimate_homography(four, image, H) == HomographyStatus::kTooFewPoints);  // sizes differ
}

TEST(FloorHomography, CollinearPointsAreDegenerate) {
  std::vector<Eigen::Vector2d> floor;
  for (int i = 0; i < 6; ++i) floor.emplace_back(0.1 * i, 0.2 + 0.05 * i);
  const auto image = mapped(true_floor_to_image(), floor);
  Eigen::Matrix3d H;
  CHECK(estimate_homography(floor, image, H) == HomographyStatus::kDegenerate);
}

TEST(FloorHomography, FourPointsWithThreeCollinearAreDegenerate) {
  const std::vector<Eigen::Vector2d> floor = {{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.0}, {0.3, 0.7}};
  const std::vector<Eigen::Vector2d> image = {{10, 10}, {200, 15}, {190, 180}, {20, 170}};
  Eigen::Matrix3d H;
  CHECK(estimate_homography(floor, image, H) == HomographyStatus::kDegenerate);
}

TEST(FloorHomography, CoincidentPointsAreDegenerate) {
  const std::vector<Eigen::Vector2d> floor(5, Eigen::Vector2d(0.4, 0.1));
  const std::vector<Eigen::Vector2d> image(5, Eigen::Vector2d(100, 80));
  Eigen::Matrix3d H;
  CHECK(estimate_homography(floor, image, H) == HomographyStatus::kDegenerate);
}

TEST(FloorHomography, NonFiniteCoordinatesAreRejected) {
  auto floor = floor_points(5, 2);
  const auto image = mapped(true_floor_to_image(), floor);
  floor[2].x() = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3d H;
  CHECK(estimate_homography(floor, image, H) == HomographyStatus::kNonFinite);
  floor[2].x() = std::numeric_limits<double>::infinity();
  CHECK(estimate_homography(floor, image, H) == HomographyStatus::kNonFinite);
}

TEST(FloorHomography, PointOnTheVanishingLineMapsNowhere) {
  const Eigen::Matrix3d H = true_floor_to_image();
  // Third row . (x, y, 1) = 0: -0.28 x + 0.05 y + 1 = 0 at y = 0 -> x = 1 / 0.28.
  Eigen::Vector2d out(5.0, 5.0);
  CHECK_FALSE(apply_homography(H, Eigen::Vector2d(1.0 / 0.28, 0.0), out));
  DOUBLES_EQUAL(5.0, out.x(), 0.0);
}
