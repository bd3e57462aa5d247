"""A plan's scene from a picture: ``object_from_image: {image, camera, mesh}`` in a plan file.

The verified cage holds its object in the cage config's frame. A picture
says where the object lies on the table; the plan then runs from there:

1. **Detection** (:mod:`cageplan.vision`), by the cage's type:

   - ``four-pin``: the workpiece's resting pose, position and yaw
     (:func:`~cageplan.vision.pose.estimate_pose`);
   - ``ring`` (scissors): the handle pair and the blades' side
     (:func:`~cageplan.vision.scissors.locate_scissors`), in world
     coordinates through the camera on the palm.

2. **The motion** ``M`` (4, 4), a turn about the vertical and a shift, that
   carries the object from where the cage holds it to where the picture
   shows it:

   - four-pin: ``M = T_detected inv(T_cage)``, the detected mesh pose times
     the inverse of the cage's ``object_pose``. It is a planar motion
     exactly when the picture shows the resting pose the cage was verified
     in; any tilt means another resting pose, and the cage does not apply;
   - ring: the turn that takes the cage's handle line ``p_c`` to the
     detected one ``p_d`` and the shift that takes the midpoints onto each
     other. Which detected handle is which comes from the blades: the
     handles are ordered so that the blades lie on the same side of ``p``
     (``sign(p x b)``, the paper's vote) in both.

3. **The cage, moved** (:func:`place_family`): the object, the table, the
   fingers or the pins and the palm, all by ``M``. A rigid motion of the
   whole scene changes no escape, so the verified ``caged_max`` holds.

The plan (:mod:`cageplan.arm.plan`) then plans IK, approach and squeeze to
this scene as it does for a cage at its own pose. :func:`report` writes the
detection, the motion and where the trajectory's effectors end up into the
plan summary, and an annotated picture beside it.
"""

from __future__ import annotations

import dataclasses
import logging
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ConfigError, GeometryError
from ..geometry.transforms import pose_matrix, rpy_to_matrix

log = logging.getLogger(__name__)

KEYS = ("image", "camera", "mesh")

#: A motion whose vertical axis is turned by more than this (radians) is not
#: planar: stable poses and cage poses are exact rotations (1e-12 here), so
#: any visible tilt is another resting pose.
PLANAR_TILT = 1e-6

#: The detected handles' spacing may differ from the cage's by this fraction
#: (the paper's handle finder is good to a few per cent) before the picture
#: is taken to show other scissors.
HANDLE_SPACING_TOLERANCE = 0.1

#: Vertices within this many semi-major axes of a handle hole's centre are
#: the handle's band, whose thickness sets the handle plane.
HANDLE_REACH = 2.0

CAGE_TYPES = ("four-pin", "ring")


@dataclass(frozen=True, eq=False)
class ImageSource:
    """A validated ``object_from_image`` entry.

    Attributes
    ----------
    image_path, camera_path, mesh_path : Path
        Resolved.
    image : (h, w, 3) uint8
        BGR, as read.
    setup : CameraSetup
    mesh : trimesh.Trimesh
    key : str
        The entry's key path, for errors.
    plan : str
        The plan file, for errors.
    """

    image_path: Path
    camera_path: Path
    mesh_path: Path
    image: np.ndarray
    setup: object
    mesh: object
    key: str = "object_from_image"
    plan: str = "plan"


