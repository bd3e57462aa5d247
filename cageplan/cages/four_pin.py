"""``type: four-pin``: a binary four-pin gripper around a workpiece on a table, under a palm.

The separation ``s`` is the opening ``a`` between pins 1 and 3 (``b =
opening_ratio * a`` between pins 2 and 4). Pins are vertical cylinders from
the table top to the palm, which sits ``palm_gap`` above the object's top.
The gripper centre and yaw (``gripper: {x, y, yaw}``, world top view)
default to the centre of the object's bounds and 0.

The analytic reference is the four-pin lemma over every orientation the
object can reach under the palm: ``analytic_caged_max`` is the largest
opening whose pin gap stays below the smallest projection width among the
(roll, pitch) cells whose tilted height fits under the palm
(:mod:`cageplan.analytic.four_pin`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..analytic.four_pin import caged_opening_max
from ..geometry.projection import projection_grid
from ..geometry.shapes import Shape
from ..geometry.transforms import pose_matrix, rpy_to_matrix
from ..scene import Body, CageFamily, centred_object
from .base import CageParams, static_bodies

GRIPPER_KEYS = ("name", "description", "pin_radius", "opening_ratio", "palm_thickness", "palm_gap")


@dataclass(frozen=True)
class GripperSpec:
    pin_radius: float
    opening_ratio: float
    palm_thickness: float
    palm_gap: float


@dataclass(frozen=True)
class FourPinFamily(CageFamily):
    """Pins at ``(±a/2, 0)`` and ``(0, ±b/2)`` in the gripper frame, a palm on top."""

    gripper: GripperSpec | None = None
    centre: np.ndarray | None = None
    yaw_deg: float = 0.0
    table_top: float = 0.0
    palm_bottom: float = 0.0
    palm_size: float = 0.0

    def effectors_at(self, separation: float) -> tuple:
        a, b = 0.5 * separation, 0.5 * separation * self.gripper.opening_ratio
        height = self.palm_bottom - self.table_top
        yaw = np.radians(self.yaw_deg)
        rotation = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
        pin = Shape.primitive("cylinder", radius=self.gripper.pin_radius, height=height)
        bodies = []
        for index, (x, y) in enumerate(((a, 0.0), (0.0, b), (-a, 0.0), (0.0, -b))):
            xy = self.centre + rotation @ np.array([x, y])
            bodies.append(Body(f"pin{index + 1}", pin, pose_matrix([xy[0], xy[1], self.table_top + 0.5 * height])))
        palm = Shape.primitive("box", extents=[self.palm_size, self.palm_size, self.gripper.palm_thickness])
        palm_pose = pose_matrix(
            [self.centre[0], self.centre[1], self.palm_bottom + 0.5 * self.gripper.palm_thickness],
            rpy_to_matrix([0, 0, self.yaw_deg]),
        )
        bodies.append(Body("palm", palm, palm_pose))
        return tuple(bodies)

    def probe_axes(self) -> tuple:
        # towards each pin and out between each two neighbours (the pins' midpoints at the unit opening)
        yaw = np.radians(self.yaw_deg)
        rotation = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
        ratio = self.gripper.opening_ratio
        pins = [np.array(p) for p in ((1.0, 0.0), (0.0, ratio), (-1.0, 0.0), (0.0, -ratio))]
        ways = pins + [0.5 * (pins[i] + pins[(i + 1) % 4]) for i in range(4)]
        return tuple(np.array([*(rotation @ w) / np.linalg.norm(w), 0.0]) for w in ways)


def load_gripper(problems, key, value) -> GripperSpec | None:
    from ..effectors import read_definition_file

    loaded = read_definition_file(problems, key, value, what="gripper")
    if loaded is None:
        return None
    path, raw = loaded
    before = len(problems.items)
    problems.mapping(key, raw, GRIPPER_KEYS, required=GRIPPER_KEYS[2:])
    values = {
        k: problems.number(f"{key} ({path.name}).{k}", raw[k], positive=True) for k in GRIPPER_KEYS[2:] if k in raw
    }
    if len(problems.items) > before or len(values) < 4 or None in values.values():
        return None
    return GripperSpec(**values)


@dataclass(frozen=True)
class FourPinParams(CageParams):
    """A four-pin entry, parsed.

    Attributes
    ----------
    gripper : GripperSpec
    placement : dict
        ``x``, ``y`` (world top view) and ``yaw`` (degrees) that were given.
    tilt_range : float
        Degrees of roll and pitch the analytic reference scans.
    """

    gripper: GripperSpec | None = None
    placement: dict = field(default_factory=dict)
    tilt_range: float = 30.0


class FourPinCageType:
    """``type: four-pin`` (a :class:`~cageplan.cages.base.CageType` registry entry)."""

    name = "four-pin"
    keys = ("gripper_file", "gripper", "tilt_range")
    required = ("gripper_file",)

    def parse(self, problems, path, raw) -> FourPinParams | None:
        gripper = None
        if "gripper_file" in raw:
            gripper = load_gripper(problems, f"{path}.gripper_file", raw.get("gripper_file"))
        placement = raw.get("gripper", {})
        placement = problems.mapping(f"{path}.gripper", placement, ("x", "y", "yaw")) or {}
        coordinates = {k: problems.number(f"{path}.gripper.{k}", placement[k]) for k in placement}
        tilt = 30.0
        if "tilt_range" in raw:
            tilt = problems.number(f"{path}.tilt_range", raw["tilt_range"], positive=True) or tilt
        if gripper is None or None in coordinates.values():
            return None
        return FourPinParams(path=path, gripper=gripper, placement=coordinates, tilt_range=tilt)

    def build(self, params: FourPinParams, obj, object_pose, environment) -> FourPinFamily:
        gripper, coordinates, tilt = params.gripper, params.placement, params.tilt_range
        mesh = obj.shape.to_trimesh().copy()
        mesh.apply_transform(object_pose)
        bounds = np.asarray(mesh.bounds)
        centre = 0.5 * (bounds[0, :2] + bounds[1, :2])
        centre = np.array([coordinates.get("x", centre[0]), coordinates.get("y", centre[1])])
        table_top = float(bounds[0, 2])
        palm_bottom = float(bounds[1, 2] + gripper.palm_gap)
        size = float(np.linalg.norm(bounds[1] - bounds[0]))
        # analytic reference: the narrowest projection among orientations that fit under the palm
        angles = np.linspace(-tilt, tilt, 31)
        grid = projection_grid(mesh.vertices - [0, 0, table_top], angles, angles)
        reachable = grid.height <= palm_bottom - table_top
        analytic = {}
        if reachable.any():
            width = float(grid.width[reachable].min())
            analytic["analytic_caged_max"] = caged_opening_max(width, gripper.pin_radius, gripper.opening_ratio)
            analytic["reachable_width_min"] = width
        table = Body(
            "table",
            Shape.primitive("box", extents=[4 * size, 4 * size, 0.2 * size]),
            pose_matrix([centre[0], centre[1], table_top - 0.1 * size]),
        )
        return FourPinFamily(
            object=centred_object(obj.name, obj.shape, object_pose),
            environment=static_bodies(environment) + (table,),
            contact_separation=None,
            analytic=analytic,
            gripper=gripper,
            centre=centre,
            yaw_deg=float(coordinates.get("yaw", 0.0)),
            table_top=table_top,
            palm_bottom=palm_bottom,
            palm_size=3 * size,
        )
