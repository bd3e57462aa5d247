"""Image sets with ground truth for the vision tests and ``bench/vision.py``, generated from fixed seeds.

Nothing here is a committed picture: every set is rendered on demand by
:func:`cageplan.vision.render.render` from the meshes in ``objects/``.

- :func:`workpiece_set`: a hex nut or a piston dropped on a table (a
  resting pose drawn by its probability, its representative rendered), at a
  random position and yaw, under a camera looking straight down.
- :func:`scissors_set`: the parametric open and closed scissors and the
  YCB scan lying on a table under a palm camera 0.2 to 1.0 m above it, with
  plain or decorated (striped, multi-colour, speckled) handles, optionally a
  tilted camera and a rectified right picture.

Every sample varies the table (colour, texture), the light direction, the
blur and the noise.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
OBJECTS = REPO / "objects"

#: Table looks drawn from: (linear RGB albedo, texture, contrast, period in metres)
TABLES = (
    ((0.30, 0.45, 0.25), "wood", 0.08, 0.012),  # green felt-like with a grain
    ((0.62, 0.48, 0.30), "wood", 0.10, 0.008),  # light wood
    ((0.25, 0.30, 0.45), "speckle", 0.10, 0.006),  # blue mat
    ((0.45, 0.45, 0.42), "speckle", 0.06, 0.004),  # grey bench
    ((0.55, 0.60, 0.45), "plain", 0.0, 0.01),
)

#: Plain handle colours (linear RGB)
HANDLE_COLOURS = ((0.05, 0.08, 0.35), (0.55, 0.05, 0.05), (0.04, 0.04, 0.04), (0.85, 0.45, 0.05), (0.60, 0.10, 0.50))


def _table(rng, z: float = 0.0):
    from cageplan.vision.render import Table, TableTexture

    colour, texture, contrast, scale = TABLES[int(rng.integers(len(TABLES)))]
    jitter = rng.uniform(0.9, 1.1, 3)
    return Table(
        colour=np.clip(np.array(colour) * jitter, 0, 1),
        texture=TableTexture(texture),
        contrast=contrast,
        scale=scale,
        z=z,
        seed=int(rng.integers(1 << 16)),
    )


def _degradation(rng) -> dict:
    return {"blur": float(rng.uniform(0.4, 1.0)), "noise": float(rng.uniform(1.0, 4.0))}


def colour_difference(a, b) -> float:
    """CIE76 Delta E between two linear RGB albedos (as OpenCV's 8-bit Lab sees them, in Lab units)."""
    import cv2

    pixels = (np.clip(np.array([[a, b]], dtype=np.float64), 0, 1) * 255).astype(np.uint8)
    lab = cv2.cvtColor(pixels[:, :, ::-1].copy(), cv2.COLOR_BGR2LAB).astype(np.float64)[0]
    return float(np.linalg.norm((lab[0] - lab[1]) * [100 / 255, 1, 1]))


#: The scene's precondition (the paper's "plain background"): the metal and
#: plain handle colours differ from the table's by at least this Delta E.
#: Decorations are random and may match the table.
MIN_CONTRAST = 20.0


# --------------------------------------------------------------------------
# Workpieces
# --------------------------------------------------------------------------
#: name -> (camera height, focal length at 640 px wide, half extent of the positions (x, y))
WORKPIECE_VIEWS = {"hex_nut": (0.15, 1000.0, (0.025, 0.017)), "piston": (0.45, 1000.0, (0.05, 0.035))}


@functools.lru_cache(maxsize=None)
def workpiece(name: str):
    """(mesh, resting poses) of ``objects/<name>.stl``, cached."""
    import trimesh

    from cageplan.vision.pose import resting_poses

    mesh = trimesh.load(OBJECTS / f"{name}.stl", force="mesh")
    return mesh, resting_poses(mesh)


@dataclass(frozen=True, eq=False)
class WorkpieceSample:
    """One picture of a workpiece and the truth.

    Attributes
    ----------
    image : (h, w, 3) uint8
    camera : PinholeCamera
    name : str
    pose_index : int
        Index of the :class:`RestingPose` rendered.
    x, y, yaw_deg : float
    transform : (4, 4) float
    render_s : float
    """

    image: np.ndarray
    camera: object
    name: str
    pose_index: int
    x: float
    y: float
    yaw_deg: float
    transform: np.ndarray
    render_s: float


def workpiece_camera(name: str, width: int = 640):
    from cageplan.vision.camera import PinholeCamera

    height, focal, _ = WORKPIECE_VIEWS[name]
    return PinholeCamera.looking_down(focal * width / 640, (width, width * 3 // 4), [0.0, 0.0, height])


def workpiece_set(name: str, count: int, seed: int, width: int = 640, samples: int = 2):
    """Yield ``count`` :class:`WorkpieceSample` of ``name`` (``hex_nut`` or ``piston``) from ``seed``.

    The metal differs from the table by at least :data:`MIN_CONTRAST` (the precondition of colour segmentation).
    """
    from cageplan.vision.render import UniformPaint, random_light, render

    mesh, poses = workpiece(name)
    camera = workpiece_camera(name, width)
    _, _, (span_x, span_y) = WORKPIECE_VIEWS[name]
    weights = np.array([p.probability for p in poses])
    rng = np.random.default_rng(seed)
    for _ in range(count):
        index = int(rng.choice(len(poses), p=weights / weights.sum()))
        x, y, yaw = rng.uniform(-span_x, span_x), rng.uniform(-span_y, span_y), rng.uniform(-180.0, 180.0)
        transform = poses[index].world_transform(x, y, yaw)
        table = _table(rng)
        while True:  # the precondition of the sets: the metal differs from the table (MIN_CONTRAST)
            metal = np.clip(np.array([0.62, 0.62, 0.65]) * rng.uniform(0.8, 1.2), 0, 1)
            if colour_difference(metal, table.colour) >= MIN_CONTRAST:
                break
        rendering = render(
            mesh,
            transform,
            camera,
            table=table,
            paint=UniformPaint(metal),
            light=random_light(rng),
            samples=samples,
            rng=rng,
            **_degradation(rng),
        )
        yield WorkpieceSample(rendering.image, camera, name, index, x, y, yaw, transform, rendering.seconds)


# --------------------------------------------------------------------------
# Scissors
# --------------------------------------------------------------------------
SCISSORS = ("scissors_open", "scissors_closed", "ycb")


@dataclass(frozen=True, eq=False)
class ScissorsModel:
    """A scissors mesh lying on z = 0 and its truth in its own frame.

    Attributes
    ----------
    mesh : trimesh.Trimesh
    holes : list of Hole
        Exact top-view through-holes.
    pair : tuple of int
        The handle pair (the paper's choice on the exact holes).
    centres : (2, 2) float
        Handle ellipse centres.
    radii : (2,) float
        Painted handle regions (around the holes and their bands).
    blades : (2,) float
        Unit direction, perpendicular to the handle line, towards the blades.
    thickness : float
        Handle thickness (the z extent of the mesh around the handles).
    """

    mesh: object
    holes: list
    pair: tuple
    centres: np.ndarray
    radii: np.ndarray
    blades: np.ndarray
    thickness: float


@functools.lru_cache(maxsize=None)
def scissors_model(name: str) -> ScissorsModel:
    import trimesh

    from cageplan.geometry.silhouette import handle_pair, through_holes, top_view

    path = OBJECTS / "ycb_scissors" / "scissors.stl" if name == "ycb" else OBJECTS / f"{name}.stl"
    mesh = trimesh.load(path, force="mesh")
    mesh.apply_translation([0.0, 0.0, -mesh.bounds[0, 2]])  # lying on the table
    holes = through_holes(top_view(mesh.vertices, mesh.faces), min_area=1e-6)
    pair = handle_pair(holes)
    centres = np.array([holes[i].ellipse.center for i in pair])
    radii = np.array([1.9 * holes[i].ellipse.semi_major for i in pair])
    p = centres[1] - centres[0]
    perpendicular = np.array([-p[1], p[0]]) / np.linalg.norm(p)
    far = mesh.vertices[np.argmax(np.linalg.norm(mesh.vertices[:, :2] - centres.mean(axis=0), axis=1)), :2]
    blades = perpendicular if (far - centres.mean(axis=0)) @ perpendicular > 0 else -perpendicular
    near = (np.linalg.norm(mesh.vertices[:, None, :2] - centres[None], axis=2) < radii[None]).any(axis=1)
    thickness = float(np.ptp(mesh.vertices[near, 2]))
    return ScissorsModel(mesh, holes, tuple(pair), centres, radii, blades, thickness)


@dataclass(frozen=True, eq=False)
class ScissorsSample:
    """One picture (or rectified pair) of scissors and the truth.

    Attributes
    ----------
    image : (h, w, 3) uint8
    right : (h, w, 3) uint8 or None
    camera : PinholeCamera
        The left (palm) camera.
    baseline : float or None
    name : str
    decorated : bool
    transform : (4, 4) float
    handles : (2, 2) float
        True handle centres (world x, y).
    handle_holes : tuple of shapely.Polygon
        The true handle holes in the world (for the finger test).
    blades : (2,) float
        True direction towards the blades (world).
    thickness : float
    distance : float
        Depth of the handle midpoint at mid-thickness along the camera's optical axis.
    render_s : float
    """

    image: np.ndarray
    right: np.ndarray | None
    camera: object
    baseline: float | None
    name: str
    decorated: bool
    transform: np.ndarray
    handles: np.ndarray
    handle_holes: tuple
    blades: np.ndarray
    thickness: float
    distance: float
    render_s: float


def _handle_paint(model: ScissorsModel, rng, decorated: bool, seed: int, table_colour):
    from cageplan.vision.render import HandlePaint

    while True:
        blade = np.clip(np.array([0.70, 0.70, 0.73]) * rng.uniform(0.85, 1.15), 0, 1)
        if colour_difference(blade, table_colour) >= MIN_CONTRAST:
            break
    if decorated:
        colours = rng.uniform(0.03, 0.95, (int(rng.integers(2, 5)), 3))
        return HandlePaint(
            blade,
            colours,
            model.centres,
            model.radii,
            stripe=float(rng.uniform(0.003, 0.008)),
            angle_deg=float(rng.uniform(0, 180)),
            speckle=float(rng.uniform(0.1, 0.4)),
            seed=seed,
        )
    while True:
        colour = np.array(HANDLE_COLOURS[int(rng.integers(len(HANDLE_COLOURS)))])
        if colour_difference(colour, table_colour) >= MIN_CONTRAST:
            return HandlePaint(blade, colour[None], model.centres, model.radii)


def scissors_set(
    count: int,
    seed: int,
    *,
    decorated: bool = False,
    tilt_deg: float = 0.0,
    stereo: bool = False,
    heights=(0.2, 1.0),
    width: int = 640,
    focal: float = 450.0,
    baseline: float = 0.06,
    samples: int = 2,
    names=SCISSORS,
):
    """Yield ``count`` :class:`ScissorsSample` from ``seed``.

    The camera is ``heights`` above the table, looking down, tilted by up
    to ``tilt_deg`` about a random horizontal axis; the scissors lie at a
    random yaw wholly inside the picture.
    """
    import shapely

    from cageplan.geometry.transforms import pose_matrix, rpy_to_matrix
    from cageplan.vision.camera import PinholeCamera
    from cageplan.vision.render import random_light, render

    rng = np.random.default_rng(seed)
    size = (width, width * 3 // 4)
    made = 0
    while made < count:
        name = names[int(rng.integers(len(names)))]
        model = scissors_model(name)
        height = float(rng.uniform(*heights))
        tilt = rng.uniform(-tilt_deg, tilt_deg, 2) if tilt_deg else np.zeros(2)
        palm = pose_matrix([0.0, 0.0, height], rpy_to_matrix([180.0 + tilt[0], tilt[1], 0.0]))
        camera = PinholeCamera.on_palm(
            np.array([[focal, 0, 0.5 * (size[0] - 1)], [0, focal, 0.5 * (size[1] - 1)], [0, 0, 1]]), size, palm
        )
        yaw = float(rng.uniform(-180, 180))
        # where the camera looks at the table, plus a shift that keeps the scissors in view
        ahead = camera.back_project(np.array([[0.5 * (size[0] - 1), 0.5 * (size[1] - 1)]]), 0.0)[0]
        reach = np.maximum(0.5 * height * np.array(size) / focal - 0.07, 0.0)
        shift = rng.uniform(-1, 1, 2) * reach
        transform = pose_matrix([ahead[0] + shift[0], ahead[1] + shift[1], 0.0], rpy_to_matrix([0, 0, yaw]))
        world = model.mesh.vertices @ transform[:3, :3].T + transform[:3, 3]
        if stereo:
            right_camera = camera.with_pose(camera.pose @ pose_matrix([baseline, 0.0, 0.0]))
            cameras = (camera, right_camera)
        else:
            cameras = (camera,)
        inside = all(
            np.all(camera_.depth(world) > 0)
            and np.all((camera_.project(world) > 3) & (camera_.project(world) < np.array(size) - 4))
            for camera_ in cameras
        )
        if not inside:  # out of the picture: draw again (the same seed gives the same set)
            continue
        table, light = _table(rng), random_light(rng)
        paint = _handle_paint(model, rng, decorated, int(rng.integers(1 << 16)), table.colour)
        images, seconds = [], 0.0
        for camera_ in cameras:
            rendering = render(
                model.mesh,
                transform,
                camera_,
                table=table,
                paint=paint,
                light=light,
                samples=samples,
                rng=rng,
                **_degradation(rng),
            )
            images.append(rendering.image)
            seconds += rendering.seconds
        rotation = transform[:2, :2]
        handles = model.centres @ rotation.T + transform[:2, 3]
        holes = tuple(shapely.Polygon(model.holes[i].ring @ rotation.T + transform[:2, 3]) for i in model.pair)
        middle = np.append(handles.mean(axis=0), 0.5 * model.thickness)
        yield ScissorsSample(
            image=images[0],
            right=images[1] if stereo else None,
            camera=camera,
            baseline=baseline if stereo else None,
            name=name,
            decorated=decorated,
            transform=transform,
            handles=handles,
            handle_holes=holes,
            blades=rotation @ model.blades,
            thickness=model.thickness,
            distance=float(camera.depth(middle[None])[0]),
            render_s=seconds,
        )
        made += 1


def handles_found(sample: ScissorsSample, detected, finger_radius: float = 0.004) -> bool:
    """Both detected handle centres inside distinct true handle holes, a finger's radius from their rims."""
    import shapely

    if detected is None or len(detected) != 2:
        return False
    hits = []
    for centre in detected:
        point = shapely.Point(centre)
        inside = [
            k
            for k, hole in enumerate(sample.handle_holes)
            if hole.contains(point) and hole.exterior.distance(point) >= finger_radius
        ]
        hits.append(inside)
    return any(a != b for a in hits[0] for b in hits[1])