def parse_object_from_image(problems, raw, key: str = "object_from_image", plan: str = "plan") -> ImageSource | None:
    """Validate ``object_from_image`` and read its files; every problem goes to ``problems``.

    Paths are relative to the plan file (``problems.base_dir``); ``plan`` names it in later errors.
    """
    from ..effectors import read_definition_file
    from ..geometry.meshes import load_mesh
    from ..vision.camera_file import parse_camera
    from ..vision.contour import load_image

    if problems.mapping(key, raw, KEYS, required=KEYS) is None:
        return None
    image = setup = mesh = None
    paths = {}
    for name, what in (("image", "an image"), ("mesh", "a mesh")):
        if name not in raw:
            continue
        value = raw[name]
        if not isinstance(value, str) or not value:
            problems.add(f"{key}.{name}", f"must be the path of {what} file, got {value!r}")
            continue
        paths[name] = (problems.base_dir / value).resolve()
        if not paths[name].is_file():
            problems.add(f"{key}.{name}", f"{name} file not found: {paths[name]}")
            del paths[name]
    if "image" in paths:
        try:
            image = load_image(paths["image"], colour=True)
            problems.record_file(paths["image"])
        except GeometryError as exc:
            problems.add(f"{key}.image", str(exc).replace(f"{paths['image']}: ", "") + f": {paths['image']}")
    if "mesh" in paths:
        try:
            mesh, _ = load_mesh(paths["mesh"])
            problems.record_file(paths["mesh"])
        except GeometryError as exc:
            problems.add(f"{key}.mesh", str(exc).replace(f"{paths['mesh']}: ", "") + f": {paths['mesh']}")
    if "camera" in raw:
        loaded = read_definition_file(problems, f"{key}.camera", raw["camera"], what="camera")
        if loaded is not None:
            paths["camera"], document = loaded
            setup = parse_camera(
                problems, document, path=f"{key}.camera ({paths['camera'].name})", source=str(paths["camera"])
            )
    if image is not None and setup is not None:
        height, width = image.shape[:2]
        expected = tuple(setup.camera.image_size)
        if (width, height) != expected:
            problems.add(
                f"{key}.image",
                f"{paths['image'].name} is {width} x {height} pixels; expected the {expected[0]} x {expected[1]} "
                f"that camera {paths['camera'].name} is calibrated for",
            )
            image = None
    if image is None or setup is None or mesh is None:
        return None
    return ImageSource(paths["image"], paths["camera"], paths["mesh"], image, setup, mesh, key, plan)


@dataclass(frozen=True, eq=False)
class ImageScene:
    """The cage moved to where the picture shows its object.

    Attributes
    ----------
    source : ImageSource
    family : CageFamily
        The cage's family, moved by :attr:`motion`.
    motion : (4, 4) float
        Cage frame -> world: a turn about the vertical and a shift.
    detection : dict
        What the picture said (JSON-ready), for the plan summary.
    estimate : PoseEstimate or None
        Four-pin cages.
    view : ScissorsView or None
        Ring cages.
    """

    source: ImageSource
    family: object
    motion: np.ndarray
    detection: dict
    estimate: object = None
    view: object = None

    @property
    def yaw_deg(self) -> float:
        """The motion's turn about the vertical, degrees."""
        return float(np.degrees(np.arctan2(self.motion[1, 0], self.motion[0, 0])))


def object_yaw(transform: np.ndarray, period: float) -> float:
    """The mesh frame's turn about the vertical in a world ``transform`` ((4, 4) float), in degrees.

    Modulo ``period`` when the footprint repeats (a hex nut's 60°), in ``[0, period)``; else in ``(-180, 180]``.
    """
    yaw = float(np.degrees(np.arctan2(transform[1, 0], transform[0, 0])))
    return yaw % period if 0.0 < period < 360.0 else yaw


def planar_motion(x: float, y: float, z: float, yaw_deg: float) -> np.ndarray:
    """(4, 4) float: a turn by ``yaw_deg`` about the vertical, then a shift by (x, y, z)."""
    return pose_matrix([x, y, z], rpy_to_matrix([0.0, 0.0, yaw_deg]))


def _motion_record(motion: np.ndarray) -> dict:
    return {
        "x": float(motion[0, 3]),
        "y": float(motion[1, 3]),
        "z": float(motion[2, 3]),
        "yaw_deg": float(np.degrees(np.arctan2(motion[1, 0], motion[0, 0]))),
        "matrix": motion.tolist(),
    }


def _error(source: ImageSource, name: str, message: str) -> ConfigError:
    return ConfigError([f"{source.key}.{name}: {message}"], source=source.plan)


