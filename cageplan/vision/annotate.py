"""Annotated pictures: what the vision found, drawn over the (undistorted) picture.

- :func:`annotate_placement`: the four-pin placement: the object's outline
  (yellow), the detected pose's footprint at the table and at the top
  (cyan), the best placement's pins (red, numbered) and gripper frame (x red,
  y green), the next placements (orange) and the margin.
- :func:`annotate_scissors`: the hole ellipses (grey; the handle pair
  magenta), the handle pair's line, the Hough segments coloured by their
  vote (green left of ``p``, red right, grey on a handle), the orientation
  arrow (blue) and the vote counts and distance.

Pictures narrower than 500 pixels are drawn at twice their size so the text
stays legible; coordinates are scaled accordingly.
"""

from __future__ import annotations

import numpy as np

SHIFT = 4  #: sub-pixel bits of OpenCV's drawing calls

YELLOW, CYAN, RED, GREEN, ORANGE, MAGENTA, BLUE, GREY, WHITE = (
    (0, 220, 255),
    (255, 255, 0),
    (0, 0, 255),
    (0, 200, 0),
    (0, 140, 255),
    (255, 0, 255),
    (255, 80, 0),
    (160, 160, 160),
    (255, 255, 255),
)


class Canvas:
    """A BGR copy of a picture, upscaled when small, with drawing in source-pixel coordinates."""

    def __init__(self, image: np.ndarray):
        import cv2

        colour = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR) if image.ndim == 2 else image
        self.scale = 2 if colour.shape[1] < 500 else 1
        self.image = cv2.resize(colour, None, fx=self.scale, fy=self.scale, interpolation=cv2.INTER_LINEAR)
        self.lines = 0

    def _fixed(self, pixels) -> np.ndarray:
        # source pixel centre (u, v) sits at scale * u + (scale - 1) / 2 on the canvas
        points = np.asarray(pixels, dtype=np.float64).reshape(-1, 2) * self.scale + 0.5 * (self.scale - 1)
        return np.round(points * (1 << SHIFT)).astype(np.int32)

    def polyline(self, pixels, colour, closed: bool = True, thickness: int = 1) -> None:
        import cv2

        cv2.polylines(self.image, [self._fixed(pixels)], closed, colour, thickness, cv2.LINE_AA, SHIFT)

    def fill(self, pixels, colour) -> None:
        import cv2

        cv2.fillPoly(self.image, [self._fixed(pixels)], colour, cv2.LINE_AA, SHIFT)

    def arrow(self, start, end, colour, thickness: int = 2) -> None:
        import cv2

        a, b = self._fixed(start)[0], self._fixed(end)[0]
        cv2.arrowedLine(
            self.image, tuple(int(v) for v in a), tuple(int(v) for v in b), colour, thickness, cv2.LINE_AA, SHIFT, 0.15
        )

    def text(self, text: str, at=None, colour=WHITE) -> None:
        """A line of text at a source pixel, or the next line at the top left, on a dark box."""
        import cv2

        face, size = cv2.FONT_HERSHEY_SIMPLEX, 0.45
        if at is None:
            origin = (6, 16 + 17 * self.lines)
            self.lines += 1
        else:
            point = self._fixed(at)[0] >> SHIFT
            origin = (int(point[0]), int(point[1]))
        (width, height), base = cv2.getTextSize(text, face, size, 1)
        corner = (origin[0] - 2, origin[1] - height - 3)
        box = self.image[max(0, corner[1]) : origin[1] + base, max(0, corner[0]) : origin[0] + width + 2]
        box[:] = (0.35 * box).astype(np.uint8)  # darken, so any background stays readable
        cv2.putText(self.image, text, origin, face, size, colour, 1, cv2.LINE_AA)


def _outline(mask: np.ndarray) -> list:
    import cv2

    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
    return [c[:, 0, :].astype(np.float64) for c in contours if len(c) >= 3]


def _rings(geometry):
    for polygon in getattr(geometry, "geoms", [geometry]):
        yield np.asarray(polygon.exterior.coords)
        for interior in polygon.interiors:
            yield np.asarray(interior.coords)


