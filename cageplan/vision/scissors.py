"""Scissors from a camera: the handle pair, the orientation and the handles' world positions.

The scissors paper's pipeline, on a pinhole camera carried by the palm:

1. The scissors' mask on the table (:func:`~cageplan.vision.contour.object_mask`),
   its through-holes with fitted ellipses in pixels, and the handle pair: among
   the holes a finger fits in, the two whose ellipses' axes differ least
   (:func:`~cageplan.geometry.silhouette.handle_pair`).
2. Orientation by the paper's method: straight segments (probabilistic
   Hough transform) on the outline away from the handles, i.e. on the
   blades; ``p`` is the vector between the handle centres and ``x_i`` the
   vector from their midpoint to segment ``i``'s midpoint (both in table
   coordinates). Each segment votes for the side ``sign(p x x_i)``; the
   majority side is where the blades are, and the orientation is the
   perpendicular of ``p`` towards it. The vote counts are reported; a tie
   leaves the orientation undecided.
3. The handle centres in world coordinates: their pixels back-projected
   through the palm camera (``p_w = p_palm + R_palm p_c``) onto the plane
   half the handle thickness above the table.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError
from ..geometry.ellipse import fit_ellipse
from ..geometry.silhouette import Hole, handle_pair, through_holes
from .camera import PinholeCamera
from .contour import ObjectMask, mask_silhouette, object_mask

log = logging.getLogger(__name__)

#: Default handle thickness (m): the band of the parametric scissors.
HANDLE_THICKNESS = 0.006

#: Hough segments closer to a handle centre than this many of its ellipse's
#: semi-major axes lie on the handle, not on the blades, and do not vote.
HANDLE_REACH = 1.6

#: Default finger radius (m): ``effectors/ring_finger.yaml``.
FINGER_RADIUS = 0.004

#: Radius (pixels) of the closing that mends broken handle rings.
CLOSING_PIXELS = 2

#: Smallest hole (pixels) considered a through-hole of the picture.
MIN_HOLE_PIXELS = 6.0


@dataclass(frozen=True, eq=False)
class Segment:
    """One Hough segment of the outline.

    Attributes
    ----------
    pixels : (2, 2) float
        End points (undistorted picture).
    midpoint : (2,) float
        Its midpoint on the handle plane (world x, y).
    vote : int
        +1: left of ``p`` (``p x x_i > 0``), -1: right; 0: on a handle (no vote).
    """

    pixels: np.ndarray
    midpoint: np.ndarray
    vote: int


@dataclass(frozen=True, eq=False)
class ScissorsView:
    """What one picture says about the scissors.

    Attributes
    ----------
    holes_image : list of Hole
        Through-holes in pixels (largest first).
    holes : list of Hole
        The same holes on the handle plane (world metres).
    pair : tuple of int
        Indices of the handle pair.
    handles : (2, 2) float
        World (x, y) of the handle centres (ellipse centres) on the handle plane.
    handles_image : (2, 2) float
        Their pixels.
    plane_z : float
        Height of the handle plane.
    segments : tuple of Segment
    votes : (2,) int
        Segments voting left and right of ``p``.
    direction : (2,) float or None
        Unit world vector from the handles towards the blades; ``None`` on a tie.
    mask : ObjectMask
    """

    holes_image: list
    holes: list
    pair: tuple
    handles: np.ndarray
    handles_image: np.ndarray
    plane_z: float
    segments: tuple
    votes: tuple
    direction: np.ndarray | None
    mask: ObjectMask

    @property
    def orientation_deg(self) -> float | None:
        """Direction of the blades from world +x, degrees in (-180, 180]; ``None`` when undecided."""
        if self.direction is None:
            return None
        return float(np.degrees(np.arctan2(self.direction[1], self.direction[0])))

    @property
    def midpoint(self) -> np.ndarray:
        """(2,) float world midpoint of the handle centres."""
        return self.handles.mean(axis=0)


def cross2(a, b) -> np.ndarray:
    """z of the 2D cross product, for (2,) or (n, 2) arrays."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def vote_orientation(handles, midpoints) -> tuple[tuple, np.ndarray | None, np.ndarray]:
    """The paper's majority vote.

    Parameters
    ----------
    handles : (2, 2) float
        Handle centres; ``p = handles[1] - handles[0]``.
    midpoints : (n, 2) float
        Segment midpoints.

    Returns
    -------
    votes : (left, right)
    direction : (2,) float or None
        Unit perpendicular of ``p`` on the winning side; ``None`` on a tie.
    signs : (n,) int
    """
    handles = np.asarray(handles, dtype=np.float64)
    p = handles[1] - handles[0]
    x = np.asarray(midpoints, dtype=np.float64).reshape(-1, 2) - handles.mean(axis=0)
    signs = np.sign(cross2(p, x)).astype(int)
    left, right = int(np.sum(signs > 0)), int(np.sum(signs < 0))
    if left == right:
        return (left, right), None, signs
    perpendicular = np.array([-p[1], p[0]]) / np.linalg.norm(p)  # p turned +90 degrees: the left side
    return (left, right), perpendicular if left > right else -perpendicular, signs


def _world_hole(hole: Hole, camera: PinholeCamera, plane_z: float) -> Hole:
    """A pixel-space hole carried onto the plane ``z = plane_z`` (ring back-projected, ellipse refitted)."""
    import shapely

    ring = camera.to_table(hole.ring, plane_z)
    polygon = shapely.Polygon(ring)
    sampled = camera.to_table(hole.ellipse.points(128), plane_z)
    circle = shapely.maximum_inscribed_circle(polygon)
    centre = np.asarray(circle.coords[0])
    return Hole(
        ring=ring,
        area=float(polygon.area),
        centroid=np.asarray(polygon.centroid.coords[0]),
        ellipse=fit_ellipse(sampled),
        inscribed_center=centre,
        inscribed_radius=float(np.linalg.norm(np.asarray(circle.coords[1]) - centre)),
    )


