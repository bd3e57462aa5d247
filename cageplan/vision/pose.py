"""A workpiece's resting pose, position and yaw on the table from one picture.

Model
-----
A rigid workpiece dropped on the table comes to rest on one of its stable
poses (trimesh's ``compute_stable_poses``: the convex hull's faces whose
centre of mass projects inside them, with the probability of landing on
each). Seen from above, several stable poses can look alike: the six side
faces of a nut, the 296 rolls of a piston lying on its side, or a piston
standing on its skirt and on its crown. Such poses are merged into one
:class:`RestingPose` (members listed, probabilities summed) when their
heights and the shapes of their top-view hulls agree (the same up to a turn
about the vertical); the most probable member stands for the class in 3D.

A pose on the table is ``T(x, y, table_z) Rz(yaw) resting.transform``:
``resting.transform`` puts the mesh on the plane z = 0 with its centre of
mass above the origin and the footprint's narrowest direction (its minimum
width, rotating calipers) along y.

Estimation (analysis by synthesis)
----------------------------------
1. The object's mask (:func:`~cageplan.vision.contour.object_mask`).
2. For each resting pose: an initial yaw and position from its exact
   footprint matched (IoU over a yaw scan) against the mask's outline
   back-projected onto the plane at half the pose's height.
3. Refinement of (x, y, yaw) by Nelder-Mead on the area of the symmetric
   difference between the observed mask and the mesh's silhouette rendered
   through the same camera (perspective and all): the triangles the camera
   sees (embree ray casting at the guess, and their neighbours) are filled
   at sub-pixel precision on a supersampled canvas and averaged to pixel
   coverage. Every yaw-scan peak (:data:`GUESSES`) is descended to a tenth
   of a pixel, the best :data:`REFINED` are restarted with the triangles
   seen from there and descended to a hundredth.
4. The resting pose with the smallest residual wins; the others are kept
   as alternatives with their residuals. Poses whose footprint matched the
   outline far worse in step 2 (:data:`IOU_MARGIN`) are not refined.
5. End for end: a footprint without rotational symmetry can still look
   almost the same turned by 180 degrees (a piston on its side: only its
   skirt's 0.5 mm taper differs, about a pixel). The turned pose is fitted
   too, and the shading decides (:mod:`~cageplan.vision.shading`: a
   Lambertian surface under an unknown light fitted to the grey levels of
   each pose). The turned pose wins when its outline fits within
   :data:`FLIP_SILHOUETTE` of the best one's and its shading leaves less
   than :data:`FLIP_SHADING` of the best one's unexplained variance. On the
   piston set of ``bench/vision.py`` the right end leaves 0.1 to 3.5 % of
   the variance, the wrong one 12 to 30 %.

Yaw is defined modulo the footprint's rotational symmetry
(:attr:`RestingPose.symmetry`: 6 for a nut lying flat, 0, continuous, for
a standing piston), about the centre of mass.
"""

from __future__ import annotations

import logging
import time
import warnings
from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError
from ..geometry.projection import convex_hull_2d, polygon_width
from ..geometry.silhouette import top_view
from ..geometry.transforms import pose_matrix, rpy_to_matrix
from .camera import PinholeCamera

log = logging.getLogger(__name__)

#: Two stable poses are the same from above when their heights and top-view
#: hull measures (area, perimeter, width, diameter) agree to this fraction
#: of the object's size.
SAME_POSE = 2e-3

#: A footprint is symmetric under a turn when the symmetric difference is
#: below this fraction of its area.
SYMMETRY_TOLERANCE = 5e-3

#: Resting poses kept (the most probable first) and their smallest summed probability.
MAX_POSES = 6
MIN_PROBABILITY = 0.005

#: A resting pose whose first descent leaves more than this many times the
#: best residual so far is not refined further.
GIVE_UP = 3.0

#: Yaw-scan peaks descended from (at least PEAK_SEPARATION degrees apart), and
#: how many of them are refined further. Four: a near-square footprint (a
#: piston on its side, 80 x 70 mm) has four near-equal peaks.
GUESSES = 4
REFINED = 2
CLOSE = 2.0  #: ... and any other within this factor of the best first descent
PEAK_SEPARATION = 15.0

#: Simplex sizes (pixels) of the restarts of a refined descent, tried while one improves the residual by
#: more than RESTART_GAIN of it.
RESTART_STEPS = (0.5, 1.5, 1.5)
RESTART_GAIN = 0.01

#: Resting poses whose footprint matches the outline (IoU of the yaw scan)
#: this much worse than the best one's are not refined: a nut lying flat
#: never looks like one on its side.
IOU_MARGIN = 0.12

