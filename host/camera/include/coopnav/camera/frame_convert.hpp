// coopnav/camera/frame_convert.hpp — one captured frame into a preallocated
// FrameExchange image: gray for the floor camera, BGR for the marker camera.
//
// The destination keeps its buffer (cv::cvtColor / copyTo into a Mat of the
// same size and type do not reallocate); convert_frame() checks that and
// reports a changed buffer as an error instead of handing the loop a new one.
// A source of the wrong size or an unsupported type is an error code, not an
// exception: the capture thread counts it and drops the frame.
//
// The other way, for a V4L2 output (v4l2_sink.hpp): encode_yuyv() writes a
// BGR or gray image as YUYV 4:2:2 (the format of a UVC webcam), BT.601
// limited range (Y 16..235, Cb/Cr 16..240), which is what OpenCV's
// cv::COLOR_YUV2BGR_YUYV — the V4L2 backend's decoder of a YUYV camera —
// expects. Each pair of pixels shares one Cb/Cr (the mean of the two), so a
// round trip keeps gray to +-2 and smooth colours to a few levels; a sharp
// colour edge inside a pixel pair bleeds.
//
// Memory: none (writes into `out`). Time O(pixels). noexcept; called on the
// (non-real-time) capture or writer thread, never on the loop.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace coopnav::camera {

enum class PixelFormat : std::uint8_t {
  kGray,  // CV_8UC1 (the floor camera)
  kBgr,   // CV_8UC3 (the marker camera)
};
const char* to_string(PixelFormat format) noexcept;
int cv_type_of(PixelFormat format) noexcept;

enum class ConvertResult : std::uint8_t {
  kOk,
  kEmpty,            // no pixels (the device returned nothing)
  kWrongSize,        // raw.size() != out.size()
  kUnsupportedType,  // raw is neither CV_8UC1, CV_8UC3 nor CV_8UC4
  kReallocated,      // the conversion replaced out's buffer (must not happen)
};
const char* to_string(ConvertResult result) noexcept;

// raw: CV_8UC1 (gray), CV_8UC3 (BGR) or CV_8UC4 (BGRA) as OpenCV's V4L2
// backend delivers it; out: preallocated, cv_type_of(format), the configured
// size. Writes out in place.
ConvertResult convert_frame(const cv::Mat& raw, PixelFormat format, cv::Mat& out) noexcept;

// src: CV_8UC3 (BGR) or CV_8UC1 (gray), even width; out: preallocated
// CV_8UC2 of src's size (bytes Y0 Cb Y1 Cr per pixel pair; any row step).
// kWrongSize also for an odd width (a pixel pair would be cut).
ConvertResult encode_yuyv(const cv::Mat& src, cv::Mat& out) noexcept;

}  // namespace coopnav::camera