def scene_from_image(source: ImageSource, cage) -> ImageScene:
    """Detect the cage's object in the picture and move the cage there.

    Parameters
    ----------
    source : ImageSource
    cage : CageSpec
        The plan's verified cage (``four-pin`` or ``ring``).

    Raises
    ------
    ConfigError
        A cage type without an image step, a mesh that is not the cage's
        object, a picture without the object (or with several), a resting
        pose the cage was not verified in, an undecided orientation.
    """
    if cage.type not in CAGE_TYPES:
        raise ConfigError(
            [
                f"{source.key}: cage {cage.name!r} is a {cage.type} cage; a scene from an image needs a "
                f"{' or '.join(CAGE_TYPES)} cage"
            ],
            source=source.plan,
        )
    own = cage.object_spec.source_shape
    if own.mesh is None or not _same_mesh(source.mesh, own.mesh):
        what = f"a {own.kind} primitive" if own.mesh is None else _describe(own.mesh)
        raise _error(
            source,
            "mesh",
            f"{source.mesh_path.name} ({_describe(source.mesh)}) is not the cage's object {cage.object!r} ({what}); "
            "expected the mesh the verified cage holds",
        )
    if cage.type == "four-pin":
        return _four_pin_scene(source, cage)
    return _ring_scene(source, cage)


def _describe(mesh) -> str:
    return f"{len(mesh.vertices)} vertices, " + " x ".join(f"{1e3 * v:.2f}" for v in mesh.extents) + " mm"


def _same_mesh(a, b) -> bool:
    return a.vertices.shape == b.vertices.shape and bool(np.allclose(a.vertices, b.vertices, rtol=0.0, atol=1e-9))


def _four_pin_scene(source: ImageSource, cage) -> ImageScene:
    from ..vision.pose import estimate_pose

    setup = source.setup
    try:
        estimate = estimate_pose(source.mesh, source.image, setup.camera, setup.table_z)
    except GeometryError as exc:
        raise _error(source, "image", f"{source.image_path.name}: {exc}") from None
    best = estimate.best
    motion = estimate.transform @ np.linalg.inv(cage.object_pose)
    tilt = float(np.arccos(np.clip(motion[2, 2], -1.0, 1.0)))
    if tilt > PLANAR_TILT:
        raise _error(
            source,
            "image",
            f"{source.image_path.name} shows the object in resting pose {best.pose.index} (stable poses "
            f"{list(best.pose.members)[:6]}, height {1e3 * best.pose.height:.2f} mm), {np.degrees(tilt):.1f} deg "
            f"away from the pose cage {cage.name!r} holds it in; expected the resting pose the cage was verified in",
        )
    motion = planar_motion(*motion[:3, 3], np.degrees(np.arctan2(motion[1, 0], motion[0, 0])))
    ideal = setup.camera.without_distortion()
    centre = np.array([best.x, best.y, setup.table_z + 0.5 * best.pose.height])
    detection = {
        "method": "resting pose by silhouette matching (cageplan.vision.pose.estimate_pose)",
        "resting_pose": best.pose.index,
        "stable_poses": list(best.pose.members),
        "probability": best.pose.probability,
        "symmetry": best.pose.symmetry,
        "yaw_period_deg": best.pose.yaw_period,
        "x": best.x,
        "y": best.y,
        "yaw_deg": best.yaw_deg,  # of the resting pose's footprint frame
        "object_yaw_deg": object_yaw(estimate.transform, best.pose.yaw_period),  # of the mesh's own frame
        "table_z": estimate.table_z,
        "silhouette_residual": best.residual,
        "alternatives": [
            {"resting_pose": f.pose.index, "residual": f.residual, "x": f.x, "y": f.y, "yaw_deg": f.yaw_deg}
            for f in estimate.fits[1:]
        ],
        "ambiguous_with": list(estimate.ambiguous),
        "object_pixels": int(estimate.mask.sum()),
        "metres_per_pixel": ideal.metres_per_pixel(centre),
        "object_transform": estimate.transform.tolist(),
        "pose_s": round(estimate.seconds, 4),
    }
    return ImageScene(source, place_family(cage.family, motion), motion, detection, estimate=estimate)


