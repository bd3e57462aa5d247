"""Robot models from URDF (parsed with yourdfpy): kinematics and collision shapes.

Forward kinematics and Jacobians are computed here with numpy (float64)
from the parsed joint tree, which is much faster than a scene graph update.
Collision geometry comes from the URDF's primitives; mesh geometry is
loaded when its file can be found (``package://`` paths are searched upward
from the URDF), and otherwise approximated by a capsule from the link's
origin to its child joint, with a warning.
"""

from __future__ import annotations

import functools
import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import GeometryError
from ..geometry.shapes import Shape
from ..geometry.transforms import pose_matrix

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Joint:
    """One URDF joint.

    Attributes
    ----------
    name, kind, parent, child : str
    origin : (4, 4) float
    axis : (3,) float
    lower, upper, velocity : float
    """

    name: str
    kind: str
    parent: str
    child: str
    origin: np.ndarray
    axis: np.ndarray
    lower: float = -np.pi
    upper: float = np.pi
    velocity: float = 1.0


@dataclass
class RobotModel:
    """Kinematic tree and collision shapes of a robot.

    Attributes
    ----------
    name : str
    root : str
    joints : list of Joint
        In tree order (every joint after its parent link's joint).
    actuated : list of str
        Names of the movable joints, the order of configuration vectors.
    collisions : dict link -> list of (Shape, (4, 4) local pose)
    base : (4, 4) float
        Pose of the root link in the world.
    """

    name: str
    root: str
    joints: list
    actuated: list
    collisions: dict
    base: np.ndarray = field(default_factory=lambda: np.eye(4))

    @property
    def dof(self) -> int:
        return len(self.actuated)

    @property
    def links(self) -> list[str]:
        return [self.root] + [j.child for j in self.joints]

    def limits(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper joint limits, (n,) float each."""
        by_name = {j.name: j for j in self.joints}
        return (
            np.array([by_name[n].lower for n in self.actuated]),
            np.array([by_name[n].upper for n in self.actuated]),
        )

    def velocity_limits(self) -> np.ndarray:
        by_name = {j.name: j for j in self.joints}
        return np.array([by_name[n].velocity for n in self.actuated])

    def index(self, joint_name: str) -> int:
        return self.actuated.index(joint_name)

    # -- kinematics ------------------------------------------------------------
    def forward(self, q) -> dict:
        """World pose of every link, dict name -> (4, 4) float."""
        q = np.asarray(q, dtype=np.float64)
        poses = {self.root: self.base}
        # On the planners' hot path: a joint moves only the 3x3 block or the
        # translation of its frame, so no 4x4 motion matrix is built.
        for joint, index in self._joint_indices:
            frame = poses[joint.parent] @ joint.origin
            if index >= 0 and joint.kind in ("revolute", "continuous"):
                frame[:3, :3] = frame[:3, :3] @ _rotation_about(joint.axis, q[index])
            elif index >= 0 and joint.kind == "prismatic":
                frame[:3, 3] += frame[:3, :3] @ (joint.axis * q[index])
            poses[joint.child] = frame
        return poses

    @functools.cached_property
    def _joint_indices(self) -> list:
        """(joint, index in the configuration or -1), in tree order."""
        position = {name: i for i, name in enumerate(self.actuated)}
        return [(joint, position.get(joint.name, -1)) for joint in self.joints]

    def joint_frames(self, q) -> dict:
        """World frame of each joint (before its motion), dict name -> (4, 4)."""
        q = np.asarray(q, dtype=np.float64)
        values = dict(zip(self.actuated, q))
        poses, frames = {self.root: self.base}, {}
        for joint in self.joints:
            frames[joint.name] = poses[joint.parent] @ joint.origin
            poses[joint.child] = frames[joint.name] @ _motion(joint, values.get(joint.name, 0.0))
        return frames

    def chain(self, link: str) -> list[Joint]:
        """Joints from the root to ``link``."""
        by_child = {j.child: j for j in self.joints}
        path = []
        while link != self.root:
            if link not in by_child:
                raise GeometryError(f"robot {self.name!r} has no link {link!r}; links: {', '.join(self.links)}")
            joint = by_child[link]
            path.append(joint)
            link = joint.parent
        return path[::-1]

    def jacobian(self, q, link: str, point_local=None) -> np.ndarray:
        """Geometric Jacobian of a point on ``link`` (rows: linear, then angular), (6, n) float."""
        q = np.asarray(q, dtype=np.float64)
        poses = self.forward(q)
        frames = self.joint_frames(q)
        local = np.zeros(3) if point_local is None else np.asarray(point_local, dtype=np.float64)
        point = poses[link][:3, :3] @ local + poses[link][:3, 3]
        jac = np.zeros((6, self.dof))
        for joint in self.chain(link):
            if joint.name not in self.actuated:
                continue
            column = self.index(joint.name)
            frame = frames[joint.name]
            axis = frame[:3, :3] @ joint.axis
            if joint.kind == "prismatic":
                jac[:3, column] = axis
            else:
                jac[:3, column] = np.cross(axis, point - frame[:3, 3])
                jac[3:, column] = axis
        return jac


def _rotation_about(axis, angle) -> np.ndarray:
    """Rodrigues' rotation about a unit ``axis`` (URDF axes are unit vectors; normalised on load)."""
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    return np.array(
        [
            [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
        ]
    )


_IDENTITY = np.eye(4)
_IDENTITY.setflags(write=False)


def _motion(joint: Joint, value: float) -> np.ndarray:
    if joint.kind in ("revolute", "continuous"):
        motion = np.eye(4)
        motion[:3, :3] = _rotation_about(joint.axis, value)
        return motion
    if joint.kind == "prismatic":
        motion = np.eye(4)
        motion[:3, 3] = joint.axis * value
        return motion
    return _IDENTITY


def load_robot(path, base=None) -> RobotModel:
    """Load a URDF file.

    Raises
    ------
    GeometryError
        If the file is missing or not a URDF.
    """
    import yourdfpy

    path = Path(path)
    if not path.is_file():
        raise GeometryError(f"{path}: URDF file not found")
    try:
        urdf = yourdfpy.URDF.load(
            str(path),
            build_scene_graph=False,
            load_meshes=False,
            build_collision_scene_graph=False,
            load_collision_meshes=False,
        )
    except Exception as exc:  # yourdfpy/lxml raise many types for bad files
        raise GeometryError(f"{path}: not a readable URDF ({type(exc).__name__}: {exc})") from None
    joints_by_parent: dict[str, list] = {}
    for joint in urdf.robot.joints:
        joints_by_parent.setdefault(joint.parent, []).append(joint)
    children = {j.child for j in urdf.robot.joints}
    roots = [link.name for link in urdf.robot.links if link.name not in children]
    root = roots[0]
    ordered, frontier = [], [root]
    while frontier:
        parent = frontier.pop(0)
        for joint in joints_by_parent.get(parent, []):
            limit = joint.limit
            lower = -np.pi if limit is None or limit.lower is None else float(limit.lower)
            upper = np.pi if limit is None or limit.upper is None else float(limit.upper)
            velocity = 1.0 if limit is None or not limit.velocity else float(limit.velocity)
            axis = np.array([1.0, 0, 0]) if joint.axis is None else np.asarray(joint.axis, dtype=np.float64)
            norm = float(np.linalg.norm(axis))
            if joint.type in ("revolute", "continuous", "prismatic") and norm == 0:
                raise GeometryError(f"{path}: joint {joint.name!r} has a zero axis")
            axis = axis / norm if norm > 0 else axis
            origin = np.eye(4) if joint.origin is None else np.asarray(joint.origin, dtype=np.float64)
            kind = joint.type
            if getattr(joint, "mimic", None) is not None:
                kind = "fixed"  # mimic joints are not planned; they stay at 0
            ordered.append(Joint(joint.name, kind, joint.parent, joint.child, origin, axis, lower, upper, velocity))
            frontier.append(joint.child)
    actuated = [j.name for j in ordered if j.kind in ("revolute", "continuous", "prismatic")]
    collisions = {link.name: _link_collisions(link, path, ordered) for link in urdf.robot.links}
    return RobotModel(
        name=urdf.robot.name,
        root=root,
        joints=ordered,
        actuated=actuated,
        collisions=collisions,
        base=np.eye(4) if base is None else np.asarray(base, dtype=np.float64),
    )


def _link_collisions(link, urdf_path: Path, joints) -> list:
    shapes = []
    for collision in link.collisions:
        origin = np.eye(4) if collision.origin is None else np.asarray(collision.origin, dtype=np.float64)
        geometry = collision.geometry
        if geometry.box is not None:
            shapes.append((Shape.primitive("box", extents=list(geometry.box.size)), origin))
        elif geometry.cylinder is not None:
            shapes.append(
                (Shape.primitive("cylinder", radius=geometry.cylinder.radius, height=geometry.cylinder.length), origin)
            )
        elif geometry.sphere is not None:
            shapes.append((Shape.primitive("sphere", radius=geometry.sphere.radius), origin))
        elif geometry.mesh is not None:
            mesh = _find_mesh(geometry.mesh.filename, urdf_path)
            if mesh is not None:
                scale = geometry.mesh.scale
                if scale is not None:
                    mesh.apply_scale(np.asarray(scale, dtype=np.float64))
                shapes.append((Shape.from_mesh(mesh, source=geometry.mesh.filename), origin))
            else:
                shapes.extend(_skeleton(link.name, joints))
    return shapes


def _find_mesh(filename: str, urdf_path: Path):
    import trimesh

    relative = filename.split("://", 1)[-1]
    parts = Path(relative).parts
    for folder in [urdf_path.parent, *urdf_path.parents]:
        for start in range(len(parts)):
            candidate = folder.joinpath(*parts[start:])
            if candidate.is_file():
                try:
                    return trimesh.load(str(candidate), force="mesh")
                except Exception:  # unreadable mesh formats fall back to the skeleton
                    return None
    log.warning("mesh %s not found near %s: using a capsule skeleton for its link", filename, urdf_path)
    return None


def _skeleton(link: str, joints) -> list:
    """A capsule from the link origin to its farthest child joint (at least 2 cm long, 3 cm radius)."""
    offsets = [j.origin[:3, 3] for j in joints if j.parent == link]
    end = max(offsets, key=np.linalg.norm) if offsets else np.array([0.0, 0.0, 0.02])
    length = float(np.linalg.norm(end))
    if length < 0.02:
        return [(Shape.primitive("sphere", radius=0.03), np.eye(4))]
    z = end / length
    x = np.cross(z, [1.0, 0, 0]) if abs(z[0]) < 0.9 else np.cross(z, [0, 1.0, 0])
    x /= np.linalg.norm(x)
    rotation = np.column_stack([x, np.cross(z, x), z])
    return [(Shape.primitive("capsule", radius=0.03, height=length), pose_matrix(0.5 * end, rotation))]
