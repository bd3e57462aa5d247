# A 640 x 480 camera 450 mm above the table, looking straight down: 0.45 mm per pixel on the table,
# a 288 x 216 mm field of view; the 80 mm piston is about 180 pixels across.
description: top-down workpiece camera for large parts (the piston set of tests/data/vision_sets.py)
image_size: [640, 480]
intrinsics: {fx: 1000.0, fy: 1000.0, cx: 319.5, cy: 239.5}
palm: {position: [0.0, 0.0, 0.45], rpy: [180, 0, 0]}
table_height: 0.0