def handle_thickness(family) -> float:
    """z extent of the object's vertices around the used handle holes (the band the fingers go through)."""
    mesh = family.object.shape.to_trimesh()
    vertices = mesh.vertices @ family.object.pose[:3, :3].T + family.object.pose[:3, 3]
    near = np.zeros(len(vertices), dtype=bool)
    for index in family.used_holes:
        ellipse = family.holes[index].ellipse
        near |= np.linalg.norm(vertices[:, :2] - ellipse.center, axis=1) < HANDLE_REACH * ellipse.semi_major
    return float(np.ptp(vertices[near, 2])) if near.any() else float(np.ptp(vertices[:, 2]))


def _ring_scene(source: ImageSource, cage) -> ImageScene:
    from ..vision.scissors import cross2, locate_scissors

    family = cage.family
    if len(family.used_holes) != 2:
        raise ConfigError(
            [
                f"{source.key}: cage {cage.name!r} puts fingers in {len(family.used_holes)} hole(s); the picture "
                "gives the pose from a handle pair, so expected a two-finger ring cage"
            ],
            source=source.plan,
        )
    setup = source.setup
    thickness = handle_thickness(family)
    finger_radius = float(family.fingers[0].shape.param("radius"))
    try:
        view = locate_scissors(source.image, setup.camera, setup.table_z, thickness, finger_radius)
    except GeometryError as exc:
        raise _error(source, "image", f"{source.image_path.name}: {exc}") from None
    if view.direction is None:
        raise _error(
            source,
            "image",
            f"{source.image_path.name}: the blades' side is undecided (votes {view.votes[0]} left, "
            f"{view.votes[1]} right of the handle line); expected a majority to tell the handles apart",
        )
    cage_handles = np.array([family.holes[i].ellipse.center for i in family.used_holes])
    p_cage = cage_handles[1] - cage_handles[0]
    blades = np.asarray(family.silhouette.centroid.coords[0]) - cage_handles.mean(axis=0)
    handles = view.handles.copy()
    if np.sign(cross2(handles[1] - handles[0], view.direction)) != np.sign(cross2(p_cage, blades)):
        handles = handles[::-1]  # the same handle first in both: the blades on the same side of p
    p_seen = handles[1] - handles[0]
    spacing, own = float(np.linalg.norm(p_seen)), float(np.linalg.norm(p_cage))
    if abs(spacing - own) > HANDLE_SPACING_TOLERANCE * own:
        raise _error(
            source,
            "image",
            f"{source.image_path.name}: the handle pair is {1e3 * spacing:.1f} mm apart in the picture and "
            f"{1e3 * own:.1f} mm in cage {cage.name!r}; expected the cage's scissors (within "
            f"{100 * HANDLE_SPACING_TOLERANCE:g} %)",
        )
    yaw = float(np.degrees(np.arctan2(p_seen[1], p_seen[0]) - np.arctan2(p_cage[1], p_cage[0])))
    yaw = (yaw + 180.0) % 360.0 - 180.0
    turn = rpy_to_matrix([0.0, 0.0, yaw])[:2, :2]
    shift = handles.mean(axis=0) - turn @ cage_handles.mean(axis=0)
    motion = planar_motion(shift[0], shift[1], setup.table_z - family.table_top, yaw)
    ideal = setup.camera.without_distortion()
    detection = {
        "method": "handle pair and blade vote (cageplan.vision.scissors.locate_scissors)",
        "holes": len(view.holes),
        "handle_pair": list(view.pair),
        "handles": handles.tolist(),
        "handles_pixels": view.handles_image.tolist(),
        "handle_plane_z": view.plane_z,
        "handle_thickness": thickness,
        "handle_spacing": spacing,
        "cage_handle_spacing": own,
        "votes": {"left": view.votes[0], "right": view.votes[1]},
        "orientation_deg": view.orientation_deg,
        "cage_handles": cage_handles.tolist(),
        "object_pixels": int(view.mask.mask.sum()),
        "metres_per_pixel": ideal.metres_per_pixel(np.append(handles.mean(axis=0), view.plane_z)),
    }
    return ImageScene(source, place_family(family, motion), motion, detection, view=view)


# --------------------------------------------------------------------------
# Moving a cage
# --------------------------------------------------------------------------
def _moved_body(body, motion):
    return dataclasses.replace(body, pose=motion @ body.pose)