#: Radius (pixels) of the closing of both masks before their outlines are compared (:func:`outline_deviation`):
#: it shuts cracks where the shading matches the table (measured: 2 to 3 pixels wide across a piston at 320
#: pixels), which no pin fits in.
OUTLINE_CLOSING = 3

#: End for end: the turned pose may fit the outline this many times worse than the best and still win on
#: shading (the piston's two ends differ by 5 to 60 % in silhouette residual, either way) ...
FLIP_SILHOUETTE = 1.5
#: ... if its shading leaves less than this fraction of the best one's unexplained variance (measured: the
#: right end leaves 4 to 100 times less than the wrong one).
FLIP_SHADING = 0.5


@dataclass(frozen=True, eq=False)
class RestingPose:
    """One way the workpiece can lie on the table, as the camera tells it.

    Attributes
    ----------
    index : int
        Rank by probability (0: most probable).
    transform : (4, 4) float
        Mesh frame -> resting frame (on z = 0, centre of mass above the origin).
    probability : float
        Summed over the members.
    members : tuple of int
        Indices into trimesh's ``compute_stable_poses`` that look alike from
        above; the first stands for the class.
    height : float
    footprint : shapely.Polygon or shapely.MultiPolygon
        Exact top view in the resting frame.
    symmetry : int
        Order of the footprint's rotational symmetry (1: none; 0: continuous).
    hull : (k, 2) float
        Counter-clockwise convex hull of the footprint.
    width : float
        Minimum width of the hull (rotating calipers).
    """

    index: int
    transform: np.ndarray
    probability: float
    members: tuple
    height: float
    footprint: object
    symmetry: int
    hull: np.ndarray
    width: float

    @property
    def yaw_period(self) -> float:
        """Degrees after which the footprint repeats (0: any yaw)."""
        return 0.0 if self.symmetry == 0 else 360.0 / self.symmetry

    def world_transform(self, x: float, y: float, yaw_deg: float, table_z: float = 0.0) -> np.ndarray:
        """(4, 4) float mesh frame -> world for this resting pose at (x, y, yaw) on the table."""
        return pose_matrix([x, y, table_z], rpy_to_matrix([0.0, 0.0, yaw_deg])) @ self.transform


def symmetry_order(polygon, tolerance: float = SYMMETRY_TOLERANCE, max_order: int = 12) -> int:
    """Order of a footprint's rotational symmetry about its area centroid (1: none; 0: continuous)."""
    import shapely.affinity

    centre = polygon.centroid

    def matches(angle: float) -> bool:
        turned = shapely.affinity.rotate(polygon, angle, origin=centre)
        return polygon.symmetric_difference(turned).area <= tolerance * polygon.area

    if all(matches(angle) for angle in (17.0, 41.0, 97.0)):  # no finite order below 12 has these
        return 0
    for order in range(max_order, 1, -1):
        if matches(360.0 / order):
            return order
    return 1


def _centre_of_mass(mesh) -> np.ndarray:
    # a mesh that is not watertight has no volume: its hull's centroid is the next best thing
    return np.asarray(mesh.center_mass if mesh.is_watertight else mesh.convex_hull.centroid, dtype=np.float64)


