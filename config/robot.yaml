# Host loop configuration for the real robot (coopnav run --config config/robot.yaml).
# Replace the intrinsics with `coopnav calibrate` results for your cameras and
# the IRTrans address with your server's. Every key: docs/config.md. Units:
# metres, degrees (*_deg), milliseconds (*_ms), seconds (*_s).
loop:
  period_ms: 20
  rt:
    sched_fifo: true        # needs CAP_SYS_NICE (or root); refused steps are reported, not fatal
    priority: 80
    cpu: 1                  # pin the loop thread; -1 = do not pin
    lock_memory: true       # mlockall(MCL_CURRENT | MCL_FUTURE)
    tune_malloc: true       # M_TRIM_THRESHOLD -1, M_MMAP_MAX 0
    prefault_stack_kib: 512
    prefault_heap_kib: 65536
robot:
  wheel_radius_m: 0.030
  baseline_m: 0.250
  ticks_per_rev: 2048
  max_wheel_rad_s: 20
  start: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
  start_sigma_xy_m: 0.005
  start_sigma_yaw_deg: 0.5
camera_floor:
  device: /dev/video0
  width_px: 320
  height_px: 240
  fx: 286.4
  fy: 286.9
  cx: 161.2
  cy: 118.7
  k1: -0.291
  k2: 0.093
  p1: 0.0004
  p2: -0.0007
  k3: 0.0
  mount: {x_m: 0.10, y_m: 0.0, z_m: 0.30, pitch_deg: 75}
  # homography: [h11, h12, h13, h21, h22, h23, h31, h32, 1]   # image px -> robot floor m,
  #   from a floor calibration; without it the map is computed from the mount.
  threshold: 100
  hough_votes: 40
  frame_period_ms: 33.333
  sigma_image_px: 0.7
  sigma_rho_m: 0.003
  sigma_alpha_deg: 0.2
camera_marker:
  device: /dev/video1
  width_px: 640
  height_px: 480
  fx: 612.3
  fy: 611.8
  cx: 322.5
  cy: 241.1
  k1: -0.112
  k2: 0.071
  p1: 0.0
  p2: 0.0
  k3: 0.0
  pan_tilt: {pivot_x_m: 0.05, pivot_y_m: 0.0, pivot_z_m: 0.45, camera_x_m: 0.03, camera_y_m: 0.0, camera_z_m: 0.05}
  marker: {width_m: 0.20, height_m: 0.16, centre_height_m: 0.35, back_offset_m: 0.06}
  frame_period_ms: 33.333
  vertex_sigma_px: 0.5
slam:
  odometry_noise_gain: 0.01
  calibration_sigma_radius: 0.001
  calibration_sigma_baseline: 0.01
  association_rho_m: 0.25
  association_alpha_deg: 15
  max_landmarks: 48
navigation:
  humanoid: {turn_start_deg: 20, turn_done_deg: 5, walk_start_m: 0.10, walk_done_m: 0.04, grid_half_width_m: 0.10}
  follower: {distance_m: 1.2, critical_angle_deg: 50, robot_radius_m: 0.25, pan_limit_deg: 80}
  sequencer: {reference_speed_m_s: 0.05, curve_step_deg: 30, heading_done_deg: 4}
  position: {kp_distance_1_s: 0.8, ki_distance_1_s2: 0.05, kp_heading_1_s: 2.0, ki_heading_1_s2: 0.1,
             max_speed_m_s: 0.25}
  # The humanoid's gait (measured: walk 1 m and time it, turn 360 deg on the
  # spot): the motion model of its pose filter.
  gait: {walk_speed_m_s: 0.08, backward_speed_m_s: 0.06, turn_rate_deg_s: 20, speed_time_constant_ms: 150,
         command_latency_ms: 150}
  obstacles:                # axis-aligned boxes on the floor, world frame
    - {x_min_m: 1.5, y_min_m: 0.6, x_max_m: 1.9, y_max_m: 1.0}
can:
  interface: can0
  heartbeat_timeout_ms: 300
ir:
  host: 192.168.1.50        # the IRTrans LAN module
  port: 21000
  repeat_period_ms: 1000
  lost_stop_ms: 500
  server_lost_abort_ms: 10000
mission:
  humanoid_start: {x_m: 1.2, y_m: 0.0, yaw_deg: 0}
  legs:
    - straight_m: 2.0
    - turn_deg: 90
    - straight_m: 1.0
  marker_search_timeout_ms: 5000
  timeout_s: 600
