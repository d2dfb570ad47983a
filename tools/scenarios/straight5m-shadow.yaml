# straight5m-shadow — straight5m.yaml with a dimmer half of the floor: beyond
# x = 2.5 m (half-way along the path) the floor is lit at 45 % (a shadow with
# a sharp edge across the path), so the tiles there are at gray ~92, below
# straight5m's global threshold (110). The floor camera uses the local
# threshold instead (a joint is darker than 60 % of its 31 px neighbourhood's
# mean), which also keeps the shadow's edge, a step of 55 %, from being taken
# for a joint (docs/vision.md, "Uneven light").
# Everything else is straight5m.yaml's (its comments below).
# straight5m — the main job (thesis §4.8, Figs. 4.15-4.18): the
# wheeled robot walks the humanoid 5 m in a straight line. The humanoid's foot
# slip is such that, open loop, it ends >= 0.5 m off the line after 5 m
# (tests/host/sim/test_scenario_mission.cpp checks this for seeds 1..10); the
# thesis's humanoid drifted ~0.24 m with the loop closed.
# Run: coopnav sim straight5m --out DIR. Keys: docs/scenarios.md.
# Lengths in metres, angles in degrees, counter-clockwise from the world x-axis.

# Default seed of the run (`coopnav sim` may override it; the world simulator
# takes its seed from its caller).
seed: 1

# The tiled floor the robot's SLAM maps: a 0.5 m grid of joint lines covering
# the whole path (x 0..6.2 m, y ~0) with at least 1.5 m of margin on every
# side: lines x = -1.5, -1.0, ..., 8.0 (20) and y = -2.0, -1.5, ..., 2.0 (9).
# The line y = 0 runs under the path, so the floor camera sees a line along
# the direction of travel (the lateral position is observable) as well as the
# lines across it.
floor:
  grid: {spacing_x_m: 0.5, spacing_y_m: 0.5, count_x: 20, count_y: 9,
         origin_x_m: -1.5, origin_y_m: -2.0, rotation_deg: 0}
  line_width_m: 0.01
  tile_gray: 0.80
  line_gray: 0.25
  lighting: {shadow: {rho_m: 2.5, alpha_deg: 0, light: 0.45}}

# The wheeled robot: starts 1.2 m behind the humanoid, facing it (and the
# marker on its back). Its pose is known at the start (thesis assumption; the
# filter starts there). No `path`: in a mission the host drives the robot.
# step_m is the world's slip reference length (slip variance per step_m of travel).
robot:
  start: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
  step_m: 0.03

# The floor camera (as in thesis-3.5.yaml): 160x120, on the robot 0.10 m ahead
# of the wheel axis and 0.30 m above the floor, tilted 75° down from the
# horizontal, so it sees the floor just ahead of the robot; threshold is the
# binarisation level of the line detector (0..255).
camera_floor:
  width_px: 160
  height_px: 120
  hfov_deg: 60
  mount: {x_m: 0.10, y_m: 0.0, z_m: 0.30, pitch_deg: 75}
  noise_sigma_gray: 6
  supersample: 2
  threshold: 110
  local_threshold: {block_px: 31, percent: 60}

# Odometry: the nominal geometry the host assumes, and the truth's errors
# (true = nominal * (1 + error)): wheel radii +0.5 % / -0.4 %, baseline +1 %,
# wheel slip as in thesis-3.5 (relative, per step_m of travel).
odometry:
  wheel_radius_m: 0.030
  baseline_m: 0.250
  ticks_per_rev: 2048
  wheel_radius_right_error: 0.005
  wheel_radius_left_error: -0.004
  baseline_error: 0.010
  slip_sigma: 0.005
  noise_gain: 0.005      # M_R = M_L of Eq. 3.17 (std of wheel-angle error per radian) = slip_sigma

# EKF-SLAM settings: measurement noise, the start pose's prior (known start:
# tight) and the prior σ of the odometry calibration it estimates (relative
# errors of each wheel radius and of the baseline); the true errors above are
# within 1 σ.
filter:
  sigma_image_px: 0.5
  sigma_rho_m: 0.002
  sigma_alpha_deg: 0.2
  initial_sigma_xy_m: 0.0001
  initial_sigma_yaw_deg: 0.01
  calibration_sigma_radius: 0.005
  calibration_sigma_baseline: 0.01

# The humanoid (Robosapien, IR-commanded): starts 1.2 m ahead of the robot,
# facing +x (its back and marker towards the robot). Gait: forward 0.08 m/s,
# backward 0.06 m/s, turns on the spot at 20 °/s. Foot slip: a constant yaw
# drift per metre walked (its sign drawn once per run), a random-walk heading
# noise and a sideways slip; command_latency_s is the IR transmission and
# gait start delay. With 3.5 °/m, open loop, the humanoid ends 0.52..1.05 m
# (mean 0.76 m) off a 5 m straight line over seeds 1..200: it cannot walk
# 5 m straight without the wheeled robot (thesis §4.8).
humanoid:
  start: {x_m: 1.2, y_m: 0.0, yaw_deg: 0}
  walk_speed_m_s: 0.08
  backward_speed_m_s: 0.06
  turn_rate_deg_s: 20
  yaw_drift_deg_per_m: 3.5
  yaw_noise_deg_per_sqrt_m: 0.86
  lateral_slip_ratio: 0.02
  turn_rate_noise_ratio: 0.05
  command_latency_s: 0.15

# The marker camera on the pan-tilt head: 320x240 (a 0.20 m marker spans ~45 px at 1.2 m; at 160x120 the P4P heading scattered by ~10° rms), 60° horizontal field of
# view, no lens distortion (k1..k3 may be given). The pan-tilt pivot is 0.05 m
# ahead of the wheel axis, 0.45 m up; the camera centre sits 0.03 m forward
# and 0.05 m up from the pivot, its optical axis along the head's x-axis.
camera_marker:
  width_px: 320
  height_px: 240
  hfov_deg: 60
  mount: {x_m: 0.05, y_m: 0.0, z_m: 0.45, forward_m: 0.03, up_m: 0.05}
  noise_sigma_gray: 4
  supersample: 2

# The mission: legs walked from humanoid.start along its heading; straight_m
# in metres, turn_deg on the spot, positive = counter-clockwise.
mission:
  - straight_m: 5.0
