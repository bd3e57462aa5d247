"""Pictures in, poses and grasps out.

Modules, one per concept:

- :mod:`~cageplan.vision.camera`: the orthographic :class:`TopViewCamera` and
  the :class:`PinholeCamera` (intrinsics, distortion, a pose; on the palm by
  the scissors paper's eq. 1), back-projection onto the table plane;
- :mod:`~cageplan.vision.camera_file`: camera YAML files;
- :mod:`~cageplan.vision.contour`: silhouettes, holes and the one object on a
  table;
- :mod:`~cageplan.vision.render`: test pictures with ground truth (exact top
  views, ray-traced pinhole pictures);
- :mod:`~cageplan.vision.pose`: a workpiece's resting pose, position and yaw
  from one picture;
- :mod:`~cageplan.vision.scissors`: handle pair and orientation (Hough
  segments, majority vote);
- :mod:`~cageplan.vision.stereo`: distance from a rectified pair;
- :mod:`~cageplan.vision.annotate`: annotated pictures;
- :mod:`~cageplan.vision.four_pin`: four-pin placements from a picture (and
  the 3D check of the detected pose);
- :mod:`~cageplan.vision.commands`: the CLI commands.

This package's ``__init__`` imports only the camera, contour and render
modules (numpy and cageplan's geometry): the cage builders import it, so it
must not import them back.
"""

from __future__ import annotations

from .camera import PinholeCamera, TopViewCamera
from .contour import (
    MAX_HOLES,
    MAX_OBJECTS,
    SPECK_PIXELS,
    ObjectMask,
    holes_from_image,
    load_image,
    mask_silhouette,
    object_mask,
    silhouette_from_image,
)
from .render import render, render_top_view

__all__ = [
    "MAX_HOLES",
    "MAX_OBJECTS",
    "SPECK_PIXELS",
    "ObjectMask",
    "PinholeCamera",
    "TopViewCamera",
    "holes_from_image",
    "load_image",
    "mask_silhouette",
    "object_mask",
    "render",
    "render_top_view",
    "silhouette_from_image",
]
