# Host configuration for the digital twin: `coopnav run --config config/twin.yaml`
# drives `coopnav twin straight5m --config config/twin.yaml` as it would drive the
# robot — the boards on SocketCAN (vcan0), the two cameras as V4L2 loopback
# devices (/dev/video10 floor, /dev/video11 marker), the humanoid's IRTrans
# server on 127.0.0.1:21000. Set-up and a whole run: docs/twin.md.
# The geometry, cameras and mission are the bundled straight5m scenario's
# (tools/scenarios/straight5m.yaml), as a perfect calibration would give them;
# `coopnav twin` refuses a file that disagrees with its scenario and names the
# key. Every key: docs/config.md. Units: metres, degrees (*_deg), milliseconds
# (*_ms), seconds (*_s).
loop:
  period_ms: 20
  rt:
    sched_fifo: true        # needs CAP_SYS_NICE (or root); refused steps are reported, not fatal
    priority: 80
    cpu: -1                 # do not pin: the twin runs on the same machine
    lock_memory: true
    tune_malloc: true
    prefault_stack_kib: 512
    prefault_heap_kib: 65536
robot:
  wheel_radius_m: 0.030
  baseline_m: 0.250
  ticks_per_rev: 2048
  max_wheel_rad_s: 20       # below the wheel boards' 30 rad/s clamp
  start: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
  start_sigma_xy_m: 0.0001    # the start pose is known (the scenarios' initial_sigma_*)
  start_sigma_yaw_deg: 0.01
camera_floor:
  device: /dev/video10      # the twin writes, coopnav run reads (v4l2loopback)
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
  frame_period_ms: 33.333  # 30 fps, as a UVC webcam
  sigma_image_px: 0.5
  sigma_rho_m: 0.002
  sigma_alpha_deg: 0.2
camera_marker:
  device: /dev/video11
  width_px: 320
  height_px: 240
  fx: 277.12812921102037
  fy: 277.12812921102037
  cx: 159.5
  cy: 119.5
  pan_tilt: {pivot_x_m: 0.05, pivot_y_m: 0.0, pivot_z_m: 0.45, camera_x_m: 0.03, camera_y_m: 0.0, camera_z_m: 0.05}
  marker: {width_m: 0.20, height_m: 0.16, centre_height_m: 0.35, back_offset_m: 0.06}
  frame_period_ms: 33.333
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
can:
  interface: vcan0          # the twin bridges its simulated boards here
  heartbeat_timeout_ms: 300
ir:
  host: 127.0.0.1           # the twin's IRTrans server on loopback
  port: 21000
  repeat_period_ms: 1000
  lost_stop_ms: 500
  server_lost_abort_ms: 10000
mission:
  humanoid_start: {x_m: 1.2, y_m: 0.0, yaw_deg: 0}
  legs:                     # as straight5m.yaml
    - straight_m: 5.0
  marker_search_timeout_ms: 5000
  timeout_s: 600
