# Host modules. Each is a library (coopnav_<module>) that registers itself with
# coopnav_register_host_module(); app/ builds the coopnav executable.
coopnav_add_present_subdirectories(
  common can boot vision estimation pose calibration navigation ir camera rt telemetry loop runner live sim
  app)
