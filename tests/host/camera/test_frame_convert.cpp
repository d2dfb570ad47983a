// convert_frame(): gray and BGR written in place into a preallocated image
// (the FrameExchange's buffer is kept), equal to OpenCV's cvtColor; frames of
// the wrong size, empty or of an unsupported type are error codes and leave
// the destination untouched.
#include <CppUTest/TestHarness.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "coopnav/camera/frame_convert.hpp"

using namespace coopnav::camera;

namespace {

cv::Mat random_image(int rows, int cols, int type, int seed) {
  cv::Mat m(rows, cols, type);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

bool equal(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

}  // namespace

TEST_GROUP(FrameConvert){};

TEST(FrameConvert, BgrToGrayInPlaceMatchesCvtColor) {
  const cv::Mat raw = random_image(120, 160, CV_8UC3, 1);
  cv::Mat out(120, 160, CV_8UC1, cv::Scalar(7));
  const uchar* buffer = out.data;
  CHECK(convert_frame(raw, PixelFormat::kGray, out) == ConvertResult::kOk);
  POINTERS_EQUAL(buffer, out.data);
  cv::Mat reference;
  cv::cvtColor(raw, reference, cv::COLOR_BGR2GRAY);
  CHECK(equal(out, reference));
}

TEST(FrameConvert, BgraToGrayAndGrayCopy) {
  const cv::Mat bgra = random_image(48, 64, CV_8UC4, 2);
  cv::Mat out(48, 64, CV_8UC1);
  const uchar* buffer = out.data;
  CHECK(convert_frame(bgra, PixelFormat::kGray, out) == ConvertResult::kOk);
  cv::Mat reference;
  cv::cvtColor(bgra, reference, cv::COLOR_BGRA2GRAY);
  CHECK(equal(out, reference));
  const cv::Mat gray = random_image(48, 64, CV_8UC1, 3);
  CHECK(convert_frame(gray, PixelFormat::kGray, out) == ConvertResult::kOk);
  POINTERS_EQUAL(buffer, out.data);
  CHECK(equal(out, gray));
}

TEST(FrameConvert, BgrCopyAndGrayToBgrInPlace) {
  cv::Mat out(30, 40, CV_8UC3);
  const uchar* buffer = out.data;
  const cv::Mat bgr = random_image(30, 40, CV_8UC3, 4);
  CHECK(convert_frame(bgr, PixelFormat::kBgr, out) == ConvertResult::kOk);
  POINTERS_EQUAL(buffer, out.data);
  CHECK(equal(out, bgr));
  const cv::Mat gray = random_image(30, 40, CV_8UC1, 5);
  CHECK(convert_frame(gray, PixelFormat::kBgr, out) == ConvertResult::kOk);
  POINTERS_EQUAL(buffer, out.data);
  cv::Mat reference;
  cv::cvtColor(gray, reference, cv::COLOR_GRAY2BGR);
  CHECK(equal(out, reference));
}

TEST(FrameConvert, WrongSizeIsAnErrorAndLeavesTheDestination) {
  cv::Mat out(120, 160, CV_8UC1, cv::Scalar(9));
  const cv::Mat before = out.clone();
  CHECK(convert_frame(random_image(240, 320, CV_8UC3, 6), PixelFormat::kGray, out) == ConvertResult::kWrongSize);
  CHECK(convert_frame(random_image(120, 161, CV_8UC1, 7), PixelFormat::kGray, out) == ConvertResult::kWrongSize);
  CHECK(equal(out, before));
  STRCMP_EQUAL("frame of the wrong size", to_string(ConvertResult::kWrongSize));
}

TEST(FrameConvert, EmptyAndUnsupportedTypes) {
  cv::Mat out(10, 10, CV_8UC3, cv::Scalar(1, 2, 3));
  const cv::Mat before = out.clone();
  CHECK(convert_frame(cv::Mat(), PixelFormat::kBgr, out) == ConvertResult::kEmpty);
  CHECK(convert_frame(cv::Mat(10, 10, CV_16UC1, cv::Scalar(5)), PixelFormat::kBgr, out) ==
        ConvertResult::kUnsupportedType);
  cv::Mat gray_out(10, 10, CV_8UC1);
  // A destination of the other format's type is refused, not reallocated.
  CHECK(convert_frame(random_image(10, 10, CV_8UC3, 8), PixelFormat::kBgr, gray_out) ==
        ConvertResult::kUnsupportedType);
  CHECK(equal(out, before));
  LONGS_EQUAL(CV_8UC1, cv_type_of(PixelFormat::kGray));
  LONGS_EQUAL(CV_8UC3, cv_type_of(PixelFormat::kBgr));
}
