coopnav_add_present_subdirectories(
  common can vision estimation pose calibration navigation ir camera rt telemetry loop runner live sim app)
