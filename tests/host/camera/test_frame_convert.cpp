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

// encode_yuyv(): the inverse of OpenCV's cv::COLOR_YUV2BGR_YUYV (the V4L2
// backend's decoder of a YUYV camera) within YUYV's losses.
namespace {

cv::Mat smooth_bgr(int rows, int cols) {
  cv::Mat m(rows, cols, CV_8UC3);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      m.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uchar>(x * 255 / (cols - 1)), static_cast<uchar>(y * 255 / (rows - 1)),
                    static_cast<uchar>((x + y) / 4 % 256));
    }
  }
  return m;
}

cv::Mat decode_yuyv(const cv::Mat& yuyv) {
  cv::Mat bgr;
  cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  return bgr;
}

}  // namespace

TEST(FrameConvert, YuyvOfGrayDecodesToTheSameGray) {
  cv::Mat gray(8, 256, CV_8UC1);
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) gray.at<uchar>(y, x) = static_cast<uchar>((x + 37 * y) % 256);
  }
  cv::Mat yuyv(gray.size(), CV_8UC2);
  const uchar* buffer = yuyv.data;
  CHECK(encode_yuyv(gray, yuyv) == ConvertResult::kOk);
  POINTERS_EQUAL(buffer, yuyv.data);
  // Neutral chroma, luma in the limited range.
  for (int x = 0; x < gray.cols; x += 2) {
    LONGS_EQUAL(128, yuyv.at<cv::Vec2b>(0, x)[1]);
    LONGS_EQUAL(128, yuyv.at<cv::Vec2b>(0, x + 1)[1]);
  }
  LONGS_EQUAL(16, yuyv.at<cv::Vec2b>(0, 0)[0]);     // black
  LONGS_EQUAL(235, yuyv.at<cv::Vec2b>(0, 255)[0]);  // white
  cv::Mat back;
  cv::cvtColor(decode_yuyv(yuyv), back, cv::COLOR_BGR2GRAY);
  CHECK(cv::norm(back, gray, cv::NORM_INF) <= 2.0);
}

TEST(FrameConvert, YuyvOfSmoothBgrDecodesWithinAFewLevels) {
  const cv::Mat bgr = smooth_bgr(48, 640);
  cv::Mat yuyv(bgr.size(), CV_8UC2);
  CHECK(encode_yuyv(bgr, yuyv) == ConvertResult::kOk);
  const cv::Mat back = decode_yuyv(yuyv);
  const double worst = cv::norm(back, bgr, cv::NORM_INF);
  CHECK_TEXT(worst <= 4.0, ("worst channel error " + std::to_string(worst)).c_str());
  // Saturated primaries come back as themselves (to the rounding of 8 bits).
  const cv::Mat primaries[] = {cv::Mat(2, 2, CV_8UC3, cv::Scalar(255, 0, 0)),
                               cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 255, 0)),
                               cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 0, 255))};
  for (const cv::Mat& p : primaries) {
    cv::Mat y2(2, 2, CV_8UC2);
    CHECK(encode_yuyv(p, y2) == ConvertResult::kOk);
    CHECK(cv::norm(decode_yuyv(y2), p, cv::NORM_INF) <= 4.0);
  }
}

TEST(FrameConvert, YuyvRefusesOddWidthWrongSizeAndTypes) {
  cv::Mat out(4, 6, CV_8UC2, cv::Scalar(1, 2));
  const cv::Mat before = out.clone();
  cv::Mat odd_out(4, 5, CV_8UC2);
  CHECK(encode_yuyv(cv::Mat(4, 5, CV_8UC3, cv::Scalar(0)), odd_out) == ConvertResult::kWrongSize);
  CHECK(encode_yuyv(cv::Mat(4, 8, CV_8UC3, cv::Scalar(0)), out) == ConvertResult::kWrongSize);
  CHECK(encode_yuyv(cv::Mat(), out) == ConvertResult::kEmpty);
  CHECK(encode_yuyv(cv::Mat(4, 6, CV_8UC4, cv::Scalar(0)), out) == ConvertResult::kUnsupportedType);
  cv::Mat wrong_out(4, 6, CV_8UC3);
  CHECK(encode_yuyv(cv::Mat(4, 6, CV_8UC1, cv::Scalar(0)), wrong_out) == ConvertResult::kUnsupportedType);
  CHECK(equal(out, before));
}
