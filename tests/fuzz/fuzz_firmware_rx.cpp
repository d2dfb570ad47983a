// Fuzz target: the boards' receive path (firmware/core protocol_io:
// classify_frame) and the wheel and pan-tilt board cores fed arbitrary frame
// sequences through the in-memory HAL (firmware/fake), ticked between frames.
//
// Invariants:
//  - classify_frame: a command it passes on has finite values inside the
//    DBC's range (velocity, pan, tilt); a frame the codec would refuse is
//    never acted on; every kind is counted exactly once (RxCounters add up);
//  - the wheel board: duty finite and within the configured duty limit, the
//    target velocity finite and within max_velocity_rad_s, the motor off in
//    ESTOP / FAULT / BOOT;
//  - the pan-tilt board: commanded and current angles finite and inside the
//    servo limits, pulses within 1.0-2.0 ms while enabled;
//  - every frame a board sends decodes with the codec, round trip within
//    one LSB (fuzz_support.hpp).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "coopnav/firmware/core/pan_tilt_board.hpp"
#include "coopnav/firmware/core/protocol_io.hpp"
#include "coopnav/firmware/core/wheel_board.hpp"
#include "coopnav/firmware/fake/fake_can_port.hpp"
#include "coopnav/firmware/fake/fake_hal.hpp"
#include "fuzz_support.hpp"

using namespace coopnav;
using namespace coopnav::firmware;
using coopnav::fuzz::Bytes;

