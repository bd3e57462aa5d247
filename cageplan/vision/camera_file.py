"""Camera YAML files: intrinsics, distortion, the palm pose, the table and the stereo baseline.

```yaml
image_size: [640, 480]                             # width, height in pixels
intrinsics: {fx: 800.0, fy: 800.0, cx: 319.5, cy: 239.5}   # pixels; (0, 0) is the top-left pixel's centre
distortion: [-0.05, 0.01, 0.0, 0.0, 0.0]          # optional: OpenCV's k1, k2, p1, p2[, k3[, k4, k5, k6]]
palm: {position: [0.0, 0.0, 0.35], rpy: [180, 0, 0]}   # palm pose in the world (degrees): p_w = p_palm + R_palm p_c
camera_in_palm: {position: [0, 0, 0], rpy: [0, 0, 0]}  # optional camera frame in the palm frame (default: the same)
table_height: 0.0                                  # optional: z of the table top (default 0)
stereo: {baseline: 0.06}                           # optional: a rectified pair, the right camera B along camera +x
```

Lengths are metres. The camera frame is OpenCV's: x right, y down, z along
the optical axis; ``rpy: [180, 0, 0]`` looks straight down with image
columns along world +x. Every problem names its key path, the bad value and
what was expected, and all of them come in one
:class:`~cageplan.errors.ConfigError`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ConfigError
from ..schema import Problems, parse_pose, read_yaml
from .camera import PinholeCamera, intrinsic_matrix

CAMERA_KEYS = (
    "description",
    "image_size",
    "intrinsics",
    "distortion",
    "palm",
    "camera_in_palm",
    "table_height",
    "stereo",
)
REQUIRED_KEYS = ("image_size", "intrinsics", "palm")
INTRINSIC_KEYS = ("fx", "fy", "cx", "cy")
DISTORTION_LENGTHS = (4, 5, 8)


@dataclass(frozen=True, eq=False)
class CameraSetup:
    """What a camera file describes.

    Attributes
    ----------
    camera : PinholeCamera
        The (left) camera, posed on the palm.
    table_z : float
        Height of the table top.
    baseline : float or None
        Stereo baseline of a rectified pair (metres), if any.
    source : str
    """

    camera: PinholeCamera
    table_z: float = 0.0
    baseline: float | None = None
    source: str = "camera"

    @property
    def right(self) -> PinholeCamera | None:
        """The right camera of the rectified pair: the left one moved ``baseline`` along its own x axis."""
        if self.baseline is None:
            return None
        shift = np.eye(4)
        shift[0, 3] = self.baseline
        return self.camera.with_pose(self.camera.pose @ shift)


def parse_camera(problems: Problems, raw, path: str = "", source: str = "camera") -> CameraSetup | None:
    """Validate a camera mapping; problems go to ``problems`` with key paths under ``path``."""

    def key(name: str) -> str:
        return f"{path}.{name}" if path else name

    if not isinstance(raw, dict):
        problems.add(path or "camera", f"must be a mapping of the keys {', '.join(CAMERA_KEYS)}, got {raw!r}")
        return None
    problems.mapping(path, raw, CAMERA_KEYS, required=REQUIRED_KEYS)
    before = len(problems.items)
    size = raw.get("image_size")
    if size is not None:
        ok = (
            isinstance(size, (list, tuple))
            and len(size) == 2
            and all(isinstance(v, int) and not isinstance(v, bool) and v > 0 for v in size)
        )
        if not ok:
            problems.add(key("image_size"), f"must be [width, height], two whole numbers of pixels > 0, got {size!r}")
            size = None
    values = {}
    intrinsics = raw.get("intrinsics")
    if intrinsics is not None and problems.mapping(key("intrinsics"), intrinsics, INTRINSIC_KEYS, INTRINSIC_KEYS):
        for name in INTRINSIC_KEYS:
            if name in intrinsics:
                values[name] = problems.number(
                    key(f"intrinsics.{name}"), intrinsics[name], positive=name in ("fx", "fy")
                )
        if size is not None:
            for name, limit in (("cx", size[0]), ("cy", size[1])):
                value = values.get(name)
                if value is not None and not 0 <= value <= limit - 1:
                    problems.add(
                        key(f"intrinsics.{name}"),
                        f"must lie inside the image, from 0 to {limit - 1} pixels, got {value:g}",
                    )
    distortion = np.zeros(5)
    if "distortion" in raw:
        coefficients = raw["distortion"]
        ok = (
            isinstance(coefficients, (list, tuple))
            and len(coefficients) in DISTORTION_LENGTHS
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) and np.isfinite(v) for v in coefficients)
        )
        if ok:
            distortion = np.asarray(coefficients, dtype=np.float64)
        else:
            problems.add(
                key("distortion"),
                "must be a list of 4, 5 or 8 numbers (OpenCV's k1, k2, p1, p2[, k3[, k4, k5, k6]]), "
                f"got {coefficients!r}",
            )
    palm = parse_pose(problems, key("palm"), raw.get("palm")) if "palm" in raw else None
    mount = parse_pose(problems, key("camera_in_palm"), raw.get("camera_in_palm"))
    table_z = 0.0
    if "table_height" in raw:
        table_z = problems.number(key("table_height"), raw["table_height"])
    baseline = None
    if "stereo" in raw:
        stereo = problems.mapping(key("stereo"), raw["stereo"], ("baseline",), required=("baseline",))
        if stereo is not None and "baseline" in stereo:
            baseline = problems.number(key("stereo.baseline"), stereo["baseline"], positive=True)
    if len(problems.items) > before or size is None or palm is None or None in values.values() or len(values) < 4:
        return None
    if table_z is None:
        return None
    camera = PinholeCamera.on_palm(
        intrinsic_matrix(values["fx"], values["fy"], values["cx"], values["cy"]), size, palm, mount, distortion
    )
    if camera.centre[2] <= table_z:
        problems.add(
            key("palm.position"),
            f"the camera must be above the table (z > table_height {table_z:g}), got z = {camera.centre[2]:g}",
        )
        return None
    if camera.rotation[2, 2] >= 0:
        problems.add(
            key("palm"),
            "the camera must look down at the table (its optical axis, camera z, pointing below the horizon), "
            f"got an axis of {np.round(camera.rotation[:, 2], 6).tolist()} in the world",
        )
        return None
    return CameraSetup(camera=camera, table_z=float(table_z), baseline=baseline, source=source)


def load_camera(path) -> CameraSetup:
    """Read a camera YAML file.

    Raises
    ------
    ConfigError
        Every problem of the file, each with its key path, the bad value and
        what was expected (source: the file).
    """
    path = Path(path)
    raw = read_yaml(path)
    problems = Problems(path.parent)
    setup = parse_camera(problems, raw, source=str(path))
    if problems.items or setup is None:
        raise ConfigError(problems.items or ["camera: the file describes no camera"], source=str(path))
    return setup
