// Helpers for the board-core tests: frames built with the generated codec (as
// the host would send them) and decoding of what a board sent.
#pragma once

#include <cstdint>

#include "coopnav/firmware/fake/fake_can_port.hpp"
#include "coopnav/protocol.hpp"
#include "coopnav/shared/can_frame.hpp"

namespace coopnav::firmware::test {

inline CanFrame velocity_command(std::uint8_t node, float velocity_rad_s, std::uint8_t counter = 0) {
  proto::WheelVelocityCmd command;
  command.velocity_setpoint_rad_s = velocity_rad_s;
  command.counter = counter;
  CanFrame frame;
  encode(command, node, frame);
  return frame;
}

inline CanFrame emergency_stop() {
  proto::EmergencyStop stop;
  stop.reason = proto::StopReason::kOperator;
  CanFrame frame;
  encode(stop, frame);
  return frame;
}

inline CanFrame clear_errors(std::uint8_t node_mask) {
  proto::ClearErrors clear;
  clear.node_mask = node_mask;
  CanFrame frame;
  encode(clear, frame);
  return frame;
}

inline CanFrame pan_tilt_command(float pan_rad, float tilt_rad) {
  proto::PanTiltCmd command;
  command.pan_angle_rad = pan_rad;
  command.tilt_angle_rad = tilt_rad;
  CanFrame frame;
  encode(command, frame);
  return frame;
}

// What a board sent since the last drain, by kind; keeps the last of each.
struct SentFrames {
  int odometry = 0;
  int heartbeats = 0;
  int pan_tilt_status = 0;
  int other = 0;
  proto::WheelOdometry last_odometry{};
  proto::Heartbeat last_heartbeat{};
  proto::PanTiltStatus last_pan_tilt{};
};

inline SentFrames drain_sent(fake::FakeCanPort& can) {
  SentFrames sent;
  CanFrame frame;
  while (can.pop_sent(frame)) {
    std::uint8_t node = 0;
    proto::WheelOdometry odometry;
    proto::Heartbeat heartbeat;
    proto::PanTiltStatus status;
    if (decode(frame, odometry, node) == proto::DecodeStatus::kOk) {
      ++sent.odometry;
      sent.last_odometry = odometry;
    } else if (decode(frame, heartbeat, node) == proto::DecodeStatus::kOk) {
      ++sent.heartbeats;
      sent.last_heartbeat = heartbeat;
    } else if (decode(frame, status) == proto::DecodeStatus::kOk) {
      ++sent.pan_tilt_status;
      sent.last_pan_tilt = status;
    } else {
      ++sent.other;
    }
  }
  return sent;
}

}  // namespace coopnav::firmware::test
