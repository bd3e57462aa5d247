"""A results folder turned into what a viewer draws: bodies, the object's start and its certified path.

``cageplan verify`` leaves in its output folder the config as run
(``config.resolved.yaml``), one row per query (``queries.jsonl``, with the
certified escape path of escaped rows) and the tables (``summary.json``).
This module rebuilds the cage's scene from the config, picks the query to
show and exports it as plain data: a JSON-able *scene document* for the HTML
viewer (:mod:`cageplan.view.html`) and a GLB for other viewers.

Frames
------
A path state ``(x, y, z, qw, qx, qy, qz)`` is the pose of the *centred*
object body (:func:`cageplan.scene.centred_object`): the collision world puts
the vertices ``v`` of ``scene.object.shape`` at ``R(q) v + p``, exactly as
:meth:`cageplan.world.CollisionWorld.is_free` does. The first state of a
certified path is the object's start pose ``scene.object.pose``.
"""

from __future__ import annotations

import base64
import logging
import math
import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..checkpoint import ROWS_FILE, read_rows
from ..errors import ConfigError
from ..geometry.transforms import matrix_to_quat, pose_matrix, quat_angle, quat_to_matrix
from ..query import Verdict
from ..search import CAGED

log = logging.getLogger(__name__)

RESOLVED_FILE = "config.resolved.yaml"
SUMMARY_FILE = "summary.json"
#: Version tag of the scene document's layout.
DOCUMENT_FORMAT = "cageplan-view/1"
#: Roles of the bodies, in drawing order.
ROLES = ("object", "effector", "environment")
#: Body colours (RGBA, 0-255) by role, shared by the GLB and the HTML viewer.
ROLE_COLOURS = {
    "object": (228, 66, 40, 255),
    "effector": (74, 111, 165, 255),
    "environment": (160, 160, 160, 255),
    "path": (46, 158, 68, 255),
}
#: A path whose first state is farther than this (relative to the object radius) from the start is flagged.
START_TOLERANCE = 1e-6
#: Bodies whose bounding radius exceeds this many object radii are drawn see-through (they would hide the object).
SEE_THROUGH_SIZE = 2.5
#: Faces meeting at a larger angle than this (radians) are shaded with a sharp edge between them.
CREASE_ANGLE = np.radians(30.0)
#: Path states used to frame the camera on the swept object.
FRAMING_STATES = 40


@dataclass(frozen=True)
class ResultsFolder:
    """The files of one ``cageplan verify`` output folder.

    Attributes
    ----------
    directory : Path
    resolved : dict
        ``config.resolved.yaml``: ``source``, ``units``, ``raw``, ``cages``.
    rows : list of dict
        Complete rows of ``queries.jsonl``.
    summary : dict or None
        ``summary.json``, when the batch finished.
    """

    directory: Path
    resolved: dict
    rows: list
    summary: dict | None = None

    @property
    def cage_names(self) -> list[str]:
        """Cage names in config order."""
        return [str(cage.get("name")) for cage in self.resolved.get("cages") or []]

    @property
    def units(self) -> str:
        return str(self.resolved.get("units") or "m")

    def resolved_cage(self, name: str) -> dict:
        """The ``cages`` entry of ``config.resolved.yaml`` called ``name``."""
        for cage in self.resolved.get("cages") or []:
            if str(cage.get("name")) == name:
                return cage
        raise self.unknown_cage(name)

    def unknown_cage(self, name) -> ConfigError:
        return ConfigError(
            [f"--cage: unknown cage {name!r}; cages in {self.directory}: {', '.join(self.cage_names) or 'none'}"],
            source="command line",
        )

    def cage_rows(self, name: str) -> list[dict]:
        """Rows of cage ``name`` from this run's config (rows of another config hash are left out)."""
        wanted = self.resolved_cage(name).get("config_hash")
        return [row for row in self.rows if row.cage == name and (wanted is None or row.config_hash == wanted)]

    def summary_entry(self, name: str) -> dict | None:
        for entry in (self.summary or {}).get("cages") or []:
            if entry.get("cage") == name:
                return entry
        return None


