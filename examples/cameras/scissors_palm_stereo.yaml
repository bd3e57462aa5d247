# The scissors paper's set-up: a camera on the palm (p_w = p_palm + R_palm p_c, the camera frame is the
# palm frame), 500 mm above the table, looking down, and a second camera 60 mm to its right (a rectified
# pair) for the distance. 640 x 480, 66 degrees across. For `cageplan scissors locate --right`.
description: palm stereo camera of the scissors sets (tests/data/vision_sets.py, 450 px focal length)
image_size: [640, 480]
intrinsics: {fx: 450.0, fy: 450.0, cx: 319.5, cy: 239.5}
palm: {position: [0.0, 0.0, 0.5], rpy: [180, 0, 0]}
table_height: 0.0
stereo: {baseline: 0.06}
