// Fuzz target: the floor line pipeline of host/vision on arbitrary images and
// detector settings: binarize (threshold.hpp) -> HoughDetector::detect
// (hough.hpp) -> refine_line (line_refine.hpp) -> image_lines_to_robot_floor
// (floor_lines.hpp) with the floor camera of config/sim.yaml.
//
// Invariants (each header's contract):
//  - detect() returns kOk, or kTooManySetPixels with no lines; at most
//    kMaxLinesPerFrame lines, sorted by votes, each with votes >
//    vote_threshold, bins inside the accumulator, rho and theta finite with
//    theta in [-theta_res / 2, pi) and |rho| within the image's diagonal
//    (+ one bin);
//  - refine_line keeps the line finite (changed or not);
//  - every floor line it converts is finite, rho_m >= 0, alpha in (-pi, pi];
//    converted + rejected = the lines handed in;
//  - no NaN anywhere; bounded time per image (libFuzzer -timeout, see CMakeLists.txt).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "coopnav/common/angles.hpp"
#include "coopnav/vision/floor_lines.hpp"
#include "coopnav/vision/hough.hpp"
#include "coopnav/vision/line_refine.hpp"
#include "coopnav/vision/threshold.hpp"
#include "fuzz_image.hpp"
#include "fuzz_support.hpp"

using namespace coopnav;
using coopnav::fuzz::Bytes;

