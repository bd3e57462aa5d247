name: square-plate-large
description: Square plate, 400 mm side, 8 mm thick; large enough for the vertex-face cup bound's plane assumption on 100 mm objects.
kind: plate
params: {side: 0.4, thickness: 0.008}
