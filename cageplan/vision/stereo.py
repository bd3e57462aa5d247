"""Distance by stereo on a rectified pair.

For a rectified pair (same intrinsics, the right camera ``B`` along the left
camera's x axis, no distortion after undistortion) a point at depth ``Z``
appears ``d = f B / Z`` pixels further left in the right image, on the same
row. Two ways to get disparities on the object:

- :func:`handle_stereo`: the handle centres (sub-pixel ellipse centres) found
  in both pictures, matched along their rows. The visible opening of a
  through-hole is where its top and bottom rims overlap, so its centre is
  that of the mid-thickness plane: the distance is that of the handles.
- :func:`feature_stereo`: SIFT features (SURF is non-free) on the object,
  matched with Lowe's ratio test and kept only when they lie on the same row
  (the epipolar line) with a positive disparity; the median depth. Outline
  features lie on the top and on the bottom rims, so this is a distance to
  the object's thickness, not to one plane.

Distances are depths along the left camera's optical axis.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError

log = logging.getLogger(__name__)

#: Largest row difference (pixels) of a match on a rectified pair.
EPIPOLAR_ROWS = 1.0

#: Lowe's ratio test.
RATIO = 0.75


@dataclass(frozen=True, eq=False)
class StereoDistance:
    """A distance from a rectified pair.

    Attributes
    ----------
    distance : float
        Depth along the left camera's optical axis (metres).
    method : str
        ``"handles"`` or ``"sift"``.
    disparities : (n,) float
        Disparities used (pixels).
    points : (n, 3) float
        Their 3D points in the left camera's frame.
    rejected : int
        Candidate matches off the epipolar line or with a disparity <= 0.
    """

    distance: float
    method: str
    disparities: np.ndarray
    points: np.ndarray
    rejected: int = 0


def triangulate(left_pixels, disparities, matrix, baseline: float) -> np.ndarray:
    """(n, 3) left-camera points of rectified matches: ``Z = f B / d``."""
    pixels = np.asarray(left_pixels, dtype=np.float64).reshape(-1, 2)
    disparities = np.asarray(disparities, dtype=np.float64).reshape(-1)
    depth = matrix[0, 0] * baseline / disparities
    x = (pixels[:, 0] - matrix[0, 2]) * depth / matrix[0, 0]
    y = (pixels[:, 1] - matrix[1, 2]) * depth / matrix[1, 1]
    return np.column_stack([x, y, depth])


def handle_stereo(left_handles, right_handles, matrix, baseline: float) -> StereoDistance:
    """Distance of the handle centres from their disparities.

    Parameters
    ----------
    left_handles, right_handles : (2, 2) float
        Handle centres (pixels, undistorted) in each picture, in any order:
        they are paired along the rows.
    matrix : (3, 3) float
    baseline : float

    Raises
    ------
    GeometryError
        If the handles do not pair up on the same rows with positive disparities.
    """
    left, right = np.asarray(left_handles, dtype=np.float64), np.asarray(right_handles, dtype=np.float64)
    straight = np.abs(left[:, 1] - right[:, 1]).sum()
    crossed = np.abs(left[:, 1] - right[::-1, 1]).sum()
    right = right if straight <= crossed else right[::-1]
    rows = np.abs(left[:, 1] - right[:, 1])
    disparities = left[:, 0] - right[:, 0]
    if np.any(disparities <= 0) or np.any(rows > 3 * EPIPOLAR_ROWS):
        raise GeometryError(
            f"the handles do not match along the rows of the rectified pair (row differences "
            f"{np.round(rows, 2).tolist()} px, disparities {np.round(disparities, 2).tolist()} px)"
        )
    points = triangulate(left, disparities, matrix, baseline)
    return StereoDistance(float(points[:, 2].mean()), "handles", disparities, points)


def feature_stereo(left_image, right_image, left_mask, right_mask, matrix, baseline: float) -> StereoDistance:
    """Median distance of SIFT matches on the object along the epipolar lines.

    Parameters
    ----------
    left_image, right_image : (h, w, 3) or (h, w) uint8
        Undistorted rectified pictures.
    left_mask, right_mask : (h, w) bool
        The object's pixels (features are looked for within 3 pixels of them).
    matrix : (3, 3) float
    baseline : float

    Raises
    ------
    GeometryError
        If no match survives the ratio test and the epipolar constraint.
    """
    import cv2

    def grey(image):
        return cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image

    def near(mask):
        return cv2.dilate(np.asarray(mask, dtype=np.uint8) * 255, np.ones((7, 7), np.uint8))

    sift = cv2.SIFT_create()
    kl, dl = sift.detectAndCompute(grey(left_image), near(left_mask))
    kr, dr = sift.detectAndCompute(grey(right_image), near(right_mask))
    if dl is None or dr is None or len(kl) < 1 or len(kr) < 2:
        raise GeometryError("stereo: too few SIFT features on the object in one of the pictures")
    matches = cv2.BFMatcher(cv2.NORM_L2).knnMatch(dl, dr, k=2)
    left_points, disparities, rejected = [], [], 0
    for pair in matches:
        if len(pair) < 2 or pair[0].distance >= RATIO * pair[1].distance:
            continue
        a, b = np.array(kl[pair[0].queryIdx].pt), np.array(kr[pair[0].trainIdx].pt)
        if abs(a[1] - b[1]) > EPIPOLAR_ROWS or a[0] - b[0] <= 0:
            rejected += 1
            continue
        left_points.append(a)
        disparities.append(a[0] - b[0])
    if not disparities:
        raise GeometryError(f"stereo: no SIFT match on the epipolar lines ({rejected} matches off them)")
    points = triangulate(np.array(left_points), np.array(disparities), matrix, baseline)
    return StereoDistance(float(np.median(points[:, 2])), "sift", np.array(disparities), points, rejected)
