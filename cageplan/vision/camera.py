"""Camera models: the orthographic top view and the pinhole camera (on the palm).

Conventions
-----------
- Pinhole pixels follow OpenCV: ``(u, v)`` = (column, row), the centre of
  the top-left pixel at ``(0, 0)``; the camera frame has x to the right, y
  down and z along the optical axis (into the scene).
- ``pose`` maps camera coordinates to the world: ``p_w = R p_c + t``. A
  camera on the palm is the scissors paper's eq. (1), ``p_w = p_palm +
  R_palm p_c``, when the camera frame is the palm frame; a camera mounted
  with an offset composes ``pose = palm @ camera_in_palm``.
- Distortion coefficients are OpenCV's ``(k1, k2, p1, p2[, k3[, k4, k5,
  k6]])``.
- :class:`TopViewCamera` is the orthographic special case: a scale and the
  table point at the top-left pixel *corner* (its pixel ``(i, j)`` covers
  ``[i, i + 1] x [j, j + 1]``), as the hole finder has always used.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import GeometryError
from ..geometry.transforms import pose_matrix, rpy_to_matrix

#: Distortion coefficients smaller than this are no distortion (the ideal
#: pinhole path skips OpenCV's iterative undistortion).
NO_DISTORTION = 1e-15


@dataclass(frozen=True)
class TopViewCamera:
    """Pixel <-> table mapping of an orthographic top view.

    Attributes
    ----------
    pixels_per_metre : float
    origin : (2,) float
        Table point (x, y) in metres at the top-left pixel corner.
    Image rows grow towards -y, columns towards +x.
    """

    pixels_per_metre: float
    origin: np.ndarray

    def to_table(self, pixels) -> np.ndarray:
        """(n, 2) pixel (column, row) coordinates -> (n, 2) table metres."""
        pixels = np.asarray(pixels, dtype=np.float64)
        return np.column_stack(
            [
                self.origin[0] + pixels[:, 0] / self.pixels_per_metre,
                self.origin[1] - pixels[:, 1] / self.pixels_per_metre,
            ]
        )

    def to_pixels(self, points) -> np.ndarray:
        """(n, 2) table metres -> (n, 2) pixel (column, row) coordinates."""
        points = np.asarray(points, dtype=np.float64)
        return np.column_stack(
            [
                (points[:, 0] - self.origin[0]) * self.pixels_per_metre,
                (self.origin[1] - points[:, 1]) * self.pixels_per_metre,
            ]
        )


def intrinsic_matrix(fx: float, fy: float, cx: float, cy: float) -> np.ndarray:
    """(3, 3) float camera matrix ``K``."""
    return np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])


#: Camera-to-world rotation of a camera looking straight down with its x
#: along world +x: roll 180 degrees, so camera y is world -y and the optical
#: axis world -z.
LOOKING_DOWN = rpy_to_matrix([180.0, 0.0, 0.0])


@dataclass(frozen=True, eq=False)
class PinholeCamera:
    """A calibrated pinhole camera with lens distortion and a pose in the world.

    Attributes
    ----------
    matrix : (3, 3) float
        Intrinsics ``K``.
    image_size : (2,) int
        ``(width, height)`` in pixels.
    pose : (4, 4) float
        Camera frame -> world.
    distortion : (k,) float
        OpenCV coefficients; all zero for an ideal pinhole.
    """

    matrix: np.ndarray
    image_size: tuple
    pose: np.ndarray = field(default_factory=lambda: np.eye(4))
    distortion: np.ndarray = field(default_factory=lambda: np.zeros(5))

    # -- construction ------------------------------------------------------
    @classmethod
    def on_palm(cls, matrix, image_size, palm_pose, camera_in_palm=None, distortion=None) -> "PinholeCamera":
        """A camera carried by the palm: ``pose = palm_pose @ camera_in_palm``.

        With ``camera_in_palm`` the identity (the default) the camera frame is
        the palm frame and a camera point maps to the world by the scissors
        paper's eq. (1), ``p_w = p_palm + R_palm p_c``.

        Parameters
        ----------
        matrix : (3, 3) float
        image_size : (2,) int
        palm_pose : (4, 4) float
            Palm frame -> world (``R_palm``, ``p_palm``).
        camera_in_palm : (4, 4) float, optional
            Camera frame -> palm frame.
        distortion : (k,) float, optional
        """
        mount = np.eye(4) if camera_in_palm is None else np.asarray(camera_in_palm, dtype=np.float64)
        return cls(
            np.asarray(matrix, dtype=np.float64),
            (int(image_size[0]), int(image_size[1])),
            np.asarray(palm_pose, dtype=np.float64) @ mount,
            np.zeros(5) if distortion is None else np.asarray(distortion, dtype=np.float64),
        )

    @classmethod
    def looking_down(cls, focal: float, image_size, position, yaw_deg: float = 0.0, distortion=None) -> "PinholeCamera":
        """A camera at ``position`` looking straight down, principal point at the image centre.

        ``yaw_deg`` turns it about the vertical; at 0 image columns grow
        towards world +x and rows towards world -y.
        """
        width, height = int(image_size[0]), int(image_size[1])
        rotation = rpy_to_matrix([0.0, 0.0, yaw_deg]) @ LOOKING_DOWN
        return cls(
            intrinsic_matrix(focal, focal, 0.5 * (width - 1), 0.5 * (height - 1)),
            (width, height),
            pose_matrix(np.asarray(position, dtype=np.float64), rotation),
            np.zeros(5) if distortion is None else np.asarray(distortion, dtype=np.float64),
        )

    def with_pose(self, pose) -> "PinholeCamera":
        return PinholeCamera(self.matrix, self.image_size, np.asarray(pose, dtype=np.float64), self.distortion)

    def without_distortion(self) -> "PinholeCamera":
        """The same camera with an ideal lens (what :meth:`undistort_image` produces)."""
        return PinholeCamera(self.matrix, self.image_size, self.pose, np.zeros(5))

    # -- properties --------------------------------------------------------
    @property
    def rotation(self) -> np.ndarray:
        """(3, 3) float camera -> world rotation."""
        return self.pose[:3, :3]

    @property
    def centre(self) -> np.ndarray:
        """(3,) float optical centre in the world."""
        return self.pose[:3, 3]

    @property
    def distorted(self) -> bool:
        return bool(np.any(np.abs(self.distortion) > NO_DISTORTION))

    # -- frames ------------------------------------------------------------
    def to_world(self, points_camera) -> np.ndarray:
        """(n, 3) camera-frame points -> (n, 3) world points (eq. 1 for a palm camera)."""
        points = np.atleast_2d(np.asarray(points_camera, dtype=np.float64))
        return points @ self.rotation.T + self.centre

    def to_camera(self, points_world) -> np.ndarray:
        """(n, 3) world points -> (n, 3) camera-frame points."""
        points = np.atleast_2d(np.asarray(points_world, dtype=np.float64))
        return (points - self.centre) @ self.rotation

    def depth(self, points_world) -> np.ndarray:
        """(n,) float distance of world points along the optical axis."""
        return self.to_camera(points_world)[:, 2]

    # -- projection --------------------------------------------------------
    def project(self, points_world) -> np.ndarray:
        """(n, 3) world points -> (n, 2) pixels, with the lens distortion.

        Raises
        ------
        GeometryError
            If a point is not in front of the camera.
        """
        camera = self.to_camera(points_world)
        if np.any(camera[:, 2] <= 0):
            raise GeometryError(f"{int(np.sum(camera[:, 2] <= 0))} points are behind the camera")
        normalised = camera[:, :2] / camera[:, 2:3]
        return self.distort(normalised)

    def distort(self, normalised) -> np.ndarray:
        """(n, 2) ideal normalised coordinates ``(x/z, y/z)`` -> (n, 2) pixels."""
        normalised = np.asarray(normalised, dtype=np.float64).reshape(-1, 2)
        if self.distorted:
            import cv2

            points = np.column_stack([normalised, np.ones(len(normalised))])
            pixels, _ = cv2.projectPoints(points, np.zeros(3), np.zeros(3), self.matrix, self.distortion)
            return pixels.reshape(-1, 2)
        return normalised * np.diag(self.matrix)[:2] + self.matrix[:2, 2]

    def normalised(self, pixels) -> np.ndarray:
        """(n, 2) pixels -> (n, 2) ideal normalised coordinates (OpenCV's iterative undistortion)."""
        pixels = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
        if self.distorted:
            import cv2

            # OpenCV's default of 5 iterations leaves micrometres at the corners: iterate to convergence
            criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-14)
            return cv2.undistortPoints(
                pixels.reshape(-1, 1, 2), self.matrix, self.distortion, None, None, None, criteria
            ).reshape(-1, 2)
        return (pixels - self.matrix[:2, 2]) / np.diag(self.matrix)[:2]

    def rays(self, pixels) -> np.ndarray:
        """(n, 2) pixels -> (n, 3) unit ray directions in the world (origin: :attr:`centre`)."""
        xy = self.normalised(pixels)
        directions = np.column_stack([xy, np.ones(len(xy))]) @ self.rotation.T
        return directions / np.linalg.norm(directions, axis=1, keepdims=True)

    def back_project(self, pixels, plane_z: float) -> np.ndarray:
        """(n, 2) pixels -> (n, 3) world points where their rays meet the plane ``z = plane_z``.

        Raises
        ------
        GeometryError
            If a ray runs parallel to the plane or meets it behind the camera.
        """
        directions = self.rays(pixels)
        dz = directions[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            scale = (plane_z - self.centre[2]) / dz
        bad = ~np.isfinite(scale) | (scale <= 0)
        if bad.any():
            raise GeometryError(
                f"{int(bad.sum())} pixel rays do not meet the plane z = {plane_z:g} in front of the camera "
                f"(camera at z = {self.centre[2]:g})"
            )
        return self.centre + scale[:, None] * directions

    def to_table(self, pixels, plane_z: float = 0.0) -> np.ndarray:
        """(n, 2) pixels -> (n, 2) world (x, y) on the plane ``z = plane_z``."""
        return self.back_project(pixels, plane_z)[:, :2]

    def metres_per_pixel(self, point_world) -> float:
        """Size of one pixel at a world point (the mean focal length at its depth)."""
        depth = float(self.depth(np.asarray(point_world, dtype=np.float64).reshape(1, 3))[0])
        return depth / float(np.mean(np.diag(self.matrix)[:2]))

    def pixel_grid(self, samples: int = 1) -> np.ndarray:
        """(h * w * samples^2, 2) sample points: ``samples x samples`` per pixel, row-major.

        The samples of a pixel are the centres of its ``samples x samples``
        sub-pixels, so they average to the pixel centre.
        """
        width, height = self.image_size
        offsets = (np.arange(samples) + 0.5) / samples - 0.5
        u = (np.arange(width)[:, None] + offsets[None, :]).ravel()
        v = (np.arange(height)[:, None] + offsets[None, :]).ravel()
        uu, vv = np.meshgrid(u, v)
        return np.column_stack([uu.ravel(), vv.ravel()])

    # -- images ------------------------------------------------------------
    def undistort_image(self, image) -> np.ndarray:
        """The image as an ideal pinhole with the same ``K`` would see it (OpenCV's remap).

        Returns the image unchanged when the lens has no distortion.
        """
        if not self.distorted:
            return image
        import cv2

        return cv2.undistort(image, self.matrix, self.distortion)

    def check_image(self, image, source: str = "image") -> None:
        """Refuse an image whose size is not the calibrated one.

        Raises
        ------
        GeometryError
        """
        height, width = image.shape[:2]
        if (width, height) != tuple(self.image_size):
            raise GeometryError(
                f"{source}: image is {width} x {height} pixels, the camera is calibrated for "
                f"{self.image_size[0]} x {self.image_size[1]}"
            )