def load_results(results_dir) -> ResultsFolder:
    """Read a results folder written by ``cageplan verify``.

    Parameters
    ----------
    results_dir : path-like

    Returns
    -------
    results : ResultsFolder

    Raises
    ------
    ConfigError
        The folder is missing, or lacks ``config.resolved.yaml`` or
        ``queries.jsonl``, or ``config.resolved.yaml`` is unreadable.
    """
    import json

    import yaml

    directory = Path(results_dir)
    if not directory.is_dir():
        raise ConfigError([f"RESULTS_DIR: {directory} is not a folder"], source="command line")
    resolved_path = directory / RESOLVED_FILE
    if not resolved_path.is_file():
        raise ConfigError(
            [f"RESULTS_DIR: {directory} has no {RESOLVED_FILE} (is it an output folder of `cageplan verify`?)"],
            source="command line",
        )
    try:
        resolved = yaml.safe_load(resolved_path.read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise ConfigError([f"{RESOLVED_FILE}: unreadable ({exc})"], source=str(resolved_path)) from None
    if (
        not isinstance(resolved, dict)
        or not isinstance(resolved.get("raw"), dict)
        or not isinstance(resolved.get("cages"), list)
    ):
        raise ConfigError(
            [f"{RESOLVED_FILE}: expected a mapping with 'raw' (a mapping) and 'cages' (a list)"],
            source=str(resolved_path),
        )
    rows_path = directory / ROWS_FILE
    if not rows_path.is_file():
        raise ConfigError(
            [f"RESULTS_DIR: {directory} has no {ROWS_FILE} (the batch wrote no rows)"], source="command line"
        )
    rows = read_rows(rows_path)
    summary = None
    summary_path = directory / SUMMARY_FILE
    if summary_path.is_file():
        try:
            summary = json.loads(summary_path.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
            log.warning("%s: unreadable (%s); the separations are chosen from the rows", summary_path, exc)
    return ResultsFolder(directory=directory, resolved=resolved, rows=rows, summary=summary)


def rebuild_config(results: ResultsFolder):
    """The run's :class:`~cageplan.config.Config`, rebuilt from the raw config it recorded.

    Relative mesh paths resolve against the folder of the config file that was
    run (``source``), so the results folder can move; the config file itself
    need not exist any more.

    Raises
    ------
    ConfigError
        The raw config no longer loads (e.g. a mesh file moved), with a line
        saying where its paths were resolved.
    """
    from ..config import load_config

    source = Path(str(results.resolved.get("source") or results.directory / "config.yaml"))
    base = source.parent
    try:
        return load_config(results.resolved["raw"], base_dir=base)
    except ConfigError as exc:
        raise ConfigError(
            exc.problems
            + [f"(rebuilding the scenes of {results.directory}: relative paths resolve against {base.resolve()})"],
            source=exc.source,
        ) from None


def separation_key(value: float) -> str:
    """How rows name a separation (the checkpoint's identity, :func:`cageplan.checkpoint.row_key`)."""
    return f"{float(value):.12g}"


def _number(value: float, units: str) -> str:
    return f"{value:.6g} {units}"


def choose_separation(results: ResultsFolder, cage: str, separation: float | None = None) -> tuple[float, str]:
    """The separation to show and why.

    Parameters
    ----------
    results : ResultsFolder
    cage : str
    separation : float, optional
        Asked for explicitly: must be one of the cage's queried separations.

    Returns
    -------
    separation : float
    reason : str
        One sentence for the page.

    Raises
    ------
    ConfigError
        No rows for the cage, or ``separation`` was not queried.
    """
    rows = results.cage_rows(cage)
    units = results.units
    if not rows:
        raise ConfigError(
            [f"--cage: cage {cage!r} has no rows of this run's config in {results.directory / ROWS_FILE}"],
            source="command line",
        )
    queried = sorted({row.separation for row in rows})
    if separation is not None:
        wanted = separation_key(separation)
        for value in queried:
            if separation_key(value) == wanted:
                return value, f"separation {_number(value, units)} (asked for)"
        raise ConfigError(
            [
                f"--separation: cage {cage!r} has no query at {float(separation):.12g}; "
                f"queried separations: {', '.join(f'{v:.12g}' for v in queried)}"
            ],
            source="command line",
        )
    entry = results.summary_entry(cage)
    if entry is not None:
        escape_min, caged_max = entry.get("escape_min"), entry.get("caged_max")
    else:
        escaped = [r.separation for r in rows if r.verdict is Verdict.ESCAPED]
        escape_min = min(escaped) if escaped else None
        caged = [r.separation for r in rows if r.verdict in CAGED and (escape_min is None or r.separation < escape_min)]
        caged_max = max(caged) if caged else None
    if escape_min is not None:
        return _match(queried, escape_min), (
            f"escape_min = {_number(escape_min, units)}: the smallest separation with a certified escape"
        )
    if caged_max is not None:
        return _match(queried, caged_max), (
            f"no certified escape at any separation: showing caged_max = {_number(caged_max, units)}, "
            "the largest separation where none was found"
        )
    largest = queried[-1]
    return largest, (
        "no certified escape and no caged separation: showing the largest queried separation, "
        f"{_number(largest, units)}"
    )


def _match(queried: list[float], value: float) -> float:
    """The queried separation equal to ``value`` (summary.json rounds nothing, but be lenient)."""
    for candidate in queried:
        if separation_key(candidate) == separation_key(value) or math.isclose(candidate, value, rel_tol=1e-9):
            return candidate
    return float(value)


@dataclass
class CageView:
    """One cage at one separation, with the query shown.

    Attributes
    ----------
    cage, cage_type, object_name, units : str
    separation : float
    reason : str
        Why this separation.
    scene : Scene
    path : (n, 7) float
        The certified path shown (``(0, 7)`` when none).
    row : dict or None
        The query row the path comes from.
    verdicts : Counter
        Verdicts of the cage's queries at this separation.
    notes : list of str
        Things the page must say (no path, old rows, changed config...).
    """

    cage: str
    cage_type: str
    object_name: str
    units: str
    separation: float
    reason: str
    scene: object
    path: np.ndarray
    row: dict | None
    verdicts: Counter
    notes: list = field(default_factory=list)

    @property
    def start(self) -> np.ndarray:
        """The object's start as a ``(7,)`` state."""
        return pose_state(self.scene.object.pose)


def pose_state(pose: np.ndarray) -> np.ndarray:
    """``(x, y, z, qw, qx, qy, qz)`` of a (4, 4) pose, ``qw >= 0``."""
    pose = np.asarray(pose, dtype=np.float64)
    return np.concatenate([pose[:3, 3], matrix_to_quat(pose[:3, :3])])


def state_pose(state) -> np.ndarray:
    """(4, 4) pose of a ``(x, y, z, qw, qx, qy, qz)`` state."""
    state = np.asarray(state, dtype=np.float64)
    return pose_matrix(state[:3], quat_to_matrix(state[3:] / np.linalg.norm(state[3:])))


def cage_view(results: ResultsFolder, config, cage: str | None, separation: float | None = None) -> CageView:
    """Rebuild cage ``cage`` at the separation to show and pick the certified path there.

    Parameters
    ----------
    results : ResultsFolder
    config : Config
        From :func:`rebuild_config`.
    cage : str or None
        ``None`` is allowed when the run has exactly one cage.
    separation : float, optional
        Default: ``escape_min``, else ``caged_max`` (see :func:`choose_separation`).

    Returns
    -------
    view : CageView

    Raises
    ------
    ConfigError
        Unknown cage, no rows, or a separation that was not queried.
    """
    if cage is None:
        names = results.cage_names
        if len(names) != 1:
            raise ConfigError(
                [
                    f"--cage: required, the run has {len(names)} cages; "
                    f"cages in {results.directory}: {', '.join(names) or 'none'}"
                ],
                source="command line",
            )
        cage = names[0]
    results.resolved_cage(cage)  # unknown names fail here, with the folder's cage list
    spec = next((c for c in config.cages if c.name == cage), None)
    if spec is None:
        raise results.unknown_cage(cage)
    value, reason = choose_separation(results, cage, separation)
    scene = spec.family.scene(value)
    notes = []
    recorded_hash = results.resolved_cage(cage).get("config_hash")
    if recorded_hash is not None and recorded_hash != spec.config_hash:
        notes.append(
            f"the rebuilt cage's config hash ({spec.config_hash}) differs from the run's ({recorded_hash}): "
            "the config, a file it reads or cageplan changed since the run, "
            "so the scene drawn may differ from the one certified"
        )
    key = separation_key(value)
    here = sorted((r for r in results.cage_rows(cage) if separation_key(r.separation) == key), key=lambda r: r.trial)
    verdicts = Counter(r.verdict.value for r in here)
    path, row = np.zeros((0, 7)), None
    escaped = [r for r in here if r.verdict is Verdict.ESCAPED]
    with_path = [r for r in escaped if isinstance(r.path, list) and len(r.path) > 0]
    units = results.units
    if with_path:
        row = with_path[0]
        path = np.asarray(row.path, dtype=np.float64).reshape(-1, 7)
        if len(path) == 1:
            notes.append("the start already lies outside the cage: nothing holds the object, so the path has one state")
    elif escaped:
        notes.append(
            f"the escaped rows at {_number(value, units)} were written by a cageplan that did not record paths "
            f"(no 'path' in {ROWS_FILE}); rerun `cageplan verify CONFIG --out {results.directory} --overwrite` "
            "to replay the escape"
        )
    elif verdicts.get(Verdict.PROVEN.value):
        notes.append(f"proven caged at {_number(value, units)}: no escape path exists, so there is none to show")
    else:
        counts = ", ".join(f"{n} {v}" for v, n in sorted(verdicts.items()))
        notes.append(f"no certified escape at {_number(value, units)} ({counts}): no path to show")
    view = CageView(
        cage=cage,
        cage_type=spec.type,
        object_name=spec.object,
        units=units,
        separation=value,
        reason=reason,
        scene=scene,
        path=path,
        row=row,
        verdicts=verdicts,
        notes=notes,
    )
    if len(path):
        offset = start_offset(view)
        if offset > START_TOLERANCE * max(scene.object_radius, 1e-300):
            view.notes.append(
                f"the recorded path starts {offset:.3g} {units} away from the object's start pose: "
                "the config changed since the run, so the replay may not match the certified escape"
            )
            log.warning(
                "%s: path of cage %r starts %.3g %s from the start pose", results.directory, cage, offset, units
            )
    for note in view.notes:
        log.info("%s at %s: %s", cage, _number(value, units), note)
    return view


def start_offset(view: CageView) -> float:
    """How far the path's first state places any object point from where the start pose does."""
    start, first = view.start, view.path[0]
    turn = quat_angle(start[3:], first[3:] / np.linalg.norm(first[3:]))
    return float(np.linalg.norm(first[:3] - start[:3]) + view.scene.object_radius * turn)


# ----------------------------------------------------------------------------
# The scene document (JSON for the HTML viewer)
# ----------------------------------------------------------------------------
def encode_array(array: np.ndarray, dtype) -> str:
    """Base64 of a little-endian array (``float32`` vertices, ``uint16``/``uint32`` faces)."""
    return base64.b64encode(np.ascontiguousarray(array, dtype=np.dtype(dtype).newbyteorder("<")).tobytes()).decode(
        "ascii"
    )


def decode_array(text: str, dtype, columns: int = 3) -> np.ndarray:
    """Inverse of :func:`encode_array`: ``(n, columns)``."""
    return np.frombuffer(base64.b64decode(text), dtype=np.dtype(dtype).newbyteorder("<")).reshape(-1, columns)


def _bodies(view: CageView):
    """(role, Body) of every body, the object first."""
    yield "object", view.scene.object
    for body in view.scene.effectors:
        yield "effector", body
    for body in view.scene.environment:
        yield "environment", body


def crease_split(vertices: np.ndarray, faces: np.ndarray, angle: float = CREASE_ANGLE) -> tuple[np.ndarray, np.ndarray]:
    """Split vertices along sharp edges, so that per-vertex normals shade boxes flat and spheres smooth.

    Two corners of a vertex stay one vertex when their faces meet across an
    edge at that vertex at less than ``angle``; the positions are unchanged
    (only repeated).

    Parameters
    ----------
    vertices : (n, 3) float
    faces : (m, 3) int
    angle : float
        Crease angle between face normals, radians.

    Returns
    -------
    vertices : (k, 3) float
    faces : (m, 3) int
    """
    import trimesh
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    faces = np.asarray(faces, dtype=np.int64)
    if len(faces) == 0:
        return np.asarray(vertices, dtype=np.float64), faces
    mesh = trimesh.Trimesh(vertices=vertices, faces=faces, process=False)
    smooth = mesh.face_adjacency_angles < angle
    pairs, edges = mesh.face_adjacency[smooth], mesh.face_adjacency_edges[smooth]
    links = []
    for end in (0, 1):  # join the two faces' corners at each end of their shared edge
        vertex = edges[:, end]
        corner_a = pairs[:, 0] * 3 + np.argmax(faces[pairs[:, 0]] == vertex[:, None], axis=1)
        corner_b = pairs[:, 1] * 3 + np.argmax(faces[pairs[:, 1]] == vertex[:, None], axis=1)
        links.append(np.stack([corner_a, corner_b], axis=1))
    links = np.concatenate(links) if links else np.zeros((0, 2), dtype=np.int64)
    corners = 3 * len(faces)
    graph = coo_matrix((np.ones(len(links)), (links[:, 0], links[:, 1])), shape=(corners, corners))
    _, labels = connected_components(graph, directed=False)
    _, first, new_index = np.unique(labels, return_index=True, return_inverse=True)
    positions = np.asarray(vertices, dtype=np.float64)[faces.reshape(-1)]
    return positions[first], new_index.reshape(-1, 3)


def _body_mesh(body, smooth: bool):
    mesh = body.shape.to_trimesh()
    vertices, faces = np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)
    return crease_split(vertices, faces) if smooth else (vertices, faces)


def _framing(view: CageView, meshes: dict) -> dict:
    """Target and radius the camera frames: the object along its path and the effectors (not the environment)."""
    vertices, _ = meshes["object"]
    states = view.path if len(view.path) else view.start[None, :]
    picks = np.unique(np.linspace(0, len(states) - 1, min(len(states), FRAMING_STATES)).round().astype(int))
    points = [vertices @ quat_to_matrix(s[3:] / np.linalg.norm(s[3:])).T + s[:3] for s in states[picks]]
    for role, body in _bodies(view):
        if role == "effector":
            local, _ = meshes[id(body)]
            points.append(local @ body.pose[:3, :3].T + body.pose[:3, 3])
    cloud = np.concatenate(points)
    low, high = cloud.min(axis=0), cloud.max(axis=0)
    radius = 0.5 * float(np.linalg.norm(high - low))
    return {"target": (0.5 * (low + high)).tolist(), "radius": radius if radius > 0 else 1.0}


def scene_document(view: CageView, smooth: bool = True) -> dict:
    """The JSON-able scene the HTML viewer draws.

    Parameters
    ----------
    view : CageView
    smooth : bool
        Split mesh vertices at sharp edges for shading (:func:`crease_split`;
        the vertex positions are unchanged, some repeated).

    Returns
    -------
    document : dict
        ``bodies``: one entry per body (the object first) with ``name``,
        ``role``, ``pose`` (16 floats, row-major; the object's is its start
        pose), ``vertices`` (base64 float32, local frame) and ``faces``
        (base64 uint16 or uint32, per ``index_type``); ``start``: the start
        state; ``path``: the certified states (``[x, y, z, qw, qx, qy, qz]``
        of the centred object, as OMPL and FCL use them); ``radius``: the
        object's bounding radius; ``view``: camera target and radius; and the
        texts of the page (``title``, ``lines``, ``notes``).
    """
    meshes = {}
    bodies = []
    for role, body in _bodies(view):
        vertices, faces = _body_mesh(body, smooth)
        meshes["object" if role == "object" else id(body)] = (vertices, faces)
        index_type = "uint16" if len(vertices) < 65536 else "uint32"
        bodies.append(
            {
                "name": body.name,
                "role": role,
                "pose": np.asarray(body.pose, dtype=np.float64).reshape(-1).tolist(),
                "vertices": encode_array(vertices, "float32"),
                "faces": encode_array(faces, index_type),
                "index_type": index_type,
                # bodies much larger than the object (palms, plates, tables) are drawn see-through
                "see_through": role == "environment"
                or (
                    role == "effector"
                    and body.shape.bounding_center_radius()[1] > SEE_THROUGH_SIZE * view.scene.object_radius
                ),
                "vertex_count": int(len(vertices)),
                "face_count": int(len(faces)),
            }
        )
    units = view.units
    lines = [
        f"{view.cage_type} cage, object {view.object_name!r}, separation {_number(view.separation, units)}",
        view.reason,
        "verdicts here: " + ", ".join(f"{n} {v}" for v, n in sorted(view.verdicts.items())),
    ]
    if view.row is not None:
        row = view.row
        found = row.found_by or "?"
        clearance = row.min_clearance
        lines.append(
            f"certified escape of trial {row.trial} (found by {found}, planner {row.planner}): "
            f"{len(view.path)} states, path length {_number(float(row.path_length or 0.0), units)}"
            + (f", min clearance {_number(float(clearance), units)}" if isinstance(clearance, (int, float)) else "")
        )
    return {
        "format": DOCUMENT_FORMAT,
        "cage": view.cage,
        "type": view.cage_type,
        "object": view.object_name,
        "units": units,
        "separation": view.separation,
        "title": f"{view.cage} at {_number(view.separation, units)}",
        "lines": lines,
        "notes": list(view.notes),
        "bodies": bodies,
        "start": view.start.tolist(),
        "path": view.path.tolist(),
        "radius": float(view.scene.object_radius),
        "colours": {role: "#%02x%02x%02x" % colour[:3] for role, colour in ROLE_COLOURS.items()},
        "view": _framing(view, meshes),
    }


# ----------------------------------------------------------------------------
# GLB
# ----------------------------------------------------------------------------
def _safe_name(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "_", text) or "body"


def trail_points(path: np.ndarray) -> np.ndarray:
    """The centre's positions along a path, without repeats (a pure rotation adds no point).

    Returns
    -------
    points : (m, 3) float
    """
    positions = np.asarray(path, dtype=np.float64).reshape(-1, 7)[:, :3]
    if len(positions) == 0:
        return positions
    keep = np.concatenate([[True], np.linalg.norm(np.diff(positions, axis=0), axis=1) > 0])
    return positions[keep]


def scene_glb(view: CageView) -> bytes:
    """A GLB of the scene: the object at its start, the effectors, the environment and the path of the object's centre.

    Geometries are named ``object:NAME``, ``effector:NAME``,
    ``environment:NAME`` and ``path`` (a line strip through
    :func:`trail_points`, when the centre moves). Coordinates are the
    config's units.

    Returns
    -------
    data : bytes
    """
    import trimesh

    scene = trimesh.Scene()
    for role, body in _bodies(view):
        mesh = body.shape.to_trimesh().copy()
        mesh.visual = trimesh.visual.ColorVisuals(mesh, face_colors=ROLE_COLOURS[role])
        name = f"{role}:{_safe_name(body.name)}"
        scene.add_geometry(mesh, node_name=name, geom_name=name, transform=np.asarray(body.pose, dtype=np.float64))
    points = trail_points(view.path)
    if len(points) >= 2:
        trail = trimesh.load_path(points)
        trail.colors = np.tile(ROLE_COLOURS["path"], (len(trail.entities), 1))
        scene.add_geometry(trail, node_name="path", geom_name="path")
    return scene.export(file_type="glb")
