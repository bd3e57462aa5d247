"""Image input: a top-view picture of an object on the table -> its contour and through-holes.

A top-view image (the object dark or bright against the table, any 8-bit
grey or colour image) is thresholded (Otsu), its outer contours and their
holes are traced with OpenCV (two-level contour hierarchy), and each hole
becomes the same :class:`~cageplan.geometry.silhouette.Hole` that the mesh
path produces, in metres, given the camera's scale and the table point at
the image's pixel origin. The ring cage builder and the handle-pair choice
work on either.

``render_top_view`` draws a mesh's exact silhouette as such an image, so the
two representations can be checked against each other.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import GeometryError
from .geometry.silhouette import Hole, through_holes

log = logging.getLogger(__name__)

#: Outlines that enclose fewer pixels than this (measured through the
#: boundary pixels' centres: a one-pixel hole encloses 2) are specks of
#: sensor noise or dust, too small for any finger; a noisy picture has
#: thousands of them.
SPECK_PIXELS = 4.0

#: More candidate objects or holes than these (outlines of at least
#: SPECK_PIXELS) and the picture is not a top view of one object on a plain
#: background (noise, texture, a busy scene). It is refused before the
#: polygon work, whose cost grows with objects times holes times outline
#: length (a 400 x 300 noise image took over ten minutes).
MAX_OBJECTS = 100
MAX_HOLES = 200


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
        points = np.asarray(points, dtype=np.float64)
        return np.column_stack(
            [
                (points[:, 0] - self.origin[0]) * self.pixels_per_metre,
                (self.origin[1] - points[:, 1]) * self.pixels_per_metre,
            ]
        )


def render_top_view(mesh, pixels_per_metre: float, margin: float = 0.01) -> tuple[np.ndarray, TopViewCamera]:
    """Draw a mesh's exact top-view silhouette: object white (255) on a black table.

    Returns
    -------
    image : (h, w) uint8
    camera : TopViewCamera
    """
    import cv2

    from .geometry.silhouette import top_view

    silhouette = top_view(mesh.vertices, mesh.faces)
    low, high = np.asarray(mesh.bounds)[:, :2]
    camera = TopViewCamera(float(pixels_per_metre), np.array([low[0] - margin, high[1] + margin]))
    width = int(np.ceil((high[0] - low[0] + 2 * margin) * pixels_per_metre))
    height = int(np.ceil((high[1] - low[1] + 2 * margin) * pixels_per_metre))
    image = np.zeros((height, width), dtype=np.uint8)
    shift = 4  # sub-pixel vertex precision for fillPoly
    for polygon in getattr(silhouette, "geoms", [silhouette]):
        rings = [np.asarray(polygon.exterior.coords)] + [np.asarray(r.coords) for r in polygon.interiors]
        # pixel centres sit at integer coordinates: shift by half a pixel
        pixel_rings = [np.round((camera.to_pixels(r) - 0.5) * (1 << shift)).astype(np.int32) for r in rings]
        cv2.fillPoly(image, [pixel_rings[0]], 255, lineType=cv2.LINE_8, shift=shift)
        for hole in pixel_rings[1:]:
            cv2.fillPoly(image, [hole], 0, lineType=cv2.LINE_8, shift=shift)
    return image, camera


def load_image(path) -> np.ndarray:
    """Read an image file as 8-bit grey; a clear error for missing or unreadable files."""
    import cv2

    path = Path(path)
    if not path.is_file():
        raise GeometryError(f"{path}: image file not found")
    image = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise GeometryError(f"{path}: not a readable image")
    return image


def silhouette_from_image(
    image: np.ndarray, camera: TopViewCamera, object_is_dark: bool | None = None, min_hole_area: float = 0.0
):
    """The object's top-view silhouette (shapely, metres) from a picture.

    Parameters
    ----------
    image : (h, w) or (h, w, 3) uint8
    camera : TopViewCamera
    object_is_dark : bool, optional
        Polarity; by default the minority class after Otsu's threshold is the object.
    min_hole_area : float
        Holes whose outline encloses less than this (m^2) are left filled:
        they could not become holes of at least this area.

    Returns
    -------
    silhouette : shapely.Polygon or shapely.MultiPolygon

    Raises
    ------
    GeometryError
        If no object is found, or the picture has more than
        :data:`MAX_OBJECTS` objects or :data:`MAX_HOLES` holes with outlines
        of at least :data:`SPECK_PIXELS` (and of ``min_hole_area``).
        Objects and holes smaller than :data:`SPECK_PIXELS` are ignored.
    """
    import cv2
    import shapely

    grey = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
    _, mask = cv2.threshold(grey, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    if object_is_dark is None:
        object_is_dark = np.count_nonzero(mask) > mask.size / 2
    if object_is_dark:
        mask = 255 - mask
    contours, hierarchy = cv2.findContours(mask, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
    if not contours:
        raise GeometryError("no object found in the image")
    # Count before any polygon work: cv2's areas are cheap, shapely's
    # differences on thousands of holes are not.
    parent = hierarchy[0][:, 3]
    enclosed = np.array([cv2.contourArea(c) if len(c) >= 3 else 0.0 for c in contours])
    # a hole shrinks by half a pixel below, so an outline under the floor cannot give a hole above it
    hole_floor = max(SPECK_PIXELS, min_hole_area * camera.pixels_per_metre**2)
    objects = (parent == -1) & (enclosed >= SPECK_PIXELS)
    holes = (parent != -1) & (enclosed >= hole_floor)
    holes[holes] = objects[parent[holes]]
    log.debug(
        "image: %d outlines, %d objects and %d holes above the floors (%g, %g px)",
        len(contours),
        objects.sum(),
        holes.sum(),
        SPECK_PIXELS,
        hole_floor,
    )
    if not objects.any():
        raise GeometryError("no object found in the image")
    question = "is it a top view of one object on a plain background?"
    if objects.sum() > MAX_OBJECTS:
        raise GeometryError(
            f"image has {objects.sum()} candidate objects of at least {SPECK_PIXELS:g} pixels "
            f"(limit {MAX_OBJECTS}): {question}"
        )
    if holes.sum() > MAX_HOLES:
        raise GeometryError(
            f"image has {holes.sum()} candidate holes of at least {hole_floor:g} pixels (limit {MAX_HOLES}): {question}"
        )
    # Contours run through the centres of the object's boundary pixels: the
    # true edge is half a pixel further out (outer contours) or further into
    # the hole (hole contours).
    half = 0.5 / camera.pixels_per_metre
    polygons = []
    for index in np.flatnonzero(objects):
        outer = shapely.Polygon(camera.to_table(contours[index][:, 0, :] + 0.5)).buffer(half, join_style="mitre")
        inner = []
        child = hierarchy[0][index][2]
        while child != -1:
            if holes[child]:
                ring = camera.to_table(contours[child][:, 0, :] + 0.5)
                inner.append(shapely.Polygon(ring).buffer(-half, join_style="mitre"))
            child = hierarchy[0][child][0]
        if inner:  # one difference: one per hole costs holes x outline length
            outer = outer.difference(shapely.union_all(inner))
        polygons.append(outer)
    return shapely.make_valid(shapely.union_all(polygons))


def holes_from_image(image: np.ndarray, camera: TopViewCamera, min_area: float = 0.0) -> list[Hole]:
    """Through-holes (largest first) of the object in a top-view picture, in table metres.

    Parameters
    ----------
    image : (h, w) or (h, w, 3) uint8
    camera : TopViewCamera
    min_area : float
        Smallest hole area reported (m^2).

    Raises
    ------
    GeometryError
        From :func:`silhouette_from_image`: no object, or too many
        candidate objects or holes (a noise image, a busy scene).
    """
    return through_holes(silhouette_from_image(image, camera, min_hole_area=min_area), min_area=min_area)