def resting_poses(mesh, max_poses: int = MAX_POSES, min_probability: float = MIN_PROBABILITY) -> tuple:
    """The workpiece's stable poses, merged where they look alike from above, most probable first.

    Parameters
    ----------
    mesh : trimesh.Trimesh
    max_poses : int
    min_probability : float
        Classes less likely than this (summed) are dropped.

    Returns
    -------
    poses : tuple of RestingPose
    """
    import trimesh
    from scipy.spatial import ConvexHull

    with warnings.catch_warnings():  # trimesh's sqrt of a tiny negative for degenerate hull faces
        warnings.simplefilter("ignore", RuntimeWarning)
        transforms, probabilities = trimesh.poses.compute_stable_poses(mesh)
    hull = np.asarray(mesh.convex_hull.vertices)
    size = float(np.linalg.norm(mesh.extents))
    com = _centre_of_mass(mesh)
    signatures = []
    for transform in transforms:
        points = hull @ transform[:3, :3].T
        outline = points[ConvexHull(points[:, :2]).vertices, :2]  # counter-clockwise in 2D
        closed = np.vstack([outline, outline[:1]])
        area = 0.5 * abs(np.sum(closed[:-1, 0] * closed[1:, 1] - closed[1:, 0] * closed[:-1, 1]))
        perimeter = float(np.linalg.norm(np.diff(closed, axis=0), axis=1).sum())
        diameter = float(np.max(np.linalg.norm(outline[:, None] - outline[None], axis=2)))
        width, _ = polygon_width(outline)
        height = float(points[:, 2].max() - points[:, 2].min())
        signatures.append(np.array([height, np.sqrt(area), perimeter / np.pi, width, diameter]))
    classes: list[list[int]] = []
    for index in np.argsort(-probabilities, kind="stable"):
        for members in classes:
            if np.all(np.abs(signatures[index] - signatures[members[0]]) <= SAME_POSE * size):
                members.append(int(index))
                break
        else:
            classes.append([int(index)])
    totals = [float(probabilities[m].sum()) for m in classes]
    order = [i for i in np.argsort(-np.asarray(totals), kind="stable") if totals[i] >= min_probability][:max_poses]
    poses = []
    for rank, k in enumerate(order):
        members = classes[k]
        transform = np.asarray(transforms[members[0]], dtype=np.float64)
        vertices = mesh.vertices @ transform[:3, :3].T + transform[:3, 3]
        centre = transform[:3, :3] @ com + transform[:3, 3]
        shift = pose_matrix([-centre[0], -centre[1], -vertices[:, 2].min()])
        # Yaw 0 is canonical: the footprint's narrowest direction along y. Two
        # resting poses that look alike then share a yaw convention (a nut on
        # a flat and on a bevelled corner differ by 0.4 mm in length, and a
        # mix-up between them still gives the right position and yaw).
        _, across = polygon_width(convex_hull_2d(vertices[:, :2] - centre[:2]))
        turn = pose_matrix(rotation=rpy_to_matrix([0.0, 0.0, 90.0 - across]))
        transform = turn @ shift @ transform
        vertices = mesh.vertices @ transform[:3, :3].T + transform[:3, 3]
        footprint = top_view(vertices, mesh.faces)
        outline = convex_hull_2d(vertices[:, :2])
        poses.append(
            RestingPose(
                index=rank,
                transform=transform,
                probability=totals[k],
                members=tuple(members),
                height=float(vertices[:, 2].max()),
                footprint=footprint,
                symmetry=symmetry_order(footprint),
                hull=outline,
                width=polygon_width(outline)[0],
            )
        )
    log.info(
        "resting poses: %s",
        ", ".join(f"[{p.index}] p={p.probability:.3f} h={p.height:.4g} n={p.symmetry}" for p in poses),
    )
    return tuple(poses)


# --------------------------------------------------------------------------
# Fitting
# --------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class PoseFit:
    """The best (x, y, yaw) of one resting pose.

    Attributes
    ----------
    pose : RestingPose
    x, y, yaw_deg : float
    residual : float
        Symmetric difference between the observed and the rendered
        silhouettes, as a fraction of the observed area.
    evaluations : int
        Silhouettes rendered.
    """

    pose: RestingPose
    x: float
    y: float
    yaw_deg: float
    residual: float
    evaluations: int


@dataclass(frozen=True, eq=False)
class EndForEnd:
    """The best fit and the same resting pose turned by 180 degrees, told apart by their shading.

    Attributes
    ----------
    turned : PoseFit
        The other end's fit (the one not chosen).
    flipped : bool
        The turned pose fitted the shading better and replaced the silhouette's best.
    silhouette : (2,) float
        Silhouette residuals of the silhouette's best and of the turned pose.
    shading : (2,) float or None
        Their shading's unexplained variance (:class:`~cageplan.vision.shading.ShadingFit`), or ``None``
        where too few interior pixels were left to fit.
    """

    turned: PoseFit
    flipped: bool
    silhouette: tuple
    shading: tuple | None


@dataclass(frozen=True, eq=False)
class PoseEstimate:
    """What one picture says about the workpiece.

    Attributes
    ----------
    best : PoseFit
    fits : tuple of PoseFit
        Every resting pose refined, best first.
    table_z : float
    mask : (h, w) bool
        The object's pixels.
    seconds : float
    end_for_end : EndForEnd or None
        The turned pose and the shading that chose between the two (a
        footprint without rotational symmetry), else ``None``.
    """

    best: PoseFit
    fits: tuple
    table_z: float
    mask: np.ndarray
    seconds: float
    end_for_end: EndForEnd | None = None

    @property
    def transform(self) -> np.ndarray:
        """(4, 4) float mesh frame -> world of the detected pose."""
        return self.best.pose.world_transform(self.best.x, self.best.y, self.best.yaw_deg, self.table_z)

    @property
    def ambiguous(self) -> tuple:
        """Other resting poses whose residual is within 25 % of the best one's (indices)."""
        limit = 1.25 * self.best.residual + 1e-3
        return tuple(f.pose.index for f in self.fits[1:] if f.residual <= limit)


