"""Annotated pictures: what the vision found, drawn over the (undistorted) picture.

- :func:`annotate_placement`: the four-pin placement: the object's outline
  (yellow), the detected pose's footprint at the table and at the top
  (cyan), the best placement's pins (red, numbered) and gripper frame (x red,
  y green), the next placements (orange) and the margin.
- :func:`annotate_scissors`: the hole ellipses (grey; the handle pair
  magenta), the handle pair's line, the Hough segments coloured by their
  vote (green left of ``p``, red right, grey on a handle), the orientation
  arrow (blue) and the vote counts and distance.
- :func:`annotate_grasp`: a planned grasp (``cageplan plan`` with
  ``object_from_image``): the object's outline (yellow), the detected
  footprint (cyan) or the scissors' handle pair and orientation, the
  effectors where the insertion puts them (red, numbered) and where the
  squeeze stops (orange), and the palm's frame (x red, y green).

Pictures narrower than 500 pixels are drawn at twice their size so the text
stays legible; coordinates are scaled accordingly. A planned grasp is drawn
on a window around the object, enlarged to :data:`ZOOM_WIDTH` pixels across,
with its text in a band above the picture.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SHIFT = 4  #: sub-pixel bits of OpenCV's drawing calls

#: Width of a zoomed window's canvas (pixels), and the margin around what it shows (fraction of its size).
ZOOM_WIDTH = 640
ZOOM_MARGIN = 0.3
LINE_HEIGHT = 17  #: pixels per text line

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
    """A BGR copy of a picture (or of a window of it), upscaled when small, drawn on in source-pixel coordinates.

    Parameters
    ----------
    image : (h, w) or (h, w, 3) uint8
    window : (u0, v0, u1, v1) int, optional
        The part of the picture shown (default: all of it).
    scale : float, optional
        Canvas pixels per source pixel (default: 2 below 500 pixels across, else 1).
    """

    def __init__(self, image: np.ndarray, window=None, scale: float | None = None):
        import cv2

        colour = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR) if image.ndim == 2 else image
        u0, v0, u1, v1 = window or (0, 0, colour.shape[1], colour.shape[0])
        self.offset = np.array([u0, v0], dtype=np.float64)
        self.scale = scale or (2 if u1 - u0 < 500 else 1)
        crop = np.ascontiguousarray(colour[v0:v1, u0:u1])
        self.image = cv2.resize(crop, None, fx=self.scale, fy=self.scale, interpolation=cv2.INTER_LINEAR)
        self.lines = 0

    def _fixed(self, pixels) -> np.ndarray:
        # source pixel centre (u, v) sits at scale * (u - u0) + (scale - 1) / 2 on the canvas
        points = (np.asarray(pixels, dtype=np.float64).reshape(-1, 2) - self.offset) * self.scale
        return np.round((points + 0.5 * (self.scale - 1)) * (1 << SHIFT)).astype(np.int32)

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
            origin = (6, 16 + LINE_HEIGHT * self.lines)
            self.lines += 1
        else:
            point = self._fixed(at)[0] >> SHIFT
            origin = (int(point[0]), int(point[1]))
        (width, height), base = cv2.getTextSize(text, face, size, 1)
        corner = (origin[0] - 2, origin[1] - height - 3)
        box = self.image[max(0, corner[1]) : origin[1] + base, max(0, corner[0]) : origin[0] + width + 2]
        box[:] = (0.35 * box).astype(np.uint8)  # darken, so any background stays readable
        cv2.putText(self.image, text, origin, face, size, colour, 1, cv2.LINE_AA)

    def with_header(self, lines) -> np.ndarray:
        """The canvas below a dark band holding ``lines`` (so the text covers none of the drawing)."""
        import cv2

        face, size = cv2.FONT_HERSHEY_SIMPLEX, 0.45
        width = max([self.image.shape[1]] + [cv2.getTextSize(line, face, size, 1)[0][0] + 12 for line in lines])
        band = np.full((LINE_HEIGHT * len(lines) + 8, width, 3), 30, dtype=np.uint8)
        for k, line in enumerate(lines):
            cv2.putText(band, line, (6, 16 + LINE_HEIGHT * k), face, size, WHITE, 1, cv2.LINE_AA)
        body = np.zeros((self.image.shape[0], width, 3), dtype=np.uint8)
        body[:, : self.image.shape[1]] = self.image
        return np.vstack([band, body])


def zoom_window(pixels, image_size, aspect: float = 4.0 / 3.0, margin: float = ZOOM_MARGIN) -> tuple:
    """(u0, v0, u1, v1): a window of the given aspect around (n, 2) pixels, with a margin, inside the image."""
    width_px, height_px = image_size
    pixels = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
    low, high = pixels.min(axis=0), pixels.max(axis=0)
    centre, size = 0.5 * (low + high), (high - low) * (1.0 + 2.0 * margin)
    width = min(max(size[0], size[1] * aspect, 32.0), width_px, height_px * aspect)
    height = width / aspect
    u0 = float(np.clip(centre[0] - 0.5 * width, 0.0, width_px - width))
    v0 = float(np.clip(centre[1] - 0.5 * height, 0.0, height_px - height))
    return int(np.floor(u0)), int(np.floor(v0)), int(np.ceil(u0 + width)), int(np.ceil(v0 + height))


def _outline(mask: np.ndarray) -> list:
    import cv2

    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
    return [c[:, 0, :].astype(np.float64) for c in contours if len(c) >= 3]


def polygon_rings(geometry):
    """(n, 2) rings (exteriors and interiors) of a shapely Polygon or MultiPolygon."""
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
        for ring in polygon_rings(best.pose.footprint):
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
        lines.append(
            f"no caging placement among {placement.candidates} with a margin of at least "
            f"{1e3 * placement.required_margin:.2f} mm"
        )
    for line in lines:
        canvas.text(line)
    return canvas.image


def _draw_scissors(canvas: Canvas, camera, view) -> list:
    """Hole ellipses, the handle line, the voting segments and the orientation arrow; returns the text lines."""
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
    return lines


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
    lines = _draw_scissors(canvas, camera, view)
    for k, centre in enumerate(view.handles):
        lines.append(
            f"handle {k + 1}: ({1e3 * centre[0]:.1f}, {1e3 * centre[1]:.1f}) mm at z {1e3 * view.plane_z:.1f} mm"
        )
    if distance is not None:
        lines.append(f"distance {1e3 * distance.distance:.1f} mm ({distance.method})")
    for line in lines:
        canvas.text(line)
    return canvas.image


@dataclass(frozen=True, eq=False)
class GraspDrawing:
    """A planned grasp in world coordinates, to draw over its picture.

    Attributes
    ----------
    inserted, final : (k, 3) float
        Effector centres (pins or fingertips) at the end of the insertion and
        of the squeeze, on the plane where they are drawn.
    radius : float
        Effector radius (a circle of it is drawn on that plane).
    frame : (4, 4) float
        The palm's pose; its x and y axes are drawn from its origin's vertical
        projection onto ``frame_plane``.
    frame_plane : float
    frame_length : float
    footprints : tuple of ((n, 2) float, float)
        World rings and their heights (the detected footprint at the table
        and at the top).
    lines : tuple of str
        Text at the top left.
    """

    inserted: np.ndarray
    final: np.ndarray
    radius: float
    frame: np.ndarray
    frame_plane: float
    frame_length: float
    footprints: tuple = ()
    lines: tuple = ()


def annotate_grasp(image: np.ndarray, camera, mask: np.ndarray, drawing: GraspDrawing, scissors=None) -> np.ndarray:
    """A planned grasp over the picture it was planned from.

    Parameters
    ----------
    image : (h, w, 3) uint8
        The undistorted picture.
    camera : PinholeCamera
        Its ideal camera.
    mask : (h, w) bool
        The object's pixels (its outline is drawn).
    drawing : GraspDrawing
    scissors : ScissorsView, optional
        Drawn too (holes, handle pair, votes, orientation).

    Returns
    -------
    annotated : (H, W, 3) uint8
        A window around the object, enlarged to :data:`ZOOM_WIDTH` pixels across, below the text.
    """
    angles = np.linspace(0, 2 * np.pi, 33)
    circle = drawing.radius * np.column_stack([np.cos(angles), np.sin(angles), np.zeros(len(angles))])
    rows, cols = np.nonzero(mask)
    shown = [np.column_stack([cols, rows])]
    shown += [camera.project(centre + circle) for centre in np.vstack([drawing.inserted, drawing.final])]
    window = zoom_window(np.vstack(shown), camera.image_size)
    canvas = Canvas(image, window, ZOOM_WIDTH / (window[2] - window[0]))
    for ring in _outline(mask):
        canvas.polyline(ring, YELLOW)
    for ring, height in drawing.footprints:
        canvas.polyline(camera.project(np.column_stack([ring, np.full(len(ring), height)])), CYAN)
    if scissors is not None:
        _draw_scissors(canvas, camera, scissors)  # its text is the caller's (drawing.lines)
    for centre in drawing.final:
        canvas.polyline(camera.project(centre + circle), ORANGE, thickness=2)
    for number, centre in enumerate(drawing.inserted, start=1):
        canvas.fill(camera.project(centre + circle), RED)
        # the number just outside the effector, away from the palm's centre (off the object and the frame)
        away = np.append(centre[:2] - drawing.frame[:2, 3], 0.0)
        away = away / max(float(np.linalg.norm(away)), 1e-12)
        canvas.text(str(number), camera.project((centre + 2.5 * drawing.radius * away)[None])[0], WHITE)
    origin = np.append(drawing.frame[:2, 3], drawing.frame_plane)
    for axis, colour in ((0, RED), (1, GREEN)):
        direction = np.append(drawing.frame[:2, axis], 0.0)
        norm = np.linalg.norm(direction)
        if norm > 0:
            end = origin + drawing.frame_length * direction / norm
            canvas.arrow(camera.project(origin[None])[0], camera.project(end[None])[0], colour)
    return canvas.with_header(drawing.lines)
