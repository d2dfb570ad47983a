# Host loop configuration for the bundled simulated robot (coopnav sim; the
# default of its --config). Geometry as the bundled scenarios
# (tools/scenarios/straight5m.yaml, curve90.yaml, thesis-3.5.yaml): wheel
# radius 30 mm, baseline 250 mm, 2048 ticks per wheel revolution, 160x120
# floor and marker cameras with a 60° horizontal field of view, the floor
# camera 0.30 m above the floor pitched down 75°, the pan-tilt pivot 0.45 m up.
# The simulator renders pinhole cameras without distortion centred at
# ((w-1)/2, (h-1)/2), so fx = fy = (w/2) / tan(hfov/2) = 80·√3 here.
# `coopnav sim` replaces the world-defined parts (geometry, cameras, start
# poses, mission, IR port) with the scenario's, as a perfect calibration
# would; the values here are the same, so this file also runs on its own.
# Every key: docs/config.md. Units: metres, degrees (*_deg), milliseconds
# (*_ms), seconds (*_s).
loop:
  period_ms: 20
  rt:                       # lock-step simulation: no real-time set-up
    sched_fifo: false
    lock_memory: false
robot:
  wheel_radius_m: 0.030
  baseline_m: 0.250
  ticks_per_rev: 2048
  max_wheel_rad_s: 20       # below the wheel boards' 30 rad/s clamp
  start: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
  start_sigma_xy_m: 0.0001    # the start pose is known (the scenarios' initial_sigma_*)
  start_sigma_yaw_deg: 0.01
camera_floor:
  width_px: 160
  height_px: 120
  fx: 138.56406460551018
  fy: 138.56406460551018
  cx: 79.5
  cy: 59.5
  mount: {x_m: 0.10, y_m: 0.0, z_m: 0.30, pitch_deg: 75}
  # no homography: computed from the intrinsics and the mount
  threshold: 110
  hough_votes: 40
  frame_period_ms: 100
  sigma_image_px: 0.5
  sigma_rho_m: 0.002
  sigma_alpha_deg: 0.2
camera_marker:
  width_px: 320
  height_px: 240
  fx: 277.12812921102037
  fy: 277.12812921102037
  cx: 159.5
  cy: 119.5
  pan_tilt: {pivot_x_m: 0.05, pivot_y_m: 0.0, pivot_z_m: 0.45, camera_x_m: 0.03, camera_y_m: 0.0, camera_z_m: 0.05}
  marker: {width_m: 0.20, height_m: 0.16, centre_height_m: 0.35, back_offset_m: 0.06}
  frame_period_ms: 100
  vertex_sigma_px: 0.5
slam:
  odometry_noise_gain: 0.005      # M_R = M_L of Eq. 3.17
  calibration_sigma_radius: 0.005
  calibration_sigma_baseline: 0.01
  association_rho_m: 0.25
  association_alpha_deg: 15
  max_landmarks: 48
navigation:
  humanoid: {turn_start_deg: 20, turn_done_deg: 3, walk_start_m: 0.10, walk_done_m: 0.04, grid_half_width_m: 0.10}
  follower:
    distance_m: 1.2
    critical_angle_deg: 50
    robot_radius_m: 0.25
    pan_limit_deg: 80
    reposition_tolerance_m: 0.05
    centred_tolerance_deg: 3
    candidate_steps: 36
  sequencer: {reference_speed_m_s: 0.05, reference_lead_max_m: 0.25, leg_done_m: 0.06, curve_step_deg: 30,
              heading_done_deg: 4}
  position:
    kp_distance_1_s: 0.8
    ki_distance_1_s2: 0.05
    kp_heading_1_s: 2.0
    ki_heading_1_s2: 0.1
    max_speed_m_s: 0.3
    arrive_radius_m: 0.03
    drive_heading_limit_deg: 70
  # The humanoid's gait: the motion model of its pose filter. `coopnav sim`
  # replaces the speeds with the scenario's `humanoid` (an exact calibration).
  gait: {walk_speed_m_s: 0.08, backward_speed_m_s: 0.06, turn_rate_deg_s: 20, speed_time_constant_ms: 150,
         command_latency_ms: 150}
can:
  interface: inprocess      # the simulator's in-process bus (vcan0 with coopnav sim --can vcan0)
  heartbeat_timeout_ms: 300
ir:
  host: 127.0.0.1           # the simulator's IRTrans server on loopback
  port: 21000
  repeat_period_ms: 1000
  lost_stop_ms: 500
  server_lost_abort_ms: 10000
mission:
  humanoid_start: {x_m: 1.2, y_m: 0.0, yaw_deg: 0}
  legs:                     # as curve90.yaml (straight5m.yaml: one leg, straight_m: 5.0)
    - straight_m: 2.0
    - turn_deg: 90
    - straight_m: 2.0
  marker_search_timeout_ms: 5000
  timeout_s: 600
