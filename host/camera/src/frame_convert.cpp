#include "coopnav/camera/frame_convert.hpp"

#include <cstdint>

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

namespace {

// BT.601 limited range in 8-bit fixed point (x 256), the inverse of the
// decoder of cv::COLOR_YUV2BGR_YUYV. The results stay inside 16..235 (Y)
// and 16..240 (Cb, Cr) for any 8-bit input, so no clamping is needed.
// C++20 defines >> of a negative value as arithmetic (floor).
inline std::uint8_t luma(int b, int g, int r) noexcept {
  return static_cast<std::uint8_t>(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
}
// b, g, r: the sums over the pixel pair (0..510), hence >> 9.
inline std::uint8_t chroma_b(int b, int g, int r) noexcept {
  return static_cast<std::uint8_t>(((-38 * r - 74 * g + 112 * b + 256) >> 9) + 128);
}
inline std::uint8_t chroma_r(int b, int g, int r) noexcept {
  return static_cast<std::uint8_t>(((112 * r - 94 * g - 18 * b + 256) >> 9) + 128);
}

}  // namespace

ConvertResult encode_yuyv(const cv::Mat& src, cv::Mat& out) noexcept {
  if (src.empty()) return ConvertResult::kEmpty;
  if (src.rows != out.rows || src.cols != out.cols || src.cols % 2 != 0) return ConvertResult::kWrongSize;
  const int type = src.type();
  if ((type != CV_8UC1 && type != CV_8UC3) || out.type() != CV_8UC2) return ConvertResult::kUnsupportedType;
  const int pairs = src.cols / 2;
  for (int y = 0; y < src.rows; ++y) {
    const std::uint8_t* in = src.ptr<std::uint8_t>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    if (type == CV_8UC3) {
      for (int p = 0; p < pairs; ++p, in += 6, o += 4) {
        o[0] = luma(in[0], in[1], in[2]);
        o[1] = chroma_b(in[0] + in[3], in[1] + in[4], in[2] + in[5]);
        o[2] = luma(in[3], in[4], in[5]);
        o[3] = chroma_r(in[0] + in[3], in[1] + in[4], in[2] + in[5]);
      }
    } else {
      for (int p = 0; p < pairs; ++p, in += 2, o += 4) {
        o[0] = luma(in[0], in[0], in[0]);
        o[1] = 128;
        o[2] = luma(in[1], in[1], in[1]);
        o[3] = 128;
      }
    }
  }
  return ConvertResult::kOk;
}

}  // namespace coopnav::camera
