#include "coopnav/calibration/camera_file.hpp"

#include <stdexcept>

#include <opencv2/core.hpp>

namespace coopnav::calibration {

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
}

}  // namespace coopnav::calibration