class SilhouetteRenderer:
    """The mesh's silhouette in one resting pose as an ideal pinhole camera sees it, at any (x, y, yaw).

    Parameters
    ----------
    mesh : trimesh.Trimesh
    pose : RestingPose
    camera : PinholeCamera
        Without distortion (undistort the image first).
    table_z : float
    """

    def __init__(self, mesh, pose: RestingPose, camera: PinholeCamera, table_z: float):
        self.mesh = mesh
        self.pose = pose
        self.camera = camera
        self.table_z = table_z
        # plain arrays: trimesh's tracked arrays cost a hash check per operation
        self.vertices = np.array(mesh.vertices, dtype=np.float64) @ pose.transform[:3, :3].T + pose.transform[:3, 3]
        self.faces = np.array(mesh.faces, dtype=np.int64)
        normals = np.array(mesh.face_normals, dtype=np.float64) @ pose.transform[:3, :3].T
        # Coplanar faces are drawn as one polygon (its boundary loops, filled
        # even-odd): a nut's top is one call instead of hundreds of triangles.
        self.pieces = _planar_pieces(mesh)
        self.piece_of_face = np.empty(len(self.faces), dtype=np.int64)
        for index, (faces, _, _) in enumerate(self.pieces):
            self.piece_of_face[faces] = index
        first = np.array([faces[0] for faces, _, _ in self.pieces])
        self.piece_normals = normals[first]  # one normal per planar piece
        self.piece_corner = self.faces[first, 0]  # a vertex of it
        self.visible = np.arange(len(self.pieces))

    def world(self, x: float, y: float, yaw_deg: float) -> np.ndarray:
        return self.vertices @ _turn(yaw_deg).T + np.array([x, y, self.table_z])

    def find_visible(self, x: float, y: float, yaw_deg: float, pixels) -> None:
        """Keep only the pieces whose triangles rays through ``pixels`` (n, 2) hit first, and their neighbours.

        The silhouette is the union of the visible triangles; neighbours
        cover the rim, where a small move exposes a sliver of the next one.
        """
        transform = self.pose.world_transform(x, y, yaw_deg, self.table_z)
        inverse = np.linalg.inv(transform)
        directions = self.camera.rays(pixels) @ inverse[:3, :3].T
        origin = inverse[:3, :3] @ self.camera.centre + inverse[:3, 3]
        hit = self.mesh.ray.intersects_first(np.tile(origin, (len(directions), 1)), directions)
        faces = np.unique(hit[hit >= 0])
        if len(faces) == 0:
            return
        adjacency = np.asarray(self.mesh.face_adjacency)
        near = np.isin(adjacency, faces).any(axis=1)
        faces = np.union1d(faces, adjacency[near].ravel())
        self.visible = np.unique(self.piece_of_face[faces])

    def coverage(self, x: float, y: float, yaw_deg: float, window, scale: int) -> np.ndarray:
        """(h, w) float fraction of each pixel of ``window`` (u0, v0, u1, v1) that the silhouette covers."""
        import cv2

        u0, v0, u1, v1 = window
        turn = _turn(yaw_deg)
        world = self.vertices @ turn.T + np.array([x, y, self.table_z])
        # the union of the front faces is the silhouette of a closed mesh
        visible = self.visible
        toward = np.einsum(
            "ij,ij->i", self.piece_normals[visible] @ turn.T, self.camera.centre - world[self.piece_corner[visible]]
        )
        pixels = self.camera.project(world)
        # pixel (u, v) covers [u - 0.5, u + 0.5]: the canvas starts at the window's corner
        shift = 4
        fixed = np.round(((pixels - [u0 - 0.5, v0 - 0.5]) * scale - 0.5) * (1 << shift)).astype(np.int32)
        canvas = np.zeros(((v1 - v0) * scale, (u1 - u0) * scale), dtype=np.uint8)
        for index in visible[toward > 0]:
            faces, loops, convex = self.pieces[index]
            if loops is None:
                for triangle in fixed[self.faces[faces]]:
                    cv2.fillConvexPoly(canvas, triangle, 1, cv2.LINE_8, shift)
            elif convex:  # a convex planar piece projects to a convex polygon
                cv2.fillConvexPoly(canvas, fixed[loops[0]], 1, cv2.LINE_8, shift)
            else:
                cv2.fillPoly(canvas, [fixed[loop] for loop in loops], 1, cv2.LINE_8, shift)
        if scale == 1:
            return canvas.astype(np.float64)
        return cv2.resize(canvas.astype(np.float32), (u1 - u0, v1 - v0), interpolation=cv2.INTER_AREA).astype(
            np.float64
        )


