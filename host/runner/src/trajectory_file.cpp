#include "coopnav/runner/trajectory_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "coopnav/common/angles.hpp"

namespace coopnav::runner {

namespace {

constexpr std::size_t kBufferBytes = 64 * 1024;
constexpr std::int64_t kFlushEveryNs = 1'000'000'000;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

void put(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
  out.push_back(',');
}

void put(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
  out.push_back(',');
}

void put(std::string& out, bool v) { out.append(v ? "1," : "0,", 2); }

double deg(double rad) { return rad_to_deg(wrap_angle(rad)); }

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(err));
}

}  // namespace

std::string trajectory_header(bool with_truth) {
  std::string h;
  for (std::string_view c : kTrajectoryColumns) h.append(c).push_back(',');
  if (with_truth)
    for (std::string_view c : kTruthColumns) h.append(c).push_back(',');
  h.pop_back();
  return h;
}

void append_trajectory_row(std::string& out, const loop::CycleSnapshot& s, const CycleTruth* truth) {
  const bool valid = s.humanoid_valid;
  put(out, static_cast<double>(s.t_ns) * 1e-9);
  put(out, static_cast<long long>(s.cycle));
  put(out, static_cast<long long>(s.outcome));
  put(out, static_cast<long long>(s.phase));
  put(out, static_cast<long long>(s.follower));
  put(out, s.robot.x_m);
  put(out, s.robot.y_m);
  put(out, deg(s.robot.yaw_rad));
  put(out, valid);
  put(out, valid ? s.humanoid.x_m : kNan);
  put(out, valid ? s.humanoid.y_m : kNan);
  put(out, valid ? deg(s.humanoid.yaw_rad) : kNan);
  put(out, s.marker_seen_recently);
  put(out, rad_to_deg(s.pan_rad));
  put(out, rad_to_deg(s.tilt_rad));
  put(out, static_cast<long long>(s.command));
  put(out, s.ir_connected);
  put(out, static_cast<long long>(s.landmarks));
  put(out, static_cast<long long>(s.floor_lines));
  put(out, s.left_cmd_rad_s);
  put(out, s.right_cmd_rad_s);
  const bool filtered = s.humanoid_filtered_valid;
  put(out, filtered ? s.humanoid_filtered.x_m : kNan);
  put(out, filtered ? s.humanoid_filtered.y_m : kNan);
  put(out, filtered ? deg(s.humanoid_filtered.yaw_rad) : kNan);
  if (truth != nullptr) {
    put(out, truth->robot.x_m);
    put(out, truth->robot.y_m);
    put(out, deg(truth->robot.yaw_rad));
    put(out, truth->humanoid.x_m);
    put(out, truth->humanoid.y_m);
    put(out, deg(truth->humanoid.yaw_rad));
    put(out, std::hypot(s.robot.x_m - truth->robot.x_m, s.robot.y_m - truth->robot.y_m));
  }
  out.pop_back();  // the last comma
}

TrajectoryFile::TrajectoryFile(std::string path, bool with_truth)
    : path_(std::move(path)), part_path_(path_ + ".part"), with_truth_(with_truth) {
  fd_ = ::open(part_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) fail("cannot write", part_path_, errno);
  buffer_.reserve(kBufferBytes + 4096);
  buffer_ = trajectory_header(with_truth_);
  buffer_.push_back('\n');
  write_buffer();
}

TrajectoryFile::~TrajectoryFile() {
  if (fd_ < 0) return;
  try {
    write_buffer();
  } catch (...) {
    // a destructor reports nothing: close() is where failures are seen
  }
  ::close(fd_);
}

void TrajectoryFile::add(const loop::CycleSnapshot& s, const CycleTruth* truth) {
  if ((truth != nullptr) != with_truth_)
    throw std::logic_error("TrajectoryFile::add: truth given to a file without truth columns, or missing");
  append_trajectory_row(buffer_, s, truth);
  buffer_.push_back('\n');
  ++rows_;
  if (buffer_.size() >= kBufferBytes) write_buffer();
}

void TrajectoryFile::flush_due(std::int64_t now_ns) {
  if (last_write_ns_ < 0) last_write_ns_ = now_ns;
  if (buffer_.empty() || now_ns - last_write_ns_ < kFlushEveryNs) return;
  write_buffer();
  last_write_ns_ = now_ns;
}

void TrajectoryFile::write_buffer() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", part_path_, errno);
    }
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void TrajectoryFile::close() {
  if (fd_ < 0) return;
  write_buffer();
  const int fd = fd_;
  fd_ = -1;
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    fail("cannot write", part_path_, e);
  }
  if (::close(fd) != 0) fail("cannot write", part_path_, errno);
  if (std::rename(part_path_.c_str(), path_.c_str()) != 0) fail("cannot rename " + part_path_ + " to", path_, errno);
}

}  // namespace coopnav::runner
