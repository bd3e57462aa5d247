"""Object silhouettes and contours in pictures.

Two ways to find the object:

- :func:`silhouette_from_image` (the hole finder's): Otsu's threshold on the
  grey image of a plain top view, the object dark or bright against the
  table. :func:`holes_from_image` turns its through-holes into the same
  :class:`~cageplan.geometry.silhouette.Hole` records that the mesh path
  produces, so the ring cage and the handle-pair choice work on either.
- :func:`object_mask`: one object on a coloured or textured table, in any
  lighting. The table's colour statistics come from the image border (the
  object must not touch it); a pixel belongs to the object when its Lab
  colour is many table standard deviations from the table's median.
  Decorated, multi-colour parts stay object as long as each colour differs
  from the table.

:func:`mask_silhouette` turns any such mask into a shapely silhouette on a
table plane through a pixel -> plane mapping (an orthographic
:class:`~cageplan.vision.camera.TopViewCamera` or a pinhole back-projection).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import GeometryError
from ..geometry.silhouette import Hole, through_holes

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

QUESTION = "is it a top view of one object on a plain background?"


def load_image(path, colour: bool = False) -> np.ndarray:
    """Read an image file as 8-bit grey (or BGR with ``colour``); a clear error for missing or unreadable files."""
    import cv2

    path = Path(path)
    if not path.is_file():
        raise GeometryError(f"{path}: image file not found")
    image = cv2.imread(str(path), cv2.IMREAD_COLOR if colour else cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise GeometryError(f"{path}: not a readable image")
    return image


def otsu_mask(image: np.ndarray, object_is_dark: bool | None = None) -> np.ndarray:
    """(h, w) uint8 mask (255: object) of a plain top view by Otsu's threshold.

    ``object_is_dark`` gives the polarity; by default the minority class is the object.
    """
    import cv2

    grey = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
    _, mask = cv2.threshold(grey, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    if object_is_dark is None:
        object_is_dark = np.count_nonzero(mask) > mask.size / 2
    return 255 - mask if object_is_dark else mask


def mask_silhouette(mask: np.ndarray, to_plane, pixel_size: float, min_hole_area: float = 0.0):
    """The silhouette (shapely, plane metres) of the objects in a binary mask.

    Parameters
    ----------
    mask : (h, w) uint8 or bool
        Non-zero: object.
    to_plane : callable
        (n, 2) pixel-centre coordinates (column, row; the top-left pixel's
        centre at (0, 0)) -> (n, 2) plane coordinates in metres.
    pixel_size : float
        Metres per pixel on the plane (for the half-pixel edge correction and
        the hole floor).
    min_hole_area : float
        Holes whose outline encloses less than this (m^2) are left filled.

    Returns
    -------
    silhouette : shapely.Polygon or shapely.MultiPolygon

    Raises
    ------
    GeometryError
        If no object is found, or the mask has more than :data:`MAX_OBJECTS`
        objects or :data:`MAX_HOLES` holes with outlines of at least
        :data:`SPECK_PIXELS` (and of ``min_hole_area``).
    """
    import cv2
    import shapely

    mask = np.where(np.asarray(mask) != 0, 255, 0).astype(np.uint8)
    contours, hierarchy = cv2.findContours(mask, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
    if not contours:
        raise GeometryError("no object found in the image")
    # Count before any polygon work: cv2's areas are cheap, shapely's
    # differences on thousands of holes are not.
    parent = hierarchy[0][:, 3]
    enclosed = np.array([cv2.contourArea(c) if len(c) >= 3 else 0.0 for c in contours])
    # a hole shrinks by half a pixel below, so an outline under the floor cannot give a hole above it
    hole_floor = max(SPECK_PIXELS, min_hole_area / pixel_size**2)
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
    if objects.sum() > MAX_OBJECTS:
        raise GeometryError(
            f"image has {objects.sum()} candidate objects of at least {SPECK_PIXELS:g} pixels "
            f"(limit {MAX_OBJECTS}): {QUESTION}"
        )
    if holes.sum() > MAX_HOLES:
        raise GeometryError(
            f"image has {holes.sum()} candidate holes of at least {hole_floor:g} pixels (limit {MAX_HOLES}): {QUESTION}"
        )
    # Contours run through the centres of the object's boundary pixels: the
    # true edge is half a pixel further out (outer contours) or further into
    # the hole (hole contours).
    half = 0.5 * pixel_size
    polygons = []
    for index in np.flatnonzero(objects):
        outer = shapely.Polygon(to_plane(contours[index][:, 0, :])).buffer(half, join_style="mitre")
        inner = []
        child = hierarchy[0][index][2]
        while child != -1:
            if holes[child]:
                ring = to_plane(contours[child][:, 0, :])
                inner.append(shapely.Polygon(ring).buffer(-half, join_style="mitre"))
            child = hierarchy[0][child][0]
        if inner:  # one difference: one per hole costs holes x outline length
            outer = outer.difference(shapely.union_all(inner))
        polygons.append(outer)
    return shapely.make_valid(shapely.union_all(polygons))


def silhouette_from_image(image: np.ndarray, camera, object_is_dark: bool | None = None, min_hole_area: float = 0.0):
    """The object's top-view silhouette (shapely, metres) from a plain orthographic picture.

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
        From :func:`mask_silhouette`: no object, too many candidate objects or holes.
    """
    # TopViewCamera pixels are corner-based: a pixel centre is at +0.5
    return mask_silhouette(
        otsu_mask(image, object_is_dark),
        lambda pixels: camera.to_table(pixels + 0.5),
        1.0 / camera.pixels_per_metre,
        min_hole_area,
    )


def holes_from_image(image: np.ndarray, camera, min_area: float = 0.0) -> list[Hole]:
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


# --------------------------------------------------------------------------
# One object on a coloured or textured table
# --------------------------------------------------------------------------
#: Width of the image border (fraction of the shorter side) whose pixels
#: are taken as the table.
BORDER_FRACTION = 0.04

#: A pixel is object when its colour is more than this many table standard
#: deviations (Lab, per channel, combined) from the table's median colour.
#: The table's own pixels stay under about 3.5 (Gaussian texture and noise).
OBJECT_SIGMAS = 6.0

#: Components smaller than this fraction of the largest are specks (dust,
#: a highlight); larger ones are candidate objects.
CANDIDATE_FRACTION = 0.2

#: Parts of the object closer than this many pixels are one object.
JOIN_PIXELS = 3

#: Width (pixels) of the outline band whose edges are placed at half the
#: local contrast, and the lowest distance (table standard deviations) an
#: object pixel may have there: the table's own pixels stay below 3 but for
#: one in about 10^5 (a chi-square with 3 degrees of freedom).
EDGE_BAND = 2
EDGE_FLOOR = 3.0

#: Floor of the table's per-channel standard deviation (Lab units of an
#: 8-bit image), so that a noiseless synthetic table does not make every
#: rounding difference an object.
SIGMA_FLOOR = 1.0


@dataclass(frozen=True, eq=False)
class ObjectMask:
    """The one object found in a picture.

    Attributes
    ----------
    mask : (h, w) bool
        Object pixels (through-holes stay False).
    distance : (h, w) float
        Colour distance from the table in table standard deviations.
    threshold : float
        Distance above which a pixel is object.
    area : int
        Object pixels.
    others : tuple of int
        Areas of the components dropped as specks.
    """

    mask: np.ndarray
    distance: np.ndarray
    threshold: float
    area: int
    others: tuple = ()

    def contours(self):
        """OpenCV contours and hierarchy of the mask (outer outlines and holes, CCOMP)."""
        import cv2

        contours, hierarchy = cv2.findContours(self.mask.astype(np.uint8), cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
        return contours, hierarchy

    def outline(self) -> np.ndarray:
        """(n, 2) float pixel centres of the outer outline."""
        import cv2

        contours, _ = cv2.findContours(self.mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        return max(contours, key=len)[:, 0, :].astype(np.float64)


def table_distance(image: np.ndarray, border: float = BORDER_FRACTION) -> np.ndarray:
    """(h, w) float colour distance of every pixel from the table, in table standard deviations.

    The table is what the image border shows: its median Lab colour and the
    covariance of its colours (a textured table's colours spread along a
    line, e.g. light and dark wood of one hue; a grey part off that line is
    far from the table even where its lightness is the table's). The
    covariance is taken over the 95 % of border pixels nearest the median (an
    object reaching the border must not widen it) and floored at
    :data:`SIGMA_FLOOR` per channel. The distance is the Mahalanobis distance
    divided by sqrt(3), so a table pixel is about 1 on average.
    """
    import cv2

    if image.ndim == 2:
        image = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
    lab = cv2.cvtColor(image, cv2.COLOR_BGR2LAB).astype(np.float64)
    height, width = lab.shape[:2]
    band = max(2, int(round(border * min(height, width))))
    frame = np.concatenate(
        [
            lab[:band].reshape(-1, 3),
            lab[-band:].reshape(-1, 3),
            lab[band:-band, :band].reshape(-1, 3),
            lab[band:-band, -band:].reshape(-1, 3),
        ]
    )
    median = np.median(frame, axis=0)
    spread = np.maximum(1.4826 * np.median(np.abs(frame - median), axis=0), SIGMA_FLOOR)
    rough = (((frame - median) / spread) ** 2).sum(axis=1)
    core = frame[rough <= np.quantile(rough, 0.95)] - median
    covariance = core.T @ core / max(1, len(core) - 1) + np.eye(3) * SIGMA_FLOOR**2
    whitening = np.linalg.cholesky(np.linalg.inv(covariance))
    return np.sqrt((((lab - median) @ whitening) ** 2).sum(axis=2) / 3.0)


def _place_edges(region: np.ndarray, distance: np.ndarray) -> np.ndarray:
    """Put the outline in the middle of each blurred edge.

    A fixed threshold crosses a blurred edge early where the object's
    contrast is high (a dark handle grows by a pixel, its holes shrink by
    two) and late where it is low (grey steel on a grey bench shrinks by a
    pixel or more). Pixels within :data:`EDGE_BAND` of the table stay object
    where their distance exceeds the middle between the table (1) and the
    object's own level there: the distance at the nearest pixel farther
    inside (so that a stripe of a decoration is judged against its own
    colour, not its neighbour's), never below :data:`EDGE_FLOOR`.
    """
    import cv2

    inside = cv2.erode(region.astype(np.uint8), np.ones((3, 3), np.uint8), iterations=EDGE_BAND).astype(bool)
    if not inside.any():
        return region & (distance > EDGE_FLOOR)
    smooth = cv2.blur(distance.astype(np.float32), (3, 3))  # the level of one pixel, less its noise
    _, nearest = cv2.distanceTransformWithLabels(
        (~inside).astype(np.uint8), cv2.DIST_L2, 3, labelType=cv2.DIST_LABEL_PIXEL
    )
    level = np.zeros(int(nearest.max()) + 1, dtype=np.float32)
    level[nearest[inside]] = smooth[inside]
    middle = np.maximum(EDGE_FLOOR, 0.5 * (1.0 + level[nearest]))
    return inside | (region & (distance > middle))


def object_mask(image: np.ndarray, *, sigmas: float = OBJECT_SIGMAS, border: float = BORDER_FRACTION) -> ObjectMask:
    """The one object on the table in a colour (or grey) picture.

    Parameters
    ----------
    image : (h, w, 3) or (h, w) uint8
        BGR as OpenCV reads it.
    sigmas : float
        Object threshold in table standard deviations.
    border : float
        Width of the border band taken as the table (fraction of the shorter side).

    Returns
    -------
    found : ObjectMask

    Raises
    ------
    GeometryError
        ``no object found in the image`` (nothing differs from the table),
        ``image has N candidate objects ...`` (more than one component of at
        least :data:`CANDIDATE_FRACTION` of the largest), or ``the object
        touches the image border ...`` (the table statistics and the
        outline would be wrong).
    """
    import cv2

    distance = cv2.GaussianBlur(table_distance(image, border), (0, 0), 0.7)  # smooths sensor noise, keeps edges
    # Hysteresis: an object is a connected region of pixels above EDGE_FLOOR
    # that holds strong pixels (above ``sigmas``, after an opening that removes
    # isolated noise); a shaded face that is only a little off the table's
    # colour stays part of its object instead of splitting it. The dilation
    # joins parts of one object that a thin seam splits (blurred between two
    # paints, a colour can pass through the table's).
    strong = cv2.morphologyEx((distance > sigmas).astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    weak = (distance > EDGE_FLOOR).astype(np.uint8)
    joined = cv2.dilate(weak, np.ones((2 * JOIN_PIXELS + 1, 2 * JOIN_PIXELS + 1), np.uint8))
    count, labels = cv2.connectedComponents(joined, connectivity=8)
    support = np.bincount(labels[strong.astype(bool)], minlength=count)
    areas = np.bincount(labels[weak.astype(bool)], minlength=count)  # the object pixels, not the dilation
    areas[support < SPECK_PIXELS] = 0  # no strong pixels: texture or noise of the table
    areas[0] = 0
    if areas.max() < SPECK_PIXELS:
        raise GeometryError(
            f"no object found in the image (no pixel differs from the table colour by more than {sigmas:g} sigma)"
        )
    order = np.argsort(-areas, kind="stable")
    largest = float(areas[order[0]])
    candidates = [int(i) for i in order if areas[i] > 0 and areas[i] >= CANDIDATE_FRACTION * largest]
    if len(candidates) > 1:
        listing = ", ".join(str(int(areas[i])) for i in candidates)
        raise GeometryError(
            f"image has {len(candidates)} candidate objects (areas {listing} pixels; each at least "
            f"{CANDIDATE_FRACTION:.0%} of the largest): expected one object on the table"
        )
    # the outline comes from the distances themselves, placed at the middle of each edge
    region = weak.astype(bool) & (labels == candidates[0])
    mask = _place_edges(region, distance)
    rows, cols = np.nonzero(mask)
    height, width = mask.shape
    sides = [
        name
        for name, touching in (
            ("left", cols.min() == 0),
            ("top", rows.min() == 0),
            ("right", cols.max() == width - 1),
            ("bottom", rows.max() == height - 1),
        )
        if touching
    ]
    if sides:
        raise GeometryError(
            f"the object touches the image border ({', '.join(sides)}): its outline is cut; "
            "expected the whole object inside the picture"
        )
    # Holes of a few pixels inside the object are noise or a glint, not through-holes.
    holes = (~mask).astype(np.uint8)
    hole_count, hole_labels, hole_stats, _ = cv2.connectedComponentsWithStats(holes, connectivity=4)
    small = np.flatnonzero(hole_stats[:, cv2.CC_STAT_AREA] < SPECK_PIXELS)
    if len(small):
        mask |= np.isin(hole_labels, small)
    others = tuple(int(areas[i]) for i in order if areas[i] > 0 and i != candidates[0])
    log.debug("object mask: %d px, threshold %.2f sigma, %d specks dropped", mask.sum(), sigmas, len(others))
    return ObjectMask(mask=mask, distance=distance, threshold=float(sigmas), area=int(mask.sum()), others=others)
