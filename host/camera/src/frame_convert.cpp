#include "coopnav/camera/frame_convert.hpp"

#include <opencv2/imgproc.hpp>

namespace coopnav::camera {

const char* to_string(PixelFormat format) noexcept {
  switch (format) {
    case PixelFormat::kGray: return "gray";
    case PixelFormat::kBgr: return "BGR";
  }
  return "unknown";
}

int cv_type_of(PixelFormat format) noexcept { return format == PixelFormat::kGray ? CV_8UC1 : CV_8UC3; }

const char* to_string(ConvertResult result) noexcept {
  switch (result) {
    case ConvertResult::kOk: return "ok";
    case ConvertResult::kEmpty: return "empty frame";
    case ConvertResult::kWrongSize: return "frame of the wrong size";
    case ConvertResult::kUnsupportedType: return "unsupported pixel type";
    case ConvertResult::kReallocated: return "the destination buffer was replaced";
  }
  return "unknown";
}

ConvertResult convert_frame(const cv::Mat& raw, PixelFormat format, cv::Mat& out) noexcept {
  if (raw.empty()) return ConvertResult::kEmpty;
  if (raw.rows != out.rows || raw.cols != out.cols) return ConvertResult::kWrongSize;
  const int type = raw.type();
  if (type != CV_8UC1 && type != CV_8UC3 && type != CV_8UC4) return ConvertResult::kUnsupportedType;
  if (out.type() != cv_type_of(format)) return ConvertResult::kUnsupportedType;
  const uchar* const buffer = out.data;
  try {
    if (format == PixelFormat::kGray) {
      if (type == CV_8UC1) {
        raw.copyTo(out);
      } else {
        cv::cvtColor(raw, out, type == CV_8UC3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
      }
    } else {
      if (type == CV_8UC3) {
        raw.copyTo(out);
      } else {
        cv::cvtColor(raw, out, type == CV_8UC1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
      }
    }
  } catch (const cv::Exception&) {
    return ConvertResult::kUnsupportedType;  // not reached for the types checked above
  }
  return out.data == buffer ? ConvertResult::kOk : ConvertResult::kReallocated;
}

}  // namespace coopnav::camera