def _turn(yaw_deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(yaw_deg)), np.sin(np.radians(yaw_deg))
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _boundary_loops(edges: np.ndarray):
    """Closed vertex loops of a planar facet's boundary edges, or None when they do not chain simply."""
    neighbours: dict[int, list[int]] = {}
    for a, b in edges:
        neighbours.setdefault(int(a), []).append(int(b))
        neighbours.setdefault(int(b), []).append(int(a))
    if any(len(v) != 2 for v in neighbours.values()):
        return None
    loops, seen = [], set()
    for start in neighbours:
        if start in seen:
            continue
        loop, previous, current = [start], None, start
        seen.add(start)
        while True:
            a, b = neighbours[current]
            following = b if a == previous else a
            if following == start:
                break
            if following in seen:
                return None
            loop.append(following)
            seen.add(following)
            previous, current = current, following
        loops.append(np.array(loop))
    return loops


def _is_convex(points: np.ndarray, normal: np.ndarray) -> bool:
    """A planar loop (n, 3) turns the same way at every vertex about ``normal``."""
    edges = np.roll(points, -1, axis=0) - points
    turns = np.cross(edges, np.roll(edges, -1, axis=0)) @ normal
    return bool(np.all(turns > 0) or np.all(turns < 0))


def _planar_pieces(mesh) -> list:
    """(face indices, boundary loops or None, convex) for every planar facet and every other triangle."""
    pieces = []
    covered = np.zeros(len(mesh.faces), dtype=bool)
    vertices = np.asarray(mesh.vertices)
    normals = np.asarray(mesh.face_normals)
    for faces, edges in zip(mesh.facets, mesh.facets_boundary):
        loops = _boundary_loops(edges)
        convex = loops is not None and len(loops) == 1 and _is_convex(vertices[loops[0]], normals[faces[0]])
        pieces.append((np.asarray(faces), loops, convex))
        covered[faces] = True
    for face in np.flatnonzero(~covered):
        pieces.append((np.array([face]), [np.asarray(mesh.faces[face])], True))
    return pieces


def _window(mask: np.ndarray, pad: int) -> tuple:
    rows, cols = np.nonzero(mask)
    height, width = mask.shape
    return (
        max(0, int(cols.min()) - pad),
        max(0, int(rows.min()) - pad),
        min(width, int(cols.max()) + pad + 1),
        min(height, int(rows.max()) + pad + 1),
    )


def _initial_guesses(pose: RestingPose, outline_plane, count: int = 2, step: float = 2.0) -> list:
    """(x, y, yaw, IoU) guesses: the footprint turned over a yaw scan, centroids aligned, best IoU first."""
    import shapely
    import shapely.affinity

    observed = shapely.make_valid(shapely.Polygon(outline_plane))
    target = np.asarray(observed.centroid.coords[0])
    # the outline has no holes: compare it with the footprint's filled outline
    filled = shapely.union_all(
        [shapely.Polygon(part.exterior) for part in getattr(pose.footprint, "geoms", [pose.footprint])]
    )
    footprint = filled.simplify(0.002 * np.sqrt(filled.area))
    own = np.asarray(footprint.centroid.coords[0])
    period = pose.yaw_period
    yaws = [0.0] if period == 0.0 else list(np.arange(0.0, period, step))
    scores = []
    for yaw in yaws:
        c, s = np.cos(np.radians(yaw)), np.sin(np.radians(yaw))
        offset = target - np.array([c * own[0] - s * own[1], s * own[0] + c * own[1]])
        turned = shapely.affinity.affine_transform(footprint, [c, -s, s, c, offset[0], offset[1]])
        union = turned.union(observed).area
        scores.append((turned.intersection(observed).area / union if union > 0 else 0.0, yaw, offset))
    # local maxima of the circular scan, best first
    values = np.array([score[0] for score in scores])
    peaks = [
        i
        for i in range(len(values))
        if len(values) == 1 or (values[i] >= values[i - 1] and values[i] >= values[(i + 1) % len(values)])
    ]
    peaks.sort(key=lambda i: -values[i])
    # distinct peaks only (a long part's two ends give two peaks 180 degrees apart; a flat top gives a
    # plateau of near-equal neighbours): at least PEAK_SEPARATION degrees apart, around the period
    chosen = []
    for i in peaks:
        gaps = [abs((yaws[i] - yaws[j] + 0.5 * period) % period - 0.5 * period) for j in chosen] if period else []
        if all(gap >= PEAK_SEPARATION for gap in gaps):
            chosen.append(i)
    peaks = chosen
    return [
        (float(scores[i][2][0]), float(scores[i][2][1]), float(scores[i][1]), float(values[i])) for i in peaks[:count]
    ]


def _outline_on_plane(mask: np.ndarray, camera: PinholeCamera, plane_z: float) -> np.ndarray:
    """(n, 2) the mask's outer outline back-projected onto the plane ``z = plane_z``."""
    import cv2

    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    outline = max(contours, key=cv2.contourArea)[:, 0, :].astype(np.float64)
    return camera.to_table(outline, plane_z)


