# A 640 x 480 camera 150 mm above the table, looking straight down (image columns along world +x):
# 0.15 mm per pixel on the table, a hex nut is about 110 pixels across. For `cageplan fourpin place --image`.
description: top-down workpiece camera for small parts (tests/data/vision_sets.py renders the hex nut set with it)
image_size: [640, 480]
intrinsics: {fx: 1000.0, fy: 1000.0, cx: 319.5, cy: 239.5}
palm: {position: [0.0, 0.0, 0.15], rpy: [180, 0, 0]}
table_height: 0.0
