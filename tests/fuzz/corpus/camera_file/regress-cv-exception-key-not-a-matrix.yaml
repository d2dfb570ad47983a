%YAML:1.0
---
image_width: 160
image_height: 120
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.3856406460551018e+02, 0., 7.9500000000000000e+01, 0.,
       1.3856406460551018e+02, 5.9500000000000000e+01, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   ro/tmp/coopnav-fuzz-27826-in.yamlta: [ -2.1e-01, 4.5e-02, 1.0e-03, -2.0e-03, 0. ]
rms: 2.4e-01