def _moved_xy(motion, xy) -> np.ndarray:
    return motion[:2, :2] @ np.asarray(xy, dtype=np.float64) + motion[:2, 3]


def _moved_hole(hole, motion, yaw_deg: float):
    from ..geometry.silhouette import Hole

    ellipse = hole.ellipse
    angle = 90.0 - (90.0 - ellipse.angle_deg - yaw_deg) % 180.0  # the major axis's direction, in (-90, 90]
    return Hole(
        ring=hole.ring @ motion[:2, :2].T + motion[:2, 3],
        area=hole.area,
        centroid=_moved_xy(motion, hole.centroid),
        ellipse=dataclasses.replace(ellipse, center=_moved_xy(motion, ellipse.center), angle_deg=float(angle)),
        inscribed_center=_moved_xy(motion, hole.inscribed_center),
        inscribed_radius=hole.inscribed_radius,
    )


def place_family(family, motion: np.ndarray):
    """The family moved rigidly by a planar ``motion``: object, environment, effectors and their frames.

    Parameters
    ----------
    family : RingFamily or FourPinFamily
    motion : (4, 4) float
        A turn about the vertical and a shift.

    Returns
    -------
    moved : the same family type
    """
    import shapely.affinity

    from ..cages.four_pin import FourPinFamily
    from ..cages.ring import RingFamily

    motion = np.asarray(motion, dtype=np.float64)
    yaw = float(np.degrees(np.arctan2(motion[1, 0], motion[0, 0])))
    dz = float(motion[2, 3])
    common = {
        "object": _moved_body(family.object, motion),
        "environment": tuple(_moved_body(body, motion) for body in family.environment),
    }
    if isinstance(family, FourPinFamily):
        return dataclasses.replace(
            family,
            **common,
            centre=_moved_xy(motion, family.centre),
            yaw_deg=family.yaw_deg + yaw,
            table_top=family.table_top + dz,
            palm_bottom=family.palm_bottom + dz,
        )
    if isinstance(family, RingFamily):
        a, b, d, e, x, y = (*motion[:2, :2].ravel(), *motion[:2, 3])
        return dataclasses.replace(
            family,
            **common,
            fingers=tuple(dataclasses.replace(f, xy=_moved_xy(motion, f.xy)) for f in family.fingers),
            palm_xy=_moved_xy(motion, family.palm_xy),
            palm_yaw_deg=family.palm_yaw_deg + yaw,
            table_top=family.table_top + dz,
            holes=tuple(_moved_hole(h, motion, yaw) for h in family.holes),
            silhouette=shapely.affinity.affine_transform(family.silhouette, [a, b, d, e, x, y]),
        )
    raise TypeError(f"no image step for a {type(family).__name__}")


