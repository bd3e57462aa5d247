"""``type: ring``: fingers through an object's through-holes, hanging from a palm, plus the table.

The scissors paper's setting: the object lies on the table; a gripper
inserts vertical fingers into the handle holes from directly above. The
holes come from the object's top-view silhouette (interior rings); the
handle pair is the pair of holes whose fitted ellipses' axes differ least.
The separation ``s`` is the fingertip height above the table
(``contact_separation = 0``): the whole gripper moves up by ``s``.

With ``mode: spread`` (two fingers), ``s`` is instead the distance between
the fingers, which close symmetrically along the line between the holes at
the fixed ``tip_height``: the closing motion that turns the cage into a
grasp. ``contact_separation`` is then the spread at which a closing finger
first touches the object.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from ..analytic.ring import band_profile
from ..bisection import bisect_transition, step_until_fails
from ..geometry.shapes import Shape
from ..geometry.silhouette import handle_pair, through_holes, top_view
from ..geometry.transforms import pose_matrix, rpy_to_matrix
from ..probes import SLIDE_PROBES
from ..scene import Body, CageFamily, centred_object
from .base import CageParams, build_error, static_bodies

log = logging.getLogger(__name__)

MODES = ("height", "spread")


@dataclass(frozen=True)
class Finger:
    """One vertical finger of a ring cage.

    Attributes
    ----------
    name : str
    xy : (2,) float
        World top-view position (in height mode; spread mode moves it).
    shape : Shape
        A cylinder along z.
    """

    name: str
    xy: np.ndarray
    shape: Shape


@dataclass(frozen=True)
class RingFamily(CageFamily):
    """Fingers at fixed (x, y), tips at ``table_top + s``, and a palm on top."""

    fingers: tuple = ()  #: of Finger
    finger_length: float = 0.0
    palm_shape: Shape | None = None
    palm_xy: np.ndarray | None = None
    palm_yaw_deg: float = 0.0
    palm_thickness: float = 0.0
    table_top: float = 0.0
    holes: tuple = ()
    used_holes: tuple = ()
    silhouette: object = None
    band_profiles: tuple = ()
    mode: str = "height"
    tip_height: float = 0.0

    def probe_kinds(self) -> tuple:
        # measured: in the committed ring rows only straight and lifted slides ever escaped first, and failed
        # probes cost 1 s a row (docs/architecture.md §5)
        return SLIDE_PROBES

    def finger_positions(self, separation: float) -> list:
        """(x, y) of each finger at separation ``s`` (fixed in height mode, ``s`` apart in spread mode)."""
        if self.mode == "height":
            return [finger.xy for finger in self.fingers]
        a, b = (finger.xy for finger in self.fingers)
        middle, direction = 0.5 * (a + b), (a - b) / np.linalg.norm(a - b)
        return [middle + 0.5 * separation * direction, middle - 0.5 * separation * direction]

    def effectors_at(self, separation: float) -> tuple:
        tip = self.table_top + (separation if self.mode == "height" else self.tip_height)
        bodies = [
            Body(finger.name, finger.shape, pose_matrix([xy[0], xy[1], tip + 0.5 * self.finger_length]))
            for finger, xy in zip(self.fingers, self.finger_positions(separation))
        ]
        palm_z = tip + self.finger_length + 0.5 * self.palm_thickness
        palm_pose = pose_matrix([self.palm_xy[0], self.palm_xy[1], palm_z], rpy_to_matrix([0, 0, self.palm_yaw_deg]))
        bodies.append(Body("palm", self.palm_shape, palm_pose))
        return tuple(bodies)


@dataclass(frozen=True)
class RingParams(CageParams):
    """A ring entry, parsed.

    Attributes
    ----------
    finger : EffectorSpec
        A cylinder.
    holes : str or tuple of int
        ``"auto"`` or the hole indices (largest hole first).
    palm_thickness, table_thickness : float or None
        ``None``: a fraction of the object's size.
    mode : str
        ``"height"`` or ``"spread"``.
    tip_height : float or None
        The fixed tip height of ``mode: spread``.
    top_view : tuple or None
        ``(image (h, w) or (h, w, 3) uint8, TopViewCamera)`` when the holes come from a picture.
    """

    finger: object = None
    holes: object = "auto"
    palm_thickness: float | None = None
    table_thickness: float | None = None
    mode: str = "height"
    tip_height: float | None = None
    top_view: tuple | None = None


class RingCageType:
    """``type: ring`` (a :class:`~cageplan.cages.base.CageType` registry entry)."""

    name = "ring"
    keys = ("finger", "holes", "palm_thickness", "table_thickness", "top_view_image", "mode", "tip_height")
    required = ("finger",)

    def parse(self, problems, path, raw) -> RingParams | None:
        from ..effectors import load_effector

        finger = load_effector(problems, f"{path}.finger", raw.get("finger")) if "finger" in raw else None
        holes_raw = raw.get("holes", "auto")
        if holes_raw != "auto" and not (
            isinstance(holes_raw, list) and holes_raw and all(isinstance(i, int) and i >= 0 for i in holes_raw)
        ):
            problems.add(
                f"{path}.holes", f"must be 'auto' or a list of hole indices (largest hole first), got {holes_raw!r}"
            )
            holes_raw = None
        thickness = {}
        for key in ("palm_thickness", "table_thickness"):
            thickness[key] = problems.number(f"{path}.{key}", raw[key], positive=True) if key in raw else None
        mode = problems.choice(f"{path}.mode", raw.get("mode", "height"), MODES) or "height"
        tip_height = None
        if mode == "spread":
            if "tip_height" not in raw:
                problems.add(
                    f"{path}.tip_height",
                    "required key is missing (mode: spread closes the fingers at a fixed tip height)",
                )
            else:
                tip_height = problems.number(f"{path}.tip_height", raw["tip_height"], nonnegative=True)
        elif "tip_height" in raw:
            problems.add(
                f"{path}.tip_height", "only used with mode: spread (in height mode the separation is the tip height)"
            )
        camera_spec = None
        if "top_view_image" in raw:
            camera_spec = _parse_image(problems, f"{path}.top_view_image", raw.get("top_view_image"))
        if finger is None or holes_raw is None or ("top_view_image" in raw and camera_spec is None):
            return None
        if mode == "spread" and tip_height is None:
            return None
        if finger.shape.kind != "cylinder":
            problems.add(
                f"{path}.finger", f"ring fingers must be cylinders, got {finger.shape.kind} in {finger.path.name}"
            )
            return None
        return RingParams(
            path=path,
            finger=finger,
            holes=holes_raw if holes_raw == "auto" else tuple(holes_raw),
            palm_thickness=thickness["palm_thickness"],
            table_thickness=thickness["table_thickness"],
            mode=mode,
            tip_height=tip_height,
            top_view=camera_spec,
        )

    def build(self, params: RingParams, obj, object_pose, environment) -> RingFamily:
        path, finger, holes_raw, mode, tip_height = (
            params.path,
            params.finger,
            params.holes,
            params.mode,
            params.tip_height,
        )
        thickness = {"palm_thickness": params.palm_thickness, "table_thickness": params.table_thickness}
        camera_spec = params.top_view
        body = centred_object(obj.name, obj.shape, object_pose)
        mesh = obj.shape.to_trimesh().copy()
        mesh.apply_transform(object_pose)
        radius = finger.shape.param("radius")
        if camera_spec is None:
            silhouette = top_view(mesh.vertices, mesh.faces)
        else:  # the holes (and so the finger placement) come from the picture
            from ..errors import GeometryError
            from ..vision import silhouette_from_image

            image, camera = camera_spec
            try:
                silhouette = silhouette_from_image(image, camera, min_hole_area=np.pi * radius * radius)
            except GeometryError as exc:  # a busy picture: say which file, never a traceback
                raise build_error(f"{path}.top_view_image.file", str(exc)) from None
        holes = through_holes(silhouette, min_area=np.pi * radius * radius)
        usable = [i for i, h in enumerate(holes) if h.inscribed_radius > radius]
        if holes_raw == "auto":
            pair = handle_pair([holes[i] for i in usable])
            used = tuple(usable[i] for i in pair)
        else:
            bad = [i for i in holes_raw if i >= len(holes) or i not in usable]
            if bad:
                listing = ", ".join(
                    f"[{i}] area {h.area:.4g}, inscribed radius {h.inscribed_radius:.4g}" for i, h in enumerate(holes)
                )
                raise build_error(
                    f"{path}.holes",
                    f"holes {bad} do not exist or cannot take a finger of radius {radius:g}; "
                    f"found: {listing or 'none'}",
                )
            used = tuple(holes_raw)
        if not used:
            raise build_error(
                f"{path}.object",
                f"object {obj.name!r} has no through-hole that a finger of radius {radius:g} fits in (top view)",
            )

        bounds = np.asarray(mesh.bounds)
        size = float(np.linalg.norm(bounds[1] - bounds[0]))
        object_height = float(bounds[1, 2] - bounds[0, 2])
        length = finger.shape.param("height")
        if length <= object_height:
            raise build_error(
                f"{path}.finger",
                f"finger length {length:g} must exceed the object's height {object_height:.4g} ({finger.path.name})",
            )
        table_top = float(bounds[0, 2])
        finger_xy = [_finger_position(holes[i], radius) for i in used]
        if len(finger_xy) == 2:
            line = finger_xy[1] - finger_xy[0]
            yaw = float(np.degrees(np.arctan2(line[1], line[0])))
        else:
            yaw = holes[used[0]].ellipse.angle_deg
        center_xy = 0.5 * (bounds[0, :2] + bounds[1, :2])
        palm_thickness = thickness["palm_thickness"] or 0.05 * size
        table_thickness = thickness["table_thickness"] or 0.1 * size
        palm = Shape.primitive("box", extents=[2.0 * size, 2.0 * size, palm_thickness])
        table = Body(
            "table",
            Shape.primitive("box", extents=[4.0 * size, 4.0 * size, table_thickness]),
            pose_matrix([center_xy[0], center_xy[1], table_top - 0.5 * table_thickness]),
        )
        profiles = [band_profile(mesh, holes[i], silhouette) for i in used]
        analytic = {
            # every used handle must slide off its finger: the largest of the thinnest sections
            "analytic_escape_lower": max(p.thinnest for p in profiles),
            "band_thickest": max(p.thickest for p in profiles),
        }
        log.info("ring cage %s: holes %s, band thinnest %s", path, used, [round(p.thinnest, 6) for p in profiles])
        shape = Shape.primitive("cylinder", radius=radius, height=length)
        if mode == "spread" and len(used) != 2:
            raise build_error(f"{path}.mode", f"spread mode needs two fingers (two usable holes), got {len(used)}")
        family = RingFamily(
            object=body,
            environment=static_bodies(environment) + (table,),
            contact_separation=0.0,
            analytic=analytic,
            fingers=tuple(Finger(f"finger{k + 1}", xy, shape) for k, xy in enumerate(finger_xy)),
            finger_length=length,
            palm_shape=palm,
            palm_xy=center_xy,
            palm_yaw_deg=yaw,
            palm_thickness=palm_thickness,
            table_top=table_top,
            holes=tuple(holes),
            used_holes=used,
            silhouette=silhouette,
            band_profiles=tuple(profiles),
            mode=mode,
            tip_height=float(tip_height or 0.0),
        )
        if mode == "spread":
            from dataclasses import replace

            family = replace(family, contact_separation=_closing_contact(family))
        return family


def _closing_contact(family) -> float:
    """Spread at which the closing fingers first touch the object.

    Scans down from the hole centres' spread in quarter-radius steps (the
    collision-free set need not be an interval: fingers can pass a handle's
    band into empty space), then bisects the first free-to-touching step.
    """
    from ..geometry.transforms import matrix_to_quat
    from ..scene import Scene
    from ..world import CollisionWorld

    pose = family.object.pose
    position, quat = pose[:3, 3], matrix_to_quat(pose[:3, :3])

    def touches(spread: float) -> bool:
        fingers = tuple(b for b in family.effectors_at(spread) if b.name != "palm")
        return bool(CollisionWorld(Scene(family.object, fingers, (), spread)).colliding(position, quat))

    a, b = (finger.xy for finger in family.fingers)
    radius = family.fingers[0].shape.param("radius")
    spread = float(np.linalg.norm(a - b))  # the hole centres: free
    closing = step_until_fails(lambda s: not touches(s), spread, -0.25 * radius, spread - 2.0 * radius)
    if closing is None:  # closed to fingers side by side without touching
        return 2.0 * radius
    return bisect_transition(touches, closing.fails, closing.holds, 1e-6 * spread).fails


def _parse_image(problems, path, raw):
    """``top_view_image: {file, pixels_per_metre, origin: [x, y]}`` -> (image, TopViewCamera) or None."""
    from ..errors import GeometryError
    from ..vision import TopViewCamera, load_image

    raw = problems.mapping(
        path, raw, ("file", "pixels_per_metre", "origin"), required=("file", "pixels_per_metre", "origin")
    )
    if raw is None or not all(k in raw for k in ("file", "pixels_per_metre", "origin")):
        return None
    scale = problems.number(f"{path}.pixels_per_metre", raw["pixels_per_metre"], positive=True)
    origin = problems.vector(f"{path}.origin", raw["origin"], 2)
    if not isinstance(raw["file"], str):
        problems.add(f"{path}.file", f"must be an image file path, got {raw['file']!r}")
        return None
    try:
        image = load_image(problems.base_dir / raw["file"])
    except GeometryError as exc:
        problems.add(f"{path}.file", str(exc))
        return None
    problems.record_file(problems.base_dir / raw["file"])
    if scale is None or origin is None:
        return None
    return image, TopViewCamera(scale, origin)


def _finger_position(hole, radius: float) -> np.ndarray:
    """The ellipse centre (the paper's choice) when the finger fits there, else the inscribed centre."""
    import shapely

    center = np.asarray(hole.ellipse.center)
    polygon = hole.polygon
    if polygon.contains(shapely.Point(center)) and polygon.exterior.distance(shapely.Point(center)) > radius:
        return center
    return np.asarray(hole.inscribed_center)
