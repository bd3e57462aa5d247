name: square-plate
description: Square plate, 200 mm side, 8 mm thick; a face rests on it.
kind: plate
params: {side: 0.2, thickness: 0.008}