def _guess_count(pose: RestingPose) -> int:
    # a footprint of order 3 or more repeats within 120 degrees: two peaks cover it
    return GUESSES if pose.symmetry in (1, 2) else 2


def fit_resting_pose(
    mesh,
    pose: RestingPose,
    camera: PinholeCamera,
    mask: np.ndarray,
    table_z: float = 0.0,
    *,
    guesses=None,
    scale: int | None = None,
    max_evaluations: int = 160,
    give_up_above: float = np.inf,
) -> PoseFit:
    """The (x, y, yaw) of one resting pose that best explains a mask.

    Parameters
    ----------
    mesh : trimesh.Trimesh
    pose : RestingPose
    camera : PinholeCamera
        Ideal (undistorted) camera of the mask.
    mask : (h, w) bool
    table_z : float
    guesses : list of (x, y, yaw, IoU), optional
        Starting points (default: the :data:`GUESSES` best peaks of the footprint's yaw scan, two for a
        footprint of order 3 or more).
    scale : int, optional
        Supersampling of the rendered silhouette (default: 4 for objects
        under 80 pixels across, 2 under 200, else 1). OpenCV's fill covers
        every pixel an edge touches, about half a canvas pixel beyond the
        edge: 0.12 image pixels at 4.
    max_evaluations : int
        Nelder-Mead budget per descent.
    give_up_above : float
        A guess whose first descent leaves a residual (fraction of the
        observed area) above this is not refined further.
    """
    import cv2
    from scipy.optimize import minimize

    mask = np.asarray(mask, dtype=bool)
    if guesses is None:
        guesses = _initial_guesses(
            pose, _outline_on_plane(mask, camera, table_z + 0.5 * pose.height), _guess_count(pose)
        )
    rows, cols = np.nonzero(mask)
    across = float(max(np.ptp(rows), np.ptp(cols)))
    centre = np.array([guesses[0][0], guesses[0][1], table_z + 0.5 * pose.height])
    pixel = camera.metres_per_pixel(centre)
    window = _window(mask, pad=max(4, int(0.15 * across)))
    observed = mask[window[1] : window[3], window[0] : window[2]].astype(np.float64)
    scale = scale or (4 if across < 80 else 2 if across < 200 else 1)
    radius = max(float(np.sqrt(pose.footprint.area / np.pi)), pixel)
    renderer = SilhouetteRenderer(mesh, pose, camera, table_z)
    grown = cv2.dilate(mask.astype(np.uint8), np.ones((5, 5), np.uint8))
    grown_rows, grown_cols = np.nonzero(grown)
    pixels = np.column_stack([grown_cols, grown_rows]).astype(np.float64)
    evaluations = 0

    def cost(z) -> float:
        nonlocal evaluations
        evaluations += 1
        x, y = z[0] * pixel, z[1] * pixel
        yaw = np.degrees(z[2] * pixel / radius)
        return float(np.abs(renderer.coverage(x, y, yaw, window, scale) - observed).sum())

    def descend(start, step: float, tolerance: float):
        """Nelder-Mead from ``start`` (pixel units) with an initial simplex of ``step`` pixels."""
        options = {"xatol": tolerance, "fatol": 0.05, "maxfev": max_evaluations}
        if pose.symmetry == 0:  # yaw means nothing: keep it fixed
            simplex = start[:2] + step * np.array([[0, 0], [1, 0], [0, 1]])
            result = minimize(
                lambda z, yaw=start[2]: cost([z[0], z[1], yaw]),
                start[:2],
                method="Nelder-Mead",
                options={"initial_simplex": simplex, **options},
            )
            return float(result.fun), np.append(result.x, start[2])
        simplex = start + step * np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
        result = minimize(cost, start, method="Nelder-Mead", options={"initial_simplex": simplex, **options})
        return float(result.fun), result.x

    # every guess to within a tenth of a pixel, then the two best to a hundredth
    first = []
    for x0, y0, yaw0, _ in guesses:
        renderer.find_visible(x0, y0, yaw0, pixels)
        first.append(descend(np.array([x0 / pixel, y0 / pixel, np.radians(yaw0) * radius / pixel]), 1.5, 0.1))
    first.sort(key=lambda pair: pair[0])
    best = None
    # the best REFINED, and any other whose first descent came close (the right yaw of a near-square
    # footprint can stop a little higher than a wrong one before its restart)
    refined = [pair for k, pair in enumerate(first) if k < REFINED or pair[0] <= CLOSE * first[0][0]]
    for value, z in refined:
        if value > give_up_above * observed.sum():  # far worse than another resting pose: not this one
            continue
        # A restart from where it stopped, with the triangles seen from there: the guess can be a few
        # pixels off, where the camera sees other walls, and the cost is a fine staircase (sub-pixels
        # flip one at a time) on which a simplex can shrink on a step short of the bottom.
        renderer.find_visible(z[0] * pixel, z[1] * pixel, np.degrees(z[2] * pixel / radius), pixels)
        value = cost(z)
        # Restarted with a fresh simplex until it stops improving: a collapsed simplex can sit on a
        # staircase step a degree or two short of the bottom of a smooth valley (a nut at 2 degrees).
        for step in RESTART_STEPS:
            again = descend(z, step, 0.01)
            if again[0] >= value - RESTART_GAIN * value:
                if again[0] < value:
                    value, z = again
                break
            value, z = again
        if best is None or value < best[0]:
            best = (value, z)
    best = best or first[0]
    value, z = best
    yaw = float(np.degrees(z[2] * pixel / radius))
    if pose.yaw_period:
        yaw = float((yaw + 0.5 * pose.yaw_period) % pose.yaw_period - 0.5 * pose.yaw_period)
    return PoseFit(pose, float(z[0] * pixel), float(z[1] * pixel), yaw, value / max(1.0, observed.sum()), evaluations)