namespace {

// The floor camera of config/sim.yaml (160 x 120, 75 deg pitch, 0.30 m up),
// as the pipeline's image -> floor map for every image size (scaled intrinsics).
Eigen::Matrix3d floor_map(int width_px, int height_px) {
  CameraIntrinsics k;
  k.width_px = width_px;
  k.height_px = height_px;
  k.fx = k.fy = 138.56406460551018 * width_px / 160.0;
  k.cx = (width_px - 1) / 2.0;
  k.cy = (height_px - 1) / 2.0;
  const double pitch = 75.0 * kPi / 180.0;
  // Camera z forward and down by `pitch`, x right (= robot -y), y down.
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);
  R.col(2) = Eigen::Vector3d(std::cos(pitch), 0, -std::sin(pitch));
  R.col(1) = R.col(2).cross(R.col(0));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0.10, 0.0, 0.30);
  Eigen::Matrix3d H_image_floor, H_floor_image;
  FUZZ_CHECK(
      vision::floor_homography_from_pose(k, T, H_image_floor, H_floor_image) == vision::FloorHomographyStatus::kOk,
      "the sim floor camera does not image the floor");
  return H_floor_image;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The first 6 bytes are settings when the input is not a PNM file; a PNM
  // file keeps the pipeline's own settings (config/sim.yaml's floor camera).
  const bool pnm = size >= 2 && data[0] == 'P';
  Bytes settings(data, pnm ? 0 : size);
  const std::uint8_t s0 = settings.u8(), s1 = settings.u8(), s2 = settings.u8(), s3 = settings.u8();
  const std::uint8_t s4 = settings.u8(), s5 = settings.u8();
  const std::size_t skip = pnm ? 0 : std::min<std::size_t>(size, 6);
  const cv::Mat gray = fuzz::image_from(data + skip, size - skip, CV_8UC1, 160, 120);

  vision::HoughConfig hc;
  hc.width_px = gray.cols;
  hc.height_px = gray.rows;
  if (!pnm) {
    hc.rho_resolution_px = 0.5 + (s0 % 8) * 0.5;
    hc.theta_bins = 90 + (s1 % 4) * 90;
    hc.vote_threshold = 1 + s2 % 80;
    hc.nms_rho_bins = 1 + s3 % 6;
    hc.nms_theta_bins = 1 + (s3 / 6) % 6;
    hc.contrast_offset_rho_bins = (s4 & 1u) != 0 ? 0 : 8;
    hc.min_contrast = (s4 >> 1) / 127.0;
  } else {
    hc.vote_threshold = 40;
  }
  vision::HoughDetector hough(hc);
  vision::ThresholdConfig tc;
  tc.threshold = pnm ? 110 : s5;
  tc.use_otsu = !pnm && (s4 & 0x80u) != 0;
  cv::Mat binary(gray.rows, gray.cols, CV_8UC1);
  FUZZ_CHECK(vision::binarize(gray, tc, binary) == vision::ThresholdStatus::kOk, "binarize refused a gray image");

  vision::HoughLines lines;
  const vision::HoughStatus status = hough.detect(binary, lines);
  FUZZ_CHECK(status != vision::HoughStatus::kWrongImage, "detect refused an image of its size");
  if (status == vision::HoughStatus::kTooManySetPixels) {
    FUZZ_CHECK(lines.lines.empty(), "lines with kTooManySetPixels");
    return 0;
  }
  const double res = hough.theta_resolution_rad();
  const double diagonal = std::hypot(gray.cols, gray.rows) + hc.rho_resolution_px;
  FUZZ_CHECK(lines.lines.size() <= vision::kMaxLinesPerFrame, "too many lines");
  for (std::size_t i = 0; i < lines.lines.size(); ++i) {
    const vision::HoughLine& l = lines.lines[i];
    FUZZ_CHECK(l.votes > hc.vote_threshold, "a line with votes " + std::to_string(l.votes));
    FUZZ_CHECK(i == 0 || lines.lines[i - 1].votes >= l.votes, "lines not sorted by votes");
    FUZZ_CHECK(l.rho_bin >= 0 && l.rho_bin < hough.rho_bins() && l.theta_bin >= 0 && l.theta_bin < hc.theta_bins,
               "a peak outside the accumulator");
    FUZZ_CHECK(std::isfinite(l.rho_px) && std::isfinite(l.theta_rad), "a line not finite");
    FUZZ_CHECK(l.theta_rad >= -res / 2 - 1e-12 && l.theta_rad < kPi, "theta " + std::to_string(l.theta_rad));
    FUZZ_CHECK(std::fabs(l.rho_px) <= diagonal, "rho " + std::to_string(l.rho_px));
    FUZZ_CHECK(l.votes == hough.votes(l.theta_bin, l.rho_bin), "votes differ from the accumulator");
  }
  // Refinement and conversion to the floor, as FloorObserver does.
  vision::HoughLines refined = lines;
  for (std::size_t i = 0; i < refined.lines.size(); ++i) {
    vision::HoughLine& l = refined.lines[i];
    vision::refine_line(binary, 5.0, l.rho_px, l.theta_rad);
    FUZZ_CHECK(std::isfinite(l.rho_px) && std::isfinite(l.theta_rad), "refine_line gave a line not finite");
  }
  static const Eigen::Matrix3d kSimMap = floor_map(160, 120);
  const Eigen::Matrix3d H = gray.cols == 160 && gray.rows == 120 ? kSimMap : floor_map(gray.cols, gray.rows);
  vision::RobotFloorLines floor;
  vision::image_lines_to_robot_floor(H, refined, gray.cols, gray.rows, floor);
  FUZZ_CHECK(floor.lines.size() + floor.rejected == refined.lines.size(), "converted + rejected != lines");
  for (std::size_t i = 0; i < floor.lines.size(); ++i) {
    const vision::RobotFloorLine& f = floor.lines[i];
    FUZZ_CHECK(std::isfinite(f.rho_m) && std::isfinite(f.alpha_rad), "a floor line not finite");
    FUZZ_CHECK(f.rho_m >= 0.0 && f.alpha_rad > -kPi - 1e-12 && f.alpha_rad <= kPi + 1e-12,
               "floor line (" + std::to_string(f.rho_m) + ", " + std::to_string(f.alpha_rad) + ") not canonical");
  }
  return 0;
}
