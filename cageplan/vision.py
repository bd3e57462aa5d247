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

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import GeometryError
from .geometry.silhouette import Hole, through_holes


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
            [self.origin[0] + pixels[:, 0] / self.pixels_per_metre, self.origin[1] - pixels[:, 1] / self.pixels_per_metre]
        )

    def to_pixels(self, points) -> np.ndarray:
        points = np.asarray(points, dtype=np.float64)
        return np.column_stack(
            [(points[:, 0] - self.origin[0]) * self.pixels_per_metre, (self.origin[1] - points[:, 1]) * self.pixels_per_metre]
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


def silhouette_from_image(image: np.ndarray, camera: TopViewCamera, object_is_dark: bool | None = None):
    """The object's top-view silhouette (shapely, metres) from a picture.

    Parameters
    ----------
    image : (h, w) or (h, w, 3) uint8
    camera : TopViewCamera
    object_is_dark : bool, optional
        Polarity; by default the minority class after Otsu's threshold is the object.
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
    # Contours run through the centres of the object's boundary pixels: the
    # true edge is half a pixel further out (outer contours) or further into
    # the hole (hole contours).
    half = 0.5 / camera.pixels_per_metre
    polygons = []
    for index, contour in enumerate(contours):
        if hierarchy[0][index][3] != -1 or len(contour) < 3:
            continue  # holes are collected with their parent
        outer = shapely.Polygon(camera.to_table(contour[:, 0, :] + 0.5)).buffer(half, join_style="mitre")
        child = hierarchy[0][index][2]
        while child != -1:
            if len(contours[child]) >= 3:
                hole = shapely.Polygon(camera.to_table(contours[child][:, 0, :] + 0.5)).buffer(-half, join_style="mitre")
                outer = outer.difference(hole)
            child = hierarchy[0][child][0]
        polygons.append(outer)
    return shapely.make_valid(shapely.union_all(polygons))


def holes_from_image(image: np.ndarray, camera: TopViewCamera, min_area: float = 0.0) -> list[Hole]:
    """Through-holes (largest first) of the object in a top-view picture, in table metres."""
    return through_holes(silhouette_from_image(image, camera), min_area=min_area)