# --------------------------------------------------------------------------
# What the plan did, seen in the picture
# --------------------------------------------------------------------------
def report(scene: ImageScene, robot, trajectory: np.ndarray, phases, links, s_pre: float, out_dir: Path) -> dict:
    """Where the trajectory puts the effectors relative to the detected object; the annotated picture.

    Parameters
    ----------
    scene : ImageScene
    robot : Robot
    trajectory : (k, 1 + n) float
        Time, then joint values.
    phases : list of Phase
        ``approach``, ``insertion``, ``squeeze``.
    links : list of str
        The effector links (fingertips or pins).
    s_pre : float
    out_dir : Path

    Returns
    -------
    record : dict
        ``detection``, ``motion``, the effector links' origins (world, by
        forward kinematics) at the end of the insertion and of the squeeze,
        how far the pins' centroid lies from the detected object or each
        fingertip from its detected handle, and the annotated picture's
        file name.
    """
    import cv2

    from ..vision.annotate import GraspDrawing, annotate_grasp, polygon_rings

    boundaries = np.cumsum([len(p.waypoints) for p in phases])
    names = [p.name for p in phases]
    inserted = trajectory[boundaries[names.index("insertion")] - 1, 1:]
    final = trajectory[-1, 1:]
    pre = np.array([robot.forward(inserted)[link][:3, 3] for link in links])
    end = np.array([robot.forward(final)[link][:3, 3] for link in links])
    palm = robot.forward(final)["palm"]
    family = scene.family
    record = {
        "image": os.path.relpath(scene.source.image_path),
        "camera": os.path.relpath(scene.source.camera_path),
        "mesh": os.path.relpath(scene.source.mesh_path),
        "detection": scene.detection,
        "motion": _motion_record(scene.motion),
        "effectors_inserted": {link: p.tolist() for link, p in zip(links, pre)},
        "effectors_final": {link: p.tolist() for link, p in zip(links, end)},
    }
    setup = scene.source.setup
    if scene.estimate is not None:
        best = scene.estimate.best
        centroid = end[:, :2].mean(axis=0)
        record["pins_centroid_to_object_mm"] = float(1e3 * np.linalg.norm(centroid - [best.x, best.y]))
        radius = float(family.gripper.pin_radius)
        turn = rpy_to_matrix([0.0, 0.0, best.yaw_deg])[:2, :2]
        footprints = [
            (ring[:, :2] @ turn.T + [best.x, best.y], setup.table_z + height)
            for height in (0.0, best.pose.height)
            for ring in polygon_rings(best.pose.footprint)
        ]
        plane = setup.table_z
        lines = [
            f"detected: resting pose {best.pose.index}, x {1e3 * best.x:.2f} mm, y {1e3 * best.y:.2f} mm, "
            f"yaw {object_yaw(scene.estimate.transform, best.pose.yaw_period):.2f} deg"
            + (f" (mod {best.pose.yaw_period:g})" if best.pose.symmetry > 1 else "")
            + f", silhouette residual {100 * best.residual:.1f} %",
        ]
    else:
        view = scene.view
        handles = np.asarray(scene.detection["handles"])
        record["fingers_to_handles_mm"] = [float(1e3 * np.linalg.norm(p[:2] - h)) for p, h in zip(pre, handles)]
        radius = float(family.fingers[0].shape.param("radius"))
        footprints = []
        plane = view.plane_z
        lines = [
            f"detected: handle pair {list(view.pair)} of {len(view.holes)} holes at ({1e3 * handles[0, 0]:.1f}, "
            f"{1e3 * handles[0, 1]:.1f}) and ({1e3 * handles[1, 0]:.1f}, {1e3 * handles[1, 1]:.1f}) mm",
            f"votes {view.votes[0]} left : {view.votes[1]} right of the handle line, blades at "
            f"{view.orientation_deg:.1f} deg",
        ]
    lines.append(
        f"cage moved by ({1e3 * scene.motion[0, 3]:.2f}, {1e3 * scene.motion[1, 3]:.2f}) mm and turned "
        f"{scene.yaw_deg:.2f} deg; s_pre {1e3 * s_pre:.2f} mm"
    )
    contact = phases[-1].notes.get("contact", {})
    quantity = next((k for k in contact if k != "links"), None)
    if quantity is not None:
        lines.append(f"red: inserted; orange: squeeze stops at {quantity} {1e3 * contact[quantity]:.2f} mm")
    drawing = GraspDrawing(
        inserted=np.column_stack([pre[:, :2], np.full(len(pre), plane)]),
        final=np.column_stack([end[:, :2], np.full(len(end), plane)]),
        radius=radius,
        frame=palm,
        frame_plane=plane,
        frame_length=float(np.max(np.linalg.norm(pre[:, :2] - pre[:, :2].mean(axis=0), axis=1))),
        footprints=tuple(footprints),
        lines=tuple(lines),
    )
    camera = setup.camera
    picture = camera.undistort_image(scene.source.image)
    mask = scene.estimate.mask if scene.estimate is not None else scene.view.mask.mask
    annotated = annotate_grasp(picture, camera.without_distortion(), mask, drawing, scissors=scene.view)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    name = f"{scene.source.image_path.stem}_annotated.png"
    cv2.imwrite(str(out_dir / name), annotated, [cv2.IMWRITE_PNG_COMPRESSION, 9])
    record["annotated"] = name
    return record
