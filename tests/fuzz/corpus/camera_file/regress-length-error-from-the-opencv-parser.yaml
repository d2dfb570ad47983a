%YAML:1.0
---
image_width: 160
image_height: 120
iamera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   : adat[ 1.3%YAML:1.0
---
image_width: 160
image_height: 120
iamera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.3856406460551018e+02, 0., 7.9500000000000000e+01, 0.,
       1856406460551018e+02, 0., 7.9500.385640ÿÿÿÿÿÿÿÿÿ6460551018e+02000000000, 0