namespace {

void check_classification(const CanFrame& f, std::uint8_t node) {
  const RxMessage m = classify_frame(f, node);
  const double velocity_max = proto::WheelVelocityCmd::kSignals[0].maximum;
  const double angle_max = proto::PanTiltCmd::kSignals[0].maximum;
  switch (m.kind) {
    case RxKind::kWheelVelocity:
      FUZZ_CHECK(node == 1 || node == 2, "a velocity command for node " + std::to_string(node));
      FUZZ_CHECK(std::isfinite(m.velocity_rad_s) && std::fabs(static_cast<double>(m.velocity_rad_s)) <= velocity_max,
                 "velocity " + std::to_string(m.velocity_rad_s) + " from " + fuzz::describe(f));
      break;
    case RxKind::kPanTiltCommand:
      FUZZ_CHECK(node == proto::kNodePanTilt, "a pan-tilt command for node " + std::to_string(node));
      FUZZ_CHECK(std::isfinite(m.pan_rad) && std::isfinite(m.tilt_rad) &&
                     std::fabs(static_cast<double>(m.pan_rad)) <= angle_max + 1e-6 &&
                     std::fabs(static_cast<double>(m.tilt_rad)) <= angle_max + 1e-6,
                 "pan-tilt command out of range from " + fuzz::describe(f));
      break;
    default: break;
  }
  // What a board acts on, the codec decodes (and round-trips). A bootloader
  // service frame (kService) is only handed on: the service endpoint decodes
  // it with the codec and ignores what does not decode (service_endpoint.cpp).
  if (!is_bad(m.kind) && m.kind != RxKind::kIgnored && m.kind != RxKind::kBusError && m.kind != RxKind::kService) {
    FUZZ_CHECK(fuzz::check_codec_round_trip(f) == 1, "acted on a frame the codec refuses: " + fuzz::describe(f));
  }
  if (f.is_error()) FUZZ_CHECK(m.kind == RxKind::kBusError, "an error frame was not kBusError");
}

void check_sent(fake::FakeCanPort& can) {
  CanFrame f;
  while (can.pop_sent(f)) {
    FUZZ_CHECK(fuzz::check_codec_round_trip(f) == 1, "a board sent a frame the codec refuses: " + fuzz::describe(f));
  }
}

std::uint64_t counted(const RxCounters& c) {
  return std::uint64_t{c.accepted} + c.ignored + c.not_classic + c.unknown_id + c.bad_dlc + c.bad_value + c.bus_errors;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const std::uint8_t setup = in.u8();

  fake::FakeCanPort wheel_can, pan_tilt_can;
  fake::FakeMotorDriver motor;
  fake::FakeEncoderCounter encoder;
  fake::FakeWatchdog wheel_dog, pan_tilt_dog;
  fake::FakeServoOutput servos;
  WheelBoard wheel{WheelBoardHal{wheel_can, motor, encoder, wheel_dog}};
  PanTiltBoard pan_tilt{PanTiltBoardHal{pan_tilt_can, servos, pan_tilt_dog}};
  WheelConfig wc;
  wc.node_id = (setup & 1u) != 0 ? proto::kNodeWheelR : proto::kNodeWheelL;
  wc.timeout_action = (setup & 2u) != 0 ? TimeoutAction::kBrake : TimeoutAction::kRampToZero;
  FUZZ_CHECK(wheel.configure(wc, false) == WheelConfigStatus::kOk, "wheel configuration");
  PanTiltConfig pc;
  pc.timeout_action = (setup & 4u) != 0 ? PanTiltTimeoutAction::kPark : PanTiltTimeoutAction::kHold;
  FUZZ_CHECK(pan_tilt.configure(pc, false) == PanTiltConfigStatus::kOk, "pan-tilt configuration");

  std::uint64_t injected_wheel = 0, injected_pan_tilt = 0;
  while (!in.empty()) {
    const std::uint8_t op = in.u8();
    if ((op & 0x80u) != 0) {
      // Time passes: 1..64 ticks (command timeouts, status cycles); the wheel turns.
      const int ticks = 1 + (op & 0x3F);
      const std::int32_t step = static_cast<std::int8_t>(in.u8());
      for (int t = 0; t < ticks; ++t) {
        encoder.advance(step);
        wheel.tick();
        pan_tilt.tick();
      }
    } else {
      const CanFrame f = fuzz::frame_from(in);
      for (std::uint8_t node = 0; node <= 4; ++node) check_classification(f, node);
      if (wheel_can.inject(f)) ++injected_wheel;
      if (pan_tilt_can.inject(f)) ++injected_pan_tilt;
      if ((op & 0x40u) != 0) {
        wheel.tick();
        pan_tilt.tick();
      }
    }
    // The wheel board.
    const float duty = wheel.duty();
    FUZZ_CHECK(std::isfinite(duty) && std::fabs(duty) <= wc.duty_limit, "duty " + std::to_string(duty));
    FUZZ_CHECK(std::isfinite(motor.applied_duty()) && std::fabs(motor.applied_duty()) <= wc.duty_limit, "applied duty");
    FUZZ_CHECK(std::isfinite(wheel.target_rad_s()) && std::fabs(wheel.target_rad_s()) <= wc.max_velocity_rad_s,
               "target " + std::to_string(wheel.target_rad_s()));
    FUZZ_CHECK(std::isfinite(wheel.setpoint_rad_s()), "setpoint not finite");
    const BoardState ws = wheel.state();
    if (ws == BoardState::kEstop || ws == BoardState::kFault || ws == BoardState::kBoot) {
      FUZZ_CHECK(motor.mode() != hal::MotorMode::kDrive, "the motor drives in state " + std::to_string(int(ws)));
    }
    // The pan-tilt board.
    for (std::size_t s = 0; s < 2; ++s) {
      const ServoCalibration& cal = pc.servo[s];
      const float cmd = pan_tilt.commanded_rad(s), cur = pan_tilt.current_rad(s);
      FUZZ_CHECK(std::isfinite(cmd) && cmd >= cal.min_angle_rad && cmd <= cal.max_angle_rad,
                 "commanded angle " + std::to_string(cmd));
      FUZZ_CHECK(std::isfinite(cur) && cur >= cal.min_angle_rad - 1e-4F && cur <= cal.max_angle_rad + 1e-4F,
                 "current angle " + std::to_string(cur));
      if (servos.enabled(s)) {
        FUZZ_CHECK(servos.pulse_ns(s) >= 1'000'000u && servos.pulse_ns(s) <= 2'000'000u,
                   "pulse " + std::to_string(servos.pulse_ns(s)));
      }
    }
    check_sent(wheel_can);
    check_sent(pan_tilt_can);
  }
  // Drain what is still queued, then every frame the boards took was counted once.
  for (int t = 0; t < 20; ++t) {
    wheel.tick();
    pan_tilt.tick();
  }
  check_sent(wheel_can);
  check_sent(pan_tilt_can);
  FUZZ_CHECK(wheel_can.received_pending() == 0 && pan_tilt_can.received_pending() == 0, "frames left unread");
  FUZZ_CHECK(counted(wheel.rx_counters()) == injected_wheel, "wheel rx counters do not add up");
  FUZZ_CHECK(counted(pan_tilt.rx_counters()) == injected_pan_tilt, "pan-tilt rx counters do not add up");
  return 0;
}