def annotate_placement(image: np.ndarray, camera, placement, others: int = 4) -> np.ndarray:
    """The four-pin placement over the picture.

    Parameters
    ----------
    image : (h, w, 3) uint8
        The undistorted picture.
    camera : PinholeCamera
        Its ideal camera.
    placement : ImagePlacement
    others : int
        Next-best placements drawn too.

    Returns
    -------
    annotated : (H, W, 3) uint8
    """
    canvas = Canvas(image)
    estimate = placement.estimate
    best = estimate.best
    for ring in _outline(estimate.mask):
        canvas.polyline(ring, YELLOW)
    c, s = np.cos(np.radians(best.yaw_deg)), np.sin(np.radians(best.yaw_deg))
    rotation = np.array([[c, -s], [s, c]])
    for height in (0.0, best.pose.height):
        for ring in _rings(best.pose.footprint):
            world = ring[:, :2] @ rotation.T + [best.x, best.y]
            points = np.column_stack([world, np.full(len(world), estimate.table_z + height)])
            canvas.polyline(camera.project(points), CYAN)
    radius = placement.gripper.pin_radius
    circle = radius * np.column_stack([np.cos(np.linspace(0, 2 * np.pi, 33)), np.sin(np.linspace(0, 2 * np.pi, 33))])

    def pin_pixels(centre):
        world = np.column_stack([centre + circle, np.full(len(circle), estimate.table_z)])
        return camera.project(world)

    for placed in placement.placements[1 : 1 + others]:
        for pin in placed.pins:
            canvas.polyline(pin_pixels(pin), ORANGE)
    lines = [
        f"resting pose {best.pose.index} (p = {best.pose.probability:.2f}): x {1e3 * best.x:.2f} mm, "
        f"y {1e3 * best.y:.2f} mm, yaw {best.yaw_deg:.2f} deg",
        f"silhouette residual {100 * best.residual:.2f} %",
    ]
    if placement.placements:
        top = placement.placements[0]
        for number, pin in enumerate(top.pins, start=1):
            canvas.fill(pin_pixels(pin), RED)
            canvas.text(str(number), camera.project(np.array([[*pin + 1.6 * radius, estimate.table_z]]))[0], RED)
        yaw = np.radians(top.yaw_deg)
        axes = 0.5 * placement.gripper.opening_a * np.array([[np.cos(yaw), np.sin(yaw)], [-np.sin(yaw), np.cos(yaw)]])
        centre = np.append(top.centre, estimate.table_z)
        for axis, colour in zip(axes, (RED, GREEN)):
            end = np.append(top.centre + axis, estimate.table_z)
            canvas.arrow(camera.project(centre[None])[0], camera.project(end[None])[0], colour)
        lines.append(
            f"best of {len(placement.placements)} caging placements: margin {1e3 * top.placement.margin:.2f} mm, "
            f"gripper yaw {top.yaw_deg:.1f} deg"
        )
    else:
        lines.append(f"no caging placement among {placement.candidates}")
    for line in lines:
        canvas.text(line)
    return canvas.image


def annotate_scissors(image: np.ndarray, camera, view, distance=None) -> np.ndarray:
    """The scissors' holes, handle pair, votes and orientation over the picture.

    Parameters
    ----------
    image : (h, w, 3) uint8
        The undistorted picture.
    camera : PinholeCamera
        Its ideal camera.
    view : ScissorsView
    distance : StereoDistance, optional
    """
    canvas = Canvas(image)
    for index, hole in enumerate(view.holes_image):
        canvas.polyline(hole.ellipse.points(64), MAGENTA if index in view.pair else GREY, thickness=2)
    canvas.polyline(view.handles_image, MAGENTA, closed=False, thickness=1)
    for segment in view.segments:
        colour = GREEN if segment.vote > 0 else RED if segment.vote < 0 else GREY
        canvas.polyline(segment.pixels, colour, closed=False, thickness=2)
    middle = np.append(view.midpoint, view.plane_z)
    lines = [
        f"handle pair {list(view.pair)} of {len(view.holes)} holes; votes left {view.votes[0]}, right {view.votes[1]}"
    ]
    if view.direction is not None:
        length = 1.5 * float(np.linalg.norm(view.handles[1] - view.handles[0]))
        tip = np.append(view.midpoint + length * view.direction, view.plane_z)
        canvas.arrow(camera.project(middle[None])[0], camera.project(tip[None])[0], BLUE, 2)
        lines.append(f"orientation {view.orientation_deg:.1f} deg (blades)")
    else:
        lines.append("orientation undecided (tied vote)")
    for k, centre in enumerate(view.handles):
        lines.append(
            f"handle {k + 1}: ({1e3 * centre[0]:.1f}, {1e3 * centre[1]:.1f}) mm at z {1e3 * view.plane_z:.1f} mm"
        )
    if distance is not None:
        lines.append(f"distance {1e3 * distance.distance:.1f} mm ({distance.method})")
    for line in lines:
        canvas.text(line)
    return canvas.image
