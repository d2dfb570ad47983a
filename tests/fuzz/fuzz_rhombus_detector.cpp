// Fuzz target: the marker pipeline (host/vision rhombus_detector) on
// arbitrary colour and gray frames, several frames in a row so the tracking
// and re-acquisition paths run too.
//
// Invariants (rhombus_detector.hpp):
//  - kFound: a finite centroid inside the image (a detection never touches
//    the border), four finite vertices inside it up to the detector's end
//    tolerance (an edge intersection may lie just outside), finite non-negative edge rms
//    values, 1 <= attempts <= max_attempts, tracking on; last_reject kNone;
//  - kNotFound: a reason (last_reject not kNone);
//  - an image that is neither CV_8UC1 nor CV_8UC3 is kUnsupportedImage;
//  - bounded time per input (libFuzzer -timeout, see CMakeLists.txt).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "coopnav/vision/rhombus_detector.hpp"
#include "fuzz_image.hpp"
#include "fuzz_support.hpp"

using namespace coopnav;

namespace {

void check(const vision::RhombusDetector& d, vision::RhombusStatus s, const vision::RhombusDetection& out,
           const cv::Mat& image) {
  if (s == vision::RhombusStatus::kNotFound) {
    FUZZ_CHECK(d.last_reject() != vision::RhombusReject::kNone, "kNotFound without a reason");
    return;
  }
  FUZZ_CHECK(d.last_reject() == vision::RhombusReject::kNone, "kFound with a reject reason");
  FUZZ_CHECK(d.tracking(), "kFound without tracking");
  FUZZ_CHECK(out.attempts >= 1 && out.attempts <= d.config().max_attempts, "attempts " + std::to_string(out.attempts));
  // Vertices are intersections of the fitted edges: a marker one pixel off
  // the border may have one a little outside the image, within the detector's
  // end tolerance (end_tolerance_px + the scan step + 5 % of the width,
  // rhombus_detector.hpp). The centroid is inside.
  const vision::RhombusDetectorConfig& c = d.config();
  const double margin = c.end_tolerance_px + c.scan.step_px + 0.05 * image.cols;
  const auto within = [&](const Eigen::Vector2d& p, double m) {
    return p.allFinite() && p.x() >= -0.5 - m && p.y() >= -0.5 - m && p.x() <= image.cols - 0.5 + m &&
           p.y() <= image.rows - 0.5 + m;
  };
  const auto inside = [&](const Eigen::Vector2d& p) { return within(p, margin); };
  for (const Eigen::Vector2d& v : out.vertices_px) {
    FUZZ_CHECK(inside(v), "a vertex outside the image: " + std::to_string(v.x()) + ", " + std::to_string(v.y()));
  }
  FUZZ_CHECK(within(out.centroid_px, 0.0), "the centroid outside the image");
  for (double rms : out.edge_rms_px) FUZZ_CHECK(std::isfinite(rms) && rms >= 0.0, "edge rms " + std::to_string(rms));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static vision::RhombusDetector colour;  // red on neutral, the project's marker
  static vision::RhombusDetector gray{[] {
    vision::RhombusDetectorConfig c;
    c.membership = vision::RhombusMembership::dark_on_light_gray();
    return c;
  }()};
  colour.reset_tracking();
  gray.reset_tracking();
  // A P5 file is a gray frame, anything else a colour one.
  const bool is_gray = size >= 2 && data[0] == 'P' && data[1] == '5';
  vision::RhombusDetector& d = is_gray ? gray : colour;
  const cv::Mat image = fuzz::image_from(data, size, is_gray ? CV_8UC1 : CV_8UC3, 160, 120);
  for (int frame = 0; frame < 3; ++frame) {
    vision::RhombusDetection out;
    // Frame 2: the same image shifted by 3 px (the marker moved): tracking from the last centroid.
    cv::Mat shown = image;
    if (frame == 2) {
      shown = cv::Mat(image.size(), image.type(), cv::Scalar::all(0));
      image(cv::Rect(0, 0, image.cols > 3 ? image.cols - 3 : image.cols, image.rows))
          .copyTo(shown(cv::Rect(image.cols > 3 ? 3 : 0, 0, image.cols > 3 ? image.cols - 3 : image.cols, image.rows)));
    }
    const vision::RhombusStatus s = d.detect(shown, out);
    check(d, s, out, shown);
  }
  // An unsupported type is refused, not read.
  vision::RhombusDetection out;
  const cv::Mat wrong(8, 8, CV_16UC1, cv::Scalar::all(1));
  FUZZ_CHECK(colour.detect(wrong, out) == vision::RhombusStatus::kNotFound &&
                 colour.last_reject() == vision::RhombusReject::kUnsupportedImage,
             "a 16-bit image was not refused");
  return 0;
}
