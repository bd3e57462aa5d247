"""Bad mesh files: flat, non-finite or not files at all, with exact messages from load_mesh, the config and the CLI."""

import re
import textwrap

import numpy as np
import pytest
import trimesh

from cageplan.cli import main
from cageplan.config import load_config
from cageplan.errors import ConfigError, GeometryError
from cageplan.geometry.meshes import FLAT_FRACTION, load_mesh

CONFIG = """
units: m
planner: {time_limit: 0.2, trials: 1}
objects:
  part: {mesh: MESH}
cages:
  - name: pins
    object: part
    object_pose: {position: [0, 0, 0.02]}
    effectors:
      - {name: pin1, primitive: {type: cylinder, radius: 0.005, height: 0.06}, pose: {position: [0, 0, 0.03]}, direction: [1, 0, 0]}
      - {name: pin2, primitive: {type: cylinder, radius: 0.005, height: 0.06}, pose: {position: [0, 0, 0.03]}, direction: [-1, 0, 0]}
    separation: {start: 0.03, stop: 0.04, step: 0.01}
"""


def write_mesh(path, vertices, faces):
    trimesh.Trimesh(np.asarray(vertices, dtype=float), np.asarray(faces), process=False).export(path)
    return path


def single_triangle(tmp_path):
    return write_mesh(tmp_path / "triangle.stl", [[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])


def flat_closed_sheet(tmp_path):
    """A 2 x 1 rectangle, both sides: closed (every edge twice) and flat."""
    vertices = [[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]]
    return write_mesh(tmp_path / "sheet.stl", vertices, [[0, 1, 2], [0, 2, 3], [0, 2, 1], [0, 3, 2]])


def squashed_box(tmp_path):
    """A box pressed to zero height: closed and coplanar; its side faces become degenerate."""
    box = trimesh.creation.box(extents=[2.0, 1.0, 1.0])
    box.vertices[:, 2] = 0.0
    return write_mesh(tmp_path / "squashed.stl", box.vertices, box.faces)


def icosphere_with(tmp_path, name, value):
    sphere = trimesh.creation.icosphere(subdivisions=1)
    vertices = sphere.vertices.copy()
    vertices[3] = value
    return write_mesh(tmp_path / name, vertices, sphere.faces)


def config_problems(tmp_path, mesh_path):
    path = tmp_path / "config.yaml"
    path.write_text(textwrap.dedent(CONFIG).replace("MESH", str(mesh_path)))
    with pytest.raises(ConfigError) as error:
        load_config(path)
    return error.value.problems


def geometry_message(path):
    with pytest.raises(GeometryError) as error:
        load_mesh(path)
    return str(error.value)


# -- zero thickness --------------------------------------------------------------


@pytest.mark.parametrize(
    "make, extent",
    [(single_triangle, "1.41421"), (flat_closed_sheet, "2"), (squashed_box, "2")],
    ids=["single-triangle", "flat-closed", "squashed-box"],
)
def test_flat_meshes_are_refused_with_their_thickness_and_normal(tmp_path, make, extent):
    path = make(tmp_path)
    problem = (
        f"mesh is flat (zero volume): its thickness is 0 along (0, 0, 1), its largest extent {extent}; expected a solid"
    )
    assert geometry_message(path) == f"{path}: {problem}"
    assert config_problems(tmp_path, path) == [f"objects.part.mesh: {problem}: {path}"]


def test_a_tilted_coplanar_mesh_is_flat_along_its_plane_normal(tmp_path):
    # an icosphere pressed into the plane z = 2x: closed, coplanar, not axis-aligned
    sphere = trimesh.creation.icosphere(subdivisions=1)
    vertices = sphere.vertices.copy()
    vertices[:, 2] = 2.0 * vertices[:, 0]
    path = write_mesh(tmp_path / "tilted.ply", vertices, sphere.faces)
    message = geometry_message(path)
    match = re.fullmatch(
        re.escape(f"{path}: mesh is flat (zero volume): its thickness is ")
        + r"(\S+)"
        + re.escape(" along (0.894, 0, -0.447), its largest extent ")
        + r"(\S+)"
        + re.escape("; expected a solid"),
        message,
    )
    assert match, message
    thickness, extent = float(match.group(1)), float(match.group(2))
    assert thickness <= FLAT_FRACTION * extent  # float32 rounding of the file, not a real thickness
    assert extent == pytest.approx(np.ptp(vertices @ np.array([1, 0, 2]) / np.sqrt(5)), rel=1e-3)


def test_a_thin_solid_is_not_flat(tmp_path):
    # a 1 m x 1 m x 0.1 mm sheet: thickness / size = 1e-4, far above the flat fraction
    path = tmp_path / "sheet.stl"
    trimesh.creation.box(extents=[1.0, 1.0, 1e-4]).export(path)
    mesh, report = load_mesh(path)
    assert report.watertight and mesh.volume == pytest.approx(1e-4)


def test_pairs_command_refuses_a_flat_mesh(tmp_path, capsys):
    path = single_triangle(tmp_path)
    assert main(["pairs", str(path)]) == 2
    err = capsys.readouterr().err
    assert err == (
        "error: command line: 1 configuration error\n"
        f"  {path}: mesh is flat (zero volume): its thickness is 0 along (0, 0, 1), its largest extent 1.41421; expected a solid\n"
    )


# -- non-finite vertices -----------------------------------------------------------


@pytest.mark.parametrize("suffix", ["obj", "ply"])
def test_a_nan_vertex_is_named_by_its_index_in_indexed_formats(tmp_path, suffix):
    path = icosphere_with(tmp_path, f"nan.{suffix}", [np.nan, 0.0, 0.0])
    problem = "mesh has 1 non-finite vertex (NaN or inf), e.g. vertex 3 = [nan, 0, 0]"
    assert geometry_message(path) == f"{path}: {problem}"
    assert config_problems(tmp_path, path) == [f"objects.part.mesh: {problem}: {path}"]


def test_a_nan_vertex_in_an_stl_is_counted_once_and_named_by_a_face(tmp_path):
    # STL stores each face's corners: the one bad vertex appears in all five faces around it
    path = icosphere_with(tmp_path, "nan.stl", [np.nan, 0.0, 0.0])
    assert geometry_message(path) == f"{path}: mesh has 1 non-finite vertex (NaN or inf), e.g. [nan, 0, 0] in face 40"


def test_infinite_vertices(tmp_path):
    sphere = trimesh.creation.icosphere(subdivisions=1)
    vertices = sphere.vertices.copy()
    vertices[5] = [0.0, np.inf, 0.0]
    vertices[7] = [-np.inf, 0.0, 1.0]
    path = write_mesh(tmp_path / "inf.obj", vertices, sphere.faces)
    assert geometry_message(path) == f"{path}: mesh has 2 non-finite vertices (NaN or inf), e.g. vertex 5 = [0, inf, 0]"


def test_a_scale_that_overflows_the_coordinates_is_refused(tmp_path):
    box = trimesh.creation.box(extents=[1.0, 1.0, 1.0])
    path = write_mesh(tmp_path / "huge.obj", box.vertices * 1e300, box.faces)
    with pytest.raises(GeometryError) as error:
        load_mesh(path, scale=1e10)
    assert str(error.value) == f"{path}: vertex coordinates overflow when scaled by 1e+10"


def test_pairs_command_refuses_a_nan_vertex(tmp_path, capsys):
    path = icosphere_with(tmp_path, "nan.obj", [np.nan, 0.0, 0.0])
    assert main(["pairs", str(path)]) == 2
    assert capsys.readouterr().err == (
        "error: command line: 1 configuration error\n"
        f"  {path}: mesh has 1 non-finite vertex (NaN or inf), e.g. vertex 3 = [nan, 0, 0]\n"
    )


# -- not a file ------------------------------------------------------------------


def test_a_directory_is_not_a_mesh(tmp_path, capsys):
    path = tmp_path / "part.stl"
    path.mkdir()
    assert geometry_message(path) == f"{path}: is a directory, expected a mesh file"
    assert config_problems(tmp_path, path) == [f"objects.part.mesh: is a directory, expected a mesh file: {path}"]
    assert main(["pairs", str(path)]) == 2
    assert capsys.readouterr().err == (
        f"error: command line: 1 configuration error\n  {path}: is a directory, expected a mesh file\n"
    )


def test_a_missing_file_is_still_reported_as_missing(tmp_path):
    assert geometry_message(tmp_path / "none.stl") == f"{tmp_path / 'none.stl'}: mesh file not found"


def test_good_meshes_still_load(tmp_path):
    path = tmp_path / "box.stl"
    trimesh.creation.box(extents=[0.3, 0.2, 0.1]).export(path)
    mesh, report = load_mesh(path, scale=2.0)
    assert report.watertight and report.faces == 12
    assert np.ptp(mesh.vertices, axis=0) == pytest.approx([0.6, 0.4, 0.2])
