// Fuzz target: the camera-file reader (host/calibration camera_file:
// read_camera_file, the files `coopnav calibrate` writes and `calibration:
// FILE` in a host configuration names) on arbitrary file contents.
//
// Invariants:
//  - the reader returns, or throws a std::runtime_error naming the path
//    (camera_file.hpp); nothing else escapes (an OpenCV cv::Exception would
//    be a contract violation);
//  - what it returns is written back by write_camera_file and read again
//    unchanged (the round trip, bit for bit, NaN = NaN).
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "coopnav/calibration/camera_file.hpp"
#include "fuzz_support.hpp"

using namespace coopnav;

namespace {

std::string temp_path(const char* name) {
  return std::string(P_tmpdir) + "/coopnav-fuzz-" + std::to_string(::getpid()) + "-" + name;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string in_path = temp_path("in.yaml");
  static const std::string out_path = temp_path("out.yaml");
  {
    std::FILE* f = std::fopen(in_path.c_str(), "wb");
    FUZZ_CHECK(f != nullptr, "cannot write " + in_path);
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  CameraIntrinsics k;
  double rms = 0.0;
  try {
    k = calibration::read_camera_file(in_path, &rms);
  } catch (const std::runtime_error& e) {
    FUZZ_CHECK(std::strstr(e.what(), in_path.c_str()) != nullptr,
               std::string("a refusal without the path: ") + e.what());
    return 0;
  } catch (const std::exception& e) {
    fuzz::invariant_failed(__FILE__, __LINE__, "read_camera_file refuses with std::runtime_error only",
                           std::string(typeid(e).name()) + ": " + e.what());
  }
  calibration::write_camera_file(out_path, k, rms);
  double rms_back = 0.0;
  const CameraIntrinsics b = calibration::read_camera_file(out_path, &rms_back);
  FUZZ_CHECK(same(k.fx, b.fx) && same(k.fy, b.fy) && same(k.cx, b.cx) && same(k.cy, b.cy) && same(k.skew, b.skew),
             "the camera matrix changed in the round trip");
  FUZZ_CHECK(same(k.k1, b.k1) && same(k.k2, b.k2) && same(k.p1, b.p1) && same(k.p2, b.p2) && same(k.k3, b.k3),
             "the distortion changed in the round trip");
  FUZZ_CHECK(k.width_px == b.width_px && k.height_px == b.height_px && same(rms, rms_back),
             "the image size or rms changed in the round trip");
  return 0;
}
