# The SLAM experiment of thesis §3.5 (Table 3.2, Figs. 3.7 and 3.8): a floor
# with joint lines at x = 1.08, 2.16, 3.24 m and y = 0.98, 1.96, 2.94 m; the
# robot starts at (3.3, 3.1, -110°) — unknown to the filter, which starts at
# (0, 0, 0°) — drives forward, turns in place and returns along about the same
# path (~250 iterations), seeing all six lines with a 160x120 floor camera.
# Lengths in metres, angles in degrees CCW from the world x-axis.
seed: 1
floor:
  lines:
    - {rho_m: 1.08, alpha_deg: 0}
    - {rho_m: 2.16, alpha_deg: 0}
    - {rho_m: 3.24, alpha_deg: 0}
    - {rho_m: 0.98, alpha_deg: 90}
    - {rho_m: 1.96, alpha_deg: 90}
    - {rho_m: 2.94, alpha_deg: 90}
  line_width_m: 0.01
  tile_gray: 0.80
  line_gray: 0.25
robot:
  start: {x_m: 3.3, y_m: 3.1, yaw_deg: -110}
  step_m: 0.03
  step_deg: 6
  path:
    - forward_m: 0.4
    - arc: {radius_m: 1.0, angle_deg: -30}
    - forward_m: 2.4
    - rotate_deg: 180
    - forward_m: 2.4
    - arc: {radius_m: 1.0, angle_deg: 30}
    - forward_m: 0.4
camera_floor:
  width_px: 160
  height_px: 120
  hfov_deg: 60
  mount: {x_m: 0.10, y_m: 0.0, z_m: 0.30, pitch_deg: 75}
  noise_sigma_gray: 6
  supersample: 2
  threshold: 110
odometry:
  wheel_radius_m: 0.030
  baseline_m: 0.250
  ticks_per_rev: 2048
  wheel_radius_right_error: 0.0015
  wheel_radius_left_error: -0.0010
  baseline_error: 0.020
  slip_sigma: 0.005
  noise_gain: 0.005      # M_R = M_L of Eq. 3.17 (std of wheel-angle error per radian) = slip_sigma
filter:
  sigma_image_px: 0.5
  sigma_rho_m: 0.002
  sigma_alpha_deg: 0.2
  initial_sigma_xy_m: 0.0001
  initial_sigma_yaw_deg: 0.01
  # Prior σ of the odometry calibration the filter estimates (relative errors of
  # each wheel radius and of the baseline, as after a bench calibration); the
  # scenario's true errors above are 1.5, 1 and 2 σ.
  calibration_sigma_radius: 0.001
  calibration_sigma_baseline: 0.01