def estimate_pose(
    mesh, image: np.ndarray, camera: PinholeCamera, table_z: float = 0.0, poses=None, mask=None
) -> PoseEstimate:
    """The workpiece's resting pose, position and yaw from one picture.

    Parameters
    ----------
    mesh : trimesh.Trimesh
    image : (h, w, 3) uint8
        BGR picture (distorted as taken; it is undistorted here).
    camera : PinholeCamera
    table_z : float
        Height of the table top in the world.
    poses : tuple of RestingPose, optional
        From :func:`resting_poses` (computed when omitted).
    mask : (h, w) bool, optional
        The object's pixels in the undistorted picture (found when omitted).

    Raises
    ------
    GeometryError
        From :func:`~cageplan.vision.contour.object_mask`: no object,
        several candidate objects, an object cut by the border; or a size
        mismatch with the camera.
    """
    from .contour import object_mask

    began = time.perf_counter()
    camera.check_image(image)
    ideal = camera.without_distortion()
    if mask is None:
        mask = object_mask(camera.undistort_image(image)).mask
    poses = poses if poses is not None else resting_poses(mesh)
    if not poses:
        raise GeometryError("the mesh has no stable resting pose")
    guesses = [
        _initial_guesses(pose, _outline_on_plane(mask, ideal, table_z + 0.5 * pose.height), _guess_count(pose))
        for pose in poses
    ]
    best_iou = max(g[0][3] for g in guesses)
    fits = []
    for k in sorted(range(len(poses)), key=lambda k: -guesses[k][0][3]):  # the best-matching footprint first
        if guesses[k][0][3] < best_iou - IOU_MARGIN:
            continue
        limit = GIVE_UP * min((f.residual for f in fits), default=np.inf)
        fits.append(fit_resting_pose(mesh, poses[k], ideal, mask, table_z, guesses=guesses[k], give_up_above=limit))
    fits.sort(key=lambda f: f.residual)
    end_for_end = None
    if fits[0].pose.symmetry == 1:
        fits[0], end_for_end = settle_end_for_end(mesh, fits[0], ideal, camera.undistort_image(image), mask, table_z)
    estimate = PoseEstimate(fits[0], tuple(fits), float(table_z), mask, time.perf_counter() - began, end_for_end)
    log.info(
        "pose: resting pose %d at (%.5f, %.5f), yaw %.2f deg, residual %.4f (%.2f s)",
        fits[0].pose.index,
        fits[0].x,
        fits[0].y,
        fits[0].yaw_deg,
        fits[0].residual,
        estimate.seconds,
    )
    return estimate


def settle_end_for_end(mesh, fit: PoseFit, camera: PinholeCamera, image: np.ndarray, mask: np.ndarray, table_z: float):
    """The fit or the same resting pose turned end for end, whichever the shading explains (step 5).

    Parameters
    ----------
    mesh : trimesh.Trimesh
    fit : PoseFit
        The silhouette's best fit (a footprint without rotational symmetry).
    camera : PinholeCamera
        Ideal camera of ``image``.
    image : (h, w, 3) uint8
        The undistorted picture.
    mask : (h, w) bool
    table_z : float

    Returns
    -------
    chosen : PoseFit
    record : EndForEnd
    """
    from .shading import shading_fit

    pose = fit.pose
    # turned about the footprint's centroid, so that the outline stays where it was seen
    c, s = np.cos(np.radians(fit.yaw_deg)), np.sin(np.radians(fit.yaw_deg))
    centroid = np.array([[c, -s], [s, c]]) @ np.asarray(pose.footprint.centroid.coords[0])
    guess = (fit.x + 2.0 * centroid[0], fit.y + 2.0 * centroid[1], fit.yaw_deg + 180.0, 0.0)
    turned = fit_resting_pose(mesh, pose, camera, mask, table_z, guesses=[guess])
    silhouette = (fit.residual, turned.residual)
    shades = [
        shading_fit(mesh, pose.world_transform(f.x, f.y, f.yaw_deg, table_z), camera, image, mask)
        for f in (fit, turned)
    ]
    if None in shades:
        return fit, EndForEnd(turned, False, silhouette, None)
    shading = (shades[0].unexplained, shades[1].unexplained)
    flipped = turned.residual <= FLIP_SILHOUETTE * fit.residual and shading[1] < FLIP_SHADING * shading[0]
    log.info(
        "end for end: silhouette %.4f / %.4f, shading %.4f / %.4f: %s",
        *silhouette,
        *shading,
        "turned" if flipped else "kept",
    )
    if flipped:
        return turned, EndForEnd(fit, True, silhouette, shading)
    return fit, EndForEnd(turned, False, silhouette, shading)


