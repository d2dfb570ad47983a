#include "coopnav/calibration/camera_file.hpp"

#include <cstddef>
#include <fstream>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace coopnav::calibration {

namespace {

constexpr std::size_t kMaxFileBytes = 64 * 1024;  // a camera file is under 1 kB
constexpr int kMaxFlowDepth = 2;                  // `data: [ ... ]` is depth 1

// OpenCV 4.6's YAML parser never returns on some malformed flow collections
// (an unterminated `[` after a continuation line: "%YAML:1.0\n a:1\n.[\n-[",
// found by tests/fuzz fuzz_camera_file), so the text is checked first: a
// bounded size, flow brackets balanced and at most kMaxFlowDepth deep, quotes
// closed on their line. Brackets inside quotes and comments do not count.
// O(size). Throws std::runtime_error naming the path and the line.
void check_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read camera file '" + path + "'");
  std::string text;
  text.resize(kMaxFileBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxFileBytes) {
    throw std::runtime_error("camera file '" + path + "': larger than " + std::to_string(kMaxFileBytes) +
                             " bytes (a camera file is under 1 kB)");
  }
  char stack[kMaxFlowDepth];
  int depth = 0;
  int line = 1;
  char quote = 0;
  bool comment = false;
  char previous = '\n';
  // A quote or '#' starts a string or comment at the start of a token only
  // (YAML: "it's" is a plain scalar, "a#b" is not a comment).
  const auto token_start = [&previous] {
    return previous == '\n' || previous == ' ' || previous == '\t' || previous == ':' || previous == ',' ||
           previous == '[' || previous == '{' || previous == '-';
  };
  const auto refuse = [&](const std::string& why) {
    throw std::runtime_error("camera file '" + path + "':" + std::to_string(line) + ": " + why);
  };
  for (const char c : text) {
    if (c == '\0') refuse("a NUL byte (not a text file)");
    const bool at_token = token_start();
    const bool after_space = previous == '\n' || previous == ' ' || previous == '\t';
    previous = c;
    if (c == '\n') {
      if (quote != 0) refuse("a quoted string not closed on its line");
      comment = false;
      ++line;
      continue;
    }
    if (comment) continue;
    if (quote != 0) {
      if (c == quote) quote = 0;
      continue;
    }
    if ((c == '"' || c == '\'') && at_token) {
      quote = c;
    } else if (c == '#' && after_space) {
      comment = true;
    } else if (c == '[' || c == '{') {
      if (depth == kMaxFlowDepth) refuse("flow collections nested deeper than " + std::to_string(kMaxFlowDepth));
      stack[depth++] = c == '[' ? ']' : '}';
    } else if (c == ']' || c == '}') {
      if (depth == 0 || stack[depth - 1] != c) refuse(std::string("an unmatched '") + c + "'");
      --depth;
    }
  }
  if (quote != 0) refuse("a quoted string not closed");
  if (depth != 0) refuse("a flow collection ('[' or '{') not closed by the end of the file");
}

}  // namespace

void write_camera_file(const std::string& path, const CameraIntrinsics& camera, double rms_px) {
  cv::FileStorage fs;
  bool opened = false;
  try {
    opened = fs.open(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception&) {
    opened = false;
  }
  if (!opened) throw std::runtime_error("cannot write camera file '" + path + "'");
  const cv::Matx33d K(camera.fx, camera.skew, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  const cv::Matx<double, 1, 5> D(camera.k1, camera.k2, camera.p1, camera.p2, camera.k3);
  fs << "image_width" << camera.width_px;
  fs << "image_height" << camera.height_px;
  fs << "camera_matrix" << cv::Mat(K);
  fs << "distortion_coefficients" << cv::Mat(D);
  fs << "rms" << rms_px;
  fs.release();
}

CameraIntrinsics read_camera_file(const std::string& path, double* rms_px) {
  check_text(path);
  cv::FileStorage fs;
  bool opened = false;
  // OpenCV's parser throws cv::Exception on most malformed files, and
  // std::length_error on some (found by tests/fuzz fuzz_camera_file).
  try {
    opened = fs.open(path, cv::FileStorage::READ);
  } catch (const std::exception&) {
    opened = false;
  }
  if (!opened) throw std::runtime_error("cannot read camera file '" + path + "'");
  // Every OpenCV access below may still assert (cv::Exception) on a file its
  // parser accepted oddly (a NUL byte ending a document, found by
  // fuzz_camera_file): any such failure is refused naming the path.
  try {
    // fs[key] asserts (cv::Exception) unless the top level is a mapping.
    if (!fs.root().isMap())
      throw std::runtime_error("camera file '" + path + "': the top level is not a mapping of keys");
    cv::Mat K, D;
    // A key that is not a matrix (a mapping without rows/cols/dt, say) makes
    // OpenCV throw cv::Exception, and rows/cols that are not small integers
    // make it allocate rows x cols first (gigabytes) and check the data after:
    // both are refused here, naming the path and the key.
    const auto read_matrix = [&](const char* key, cv::Mat& m) {
      const cv::FileNode node = fs[key];
      if (node.empty()) return;  // missing: the size checks below name it
      const auto small = [](const cv::FileNode& n) {
        return n.isInt() && static_cast<int>(n) >= 0 && static_cast<int>(n) <= 8;
      };
      if (!node.isMap() || !small(node["rows"]) || !small(node["cols"])) {
        throw std::runtime_error("camera file '" + path + "': " + key + " is not a matrix of at most 8 x 8 values");
      }
      try {
        node >> m;
      } catch (const cv::Exception& e) {
        throw std::runtime_error("camera file '" + path + "': " + key + " is not a matrix (" + e.err + ")");
      } catch (const std::exception& e) {
        throw std::runtime_error("camera file '" + path + "': " + key + " is not a matrix (" + e.what() + ")");
      }
    };
    read_matrix("camera_matrix", K);
    read_matrix("distortion_coefficients", D);
    if (K.rows != 3 || K.cols != 3) {
      throw std::runtime_error("camera file '" + path + "': camera_matrix missing or not 3x3");
    }
    if (D.total() < 4 || D.total() > 5 || (D.rows != 1 && D.cols != 1)) {
      throw std::runtime_error("camera file '" + path + "': distortion_coefficients missing or not 4 or 5 values");
    }
    if (fs["image_width"].empty() || fs["image_height"].empty()) {
      throw std::runtime_error("camera file '" + path + "': image_width or image_height missing");
    }
    K.convertTo(K, CV_64F);
    D.convertTo(D, CV_64F);
    CameraIntrinsics c;
    c.fx = K.at<double>(0, 0);
    c.skew = K.at<double>(0, 1);
    c.cx = K.at<double>(0, 2);
    c.fy = K.at<double>(1, 1);
    c.cy = K.at<double>(1, 2);
    const double* d = D.ptr<double>();
    c.k1 = d[0];
    c.k2 = d[1];
    c.p1 = d[2];
    c.p2 = d[3];
    c.k3 = D.total() == 5 ? d[4] : 0.0;
    c.width_px = static_cast<int>(fs["image_width"]);
    c.height_px = static_cast<int>(fs["image_height"]);
    if (rms_px != nullptr) *rms_px = fs["rms"].empty() ? 0.0 : static_cast<double>(fs["rms"]);
    return c;
  } catch (const cv::Exception& e) {
    throw std::runtime_error("camera file '" + path + "': not a camera file (" + e.err + ")");
  }
}

}  // namespace coopnav::calibration
