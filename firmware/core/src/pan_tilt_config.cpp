// Pan-tilt configuration validation; see pan_tilt_config.hpp.
#include "coopnav/firmware/core/pan_tilt_config.hpp"

#include "coopnav/firmware/core/board_state.hpp"

namespace coopnav::firmware {

PanTiltConfigStatus validate(const PanTiltConfig& config) noexcept {
  if (config.node_id != proto::kNodePanTilt) return PanTiltConfigStatus::kBadNodeId;
  if (config.command_timeout_ms == 0) return PanTiltConfigStatus::kBadTimeout;
  if (config.timeout_action != PanTiltTimeoutAction::kHold && config.timeout_action != PanTiltTimeoutAction::kPark) {
    return PanTiltConfigStatus::kBadTimeoutAction;
  }
  if (validate(config.servo[PanTiltConfig::kPan]) != ServoCalibrationStatus::kOk) {
    return PanTiltConfigStatus::kBadPanCalibration;
  }
  if (validate(config.servo[PanTiltConfig::kTilt]) != ServoCalibrationStatus::kOk) {
    return PanTiltConfigStatus::kBadTiltCalibration;
  }
  return PanTiltConfigStatus::kOk;
}

}  // namespace coopnav::firmware
