%YAML:1.0
---
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: f
   data: [ 600., 0., 319.5, 0., 600., 239.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: turn_done_deg4
   cols: 1
   dt: d
   data: [ 0.1, -0.05, 0., 0. ]
image_width: 640
image_height: 480