def outline_deviation(mesh, fit: PoseFit, camera: PinholeCamera, mask: np.ndarray, table_z: float = 0.0) -> float:
    """Largest distance (pixels) between the observed outer outline and the fitted pose's, either way.

    The observed and the rendered silhouettes are both pixel masks, so a
    perfect fit still differs by up to a pixel or two. A pose error shows as
    the shift, a wrong mask as its size, either way: a shadow or a speck
    joined to the object reaches beyond the fit, and a part of the object the
    mask misses can pull the fit into the gap (measured on the piston set of
    ``bench/vision.py``: a fit 7 mm off whose pins, placed outside it, land
    inside the object). Pins placed from the fitted pose are only as good as
    this. Only the outer outlines count: holes are filled and cracks are
    closed (a disc of radius :data:`OUTLINE_CLOSING`) in both masks, since no
    pin stands in a bore or in a band where the shading matches the table.

    Parameters
    ----------
    mesh : trimesh.Trimesh
    fit : PoseFit
    camera : PinholeCamera
        Ideal camera of the mask.
    mask : (h, w) bool
    table_z : float
    """
    import cv2

    mask = np.asarray(mask, dtype=bool)
    rows, cols = np.nonzero(mask)
    across = float(max(np.ptp(rows), np.ptp(cols)))
    window = _window(mask, pad=max(4, int(0.15 * across)))
    renderer = SilhouetteRenderer(mesh, fit.pose, camera, table_z)
    grown = cv2.dilate(mask.astype(np.uint8), np.ones((5, 5), np.uint8))
    grown_rows, grown_cols = np.nonzero(grown)
    renderer.find_visible(fit.x, fit.y, fit.yaw_deg, np.column_stack([grown_cols, grown_rows]).astype(np.float64))
    scale = 4 if across < 80 else 2 if across < 200 else 1
    model = renderer.coverage(fit.x, fit.y, fit.yaw_deg, window, scale) >= 0.5
    observed = mask[window[1] : window[3], window[0] : window[2]]
    kernel = np.ones((3, 3), np.uint8)
    size = 2 * OUTLINE_CLOSING + 1
    closing = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (size, size))
    edges = []
    for silhouette in (observed, model):
        # padded, so that the closing does not glue the silhouette to the window's border
        closed = cv2.morphologyEx(np.pad(silhouette.astype(np.uint8), size), cv2.MORPH_CLOSE, closing)
        closed = closed[size:-size, size:-size]
        filled = np.zeros(silhouette.shape, dtype=np.uint8)
        contours, _ = cv2.findContours(closed, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        cv2.drawContours(filled, contours, -1, 1, cv2.FILLED)
        edges.append(filled.astype(bool) & ~cv2.erode(filled, kernel).astype(bool))
    if not edges[0].any() or not edges[1].any():
        return float(np.hypot(*observed.shape))
    worst = 0.0
    for a, b in ((edges[0], edges[1]), (edges[1], edges[0])):
        distance = cv2.distanceTransform((~b).astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
        worst = max(worst, float(distance[a].max()))
    return worst


def yaw_error(estimated_deg: float, true_deg: float, pose: RestingPose) -> float:
    """Smallest |difference| of two yaws of one resting pose, modulo its symmetry (degrees)."""
    if pose.symmetry == 0:
        return 0.0
    period = pose.yaw_period
    return float(abs((estimated_deg - true_deg + 0.5 * period) % period - 0.5 * period))


__all__ = [
    "EndForEnd",
    "PoseEstimate",
    "PoseFit",
    "RestingPose",
    "SilhouetteRenderer",
    "estimate_pose",
    "fit_resting_pose",
    "outline_deviation",
    "resting_poses",
    "settle_end_for_end",
    "symmetry_order",
    "yaw_error",
]