def image_holes(mask: np.ndarray) -> list:
    """Through-holes of a mask in pixel coordinates (pixel centres at integers), largest first."""
    silhouette = mask_silhouette(mask, lambda pixels: np.asarray(pixels, dtype=np.float64), 1.0, MIN_HOLE_PIXELS)
    return through_holes(silhouette, min_area=MIN_HOLE_PIXELS)


def _usable_holes(mask, camera: PinholeCamera, plane_z: float, finger_radius: float):
    """Holes in pixels, on the plane, and the indices of those a finger fits in.

    Like the ring cage, the pair is chosen among holes a finger can go in:
    close up, a pivot's screw hole can split into two small, very similar
    holes. The floor is half the finger's radius, since a thick handle seen
    from the side shows a narrower opening than it has (its inner wall hides
    part of it).
    """
    holes_px = image_holes(mask)
    holes = [_world_hole(h, camera, plane_z) for h in holes_px]
    return holes_px, holes, [i for i, h in enumerate(holes) if h.inscribed_radius >= 0.5 * finger_radius]


def locate_scissors(
    image: np.ndarray,
    camera: PinholeCamera,
    table_z: float = 0.0,
    thickness: float = HANDLE_THICKNESS,
    finger_radius: float = FINGER_RADIUS,
    found: ObjectMask | None = None,
) -> ScissorsView:
    """Handle pair, orientation and world handle positions of the scissors in a picture.

    Parameters
    ----------
    image : (h, w, 3) uint8
        BGR picture as taken (undistorted here).
    camera : PinholeCamera
    table_z : float
    thickness : float
        Handle thickness: the handle plane is ``table_z + thickness / 2``.
    finger_radius : float
        The finger that goes in: the handle pair is chosen among the holes
        whose inscribed circle is at least half as large.
    found : ObjectMask, optional
        The scissors' mask in the undistorted picture (found when omitted).

    Raises
    ------
    GeometryError
        No object, several objects, an object cut by the border, or fewer
        than two through-holes that take a finger.
    """
    import cv2

    camera.check_image(image)
    ideal = camera.without_distortion()
    undistorted = camera.undistort_image(image)
    found = found if found is not None else object_mask(undistorted)
    plane_z = table_z + 0.5 * thickness
    holes_px, holes, usable = _usable_holes(found.mask, ideal, plane_z, finger_radius)
    if len(usable) < 2:
        # A closing bridges a handle ring broken where a decoration's colour is
        # the table's; it leaves a convex hole wider than the kernel unchanged.
        # It is the second choice: it also closes gaps open by a narrow mouth
        # (between a closed pair's shanks) into holes as large as a handle's.
        size = 2 * CLOSING_PIXELS + 1
        kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (size, size))
        closed = cv2.morphologyEx(found.mask.astype(np.uint8), cv2.MORPH_CLOSE, kernel).astype(bool)
        holes_px, holes, usable = _usable_holes(closed, ideal, plane_z, finger_radius)
    if len(usable) < 2:
        listing = ", ".join(f"{1e3 * h.inscribed_radius:.1f}" for h in holes)
        raise GeometryError(
            f"{len(usable)} of the object's {len(holes)} through-holes have an inscribed radius of at least "
            f"{0.5e3 * finger_radius:g} mm, half the finger's (inscribed radii: {listing or 'none'} mm): "
            "a handle pair needs two"
        )
    pair = tuple(usable[i] for i in handle_pair([holes[i] for i in usable]))
    handles_image = np.array([holes_px[i].ellipse.center for i in pair])
    handles = ideal.to_table(handles_image, plane_z)

    # Hough segments on the outline, away from the handles
    mask8 = found.mask.astype(np.uint8)
    edges = mask8 - cv2.erode(mask8, np.ones((3, 3), np.uint8))
    length = float(np.ptp(np.argwhere(found.mask), axis=0).max())
    lines = cv2.HoughLinesP(
        edges * 255,
        rho=1,
        theta=np.pi / 180,
        threshold=max(8, int(0.05 * length)),
        minLineLength=max(6.0, 0.08 * length),
        maxLineGap=2,
    )
    lines = np.zeros((0, 4)) if lines is None else np.asarray(lines, dtype=np.float64).reshape(-1, 4)
    reach = [HANDLE_REACH * holes_px[i].ellipse.semi_major for i in pair]
    segments, voting = [], []
    for x1, y1, x2, y2 in lines:
        middle = np.array([0.5 * (x1 + x2), 0.5 * (y1 + y2)])
        on_handle = any(np.linalg.norm(middle - handles_image[k]) < reach[k] for k in range(2))
        world = ideal.to_table(middle[None], plane_z)[0]
        segments.append((np.array([[x1, y1], [x2, y2]]), world, on_handle))
        if not on_handle:
            voting.append(world)
    votes, direction, signs = vote_orientation(handles, np.array(voting).reshape(-1, 2))
    signs = iter(signs)
    records = tuple(Segment(px, world, 0 if on else int(next(signs))) for px, world, on in segments)
    log.info("scissors: %d holes, pair %s, votes %s, direction %s", len(holes), pair, votes, direction)
    return ScissorsView(
        holes_image=holes_px,
        holes=holes,
        pair=tuple(int(i) for i in pair),
        handles=handles,
        handles_image=handles_image,
        plane_z=float(plane_z),
        segments=records,
        votes=votes,
        direction=direction,
        mask=found,
    )
