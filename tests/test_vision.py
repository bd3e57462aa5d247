"""Image input: holes from a top-view picture agree with holes from the mesh."""

import cv2
import numpy as np
import pytest
import trimesh
from conftest import REPO, SCISSORS_SCAN

from cageplan.config import load_config
from cageplan.geometry.silhouette import handle_pair, through_holes, top_view
from cageplan.vision import holes_from_image, render_top_view

PPM = 4000.0  # 0.25 mm pixels


@pytest.mark.parametrize("variant", ["scissors_open", "scissors_closed"])
def test_picture_holes_match_mesh_holes(variant):
    mesh = trimesh.load(REPO / "objects" / f"{variant}.stl")
    image, camera = render_top_view(mesh, PPM)
    from_image = holes_from_image(image, camera, min_area=1e-6)
    from_mesh = through_holes(top_view(mesh.vertices, mesh.faces), min_area=1e-6)
    assert len(from_image) == len(from_mesh) == 3
    assert handle_pair(from_image) == handle_pair(from_mesh)
    for a, b in zip(from_image, from_mesh):
        assert np.linalg.norm(a.ellipse.center - b.ellipse.center) < 0.5 / PPM  # within half a pixel
        # the rasterised outline can sit up to about a pixel off: area within a pixel-wide strip of the perimeter
        perimeter = b.polygon.length
        assert abs(a.area - b.area) < perimeter / PPM


def test_picture_of_the_real_scan_finds_its_two_handle_holes_and_the_slot():
    mesh = trimesh.load(SCISSORS_SCAN)
    holes = holes_from_image(*render_top_view(mesh, PPM), min_area=1e-6)
    assert len(holes) == 3
    assert holes[0].centroid == pytest.approx([-0.0645, -0.0197], abs=5e-4)
    assert holes[1].centroid == pytest.approx([-0.0600, 0.0285], abs=5e-4)


def test_ring_cage_placed_from_a_picture_matches_the_mesh_placement(tmp_path, write_config):
    mesh = trimesh.load(REPO / "objects" / "scissors_open.stl")
    image, camera = render_top_view(mesh, PPM)
    cv2.imwrite(str(tmp_path / "top.png"), 255 - image)  # a dark object on a bright table, as a photo would be
    text = f"""
units: m
objects:
  scissors: {{mesh: {REPO / "objects" / "scissors_open.stl"}}}
cages:
  - {{name: mesh, type: ring, object: scissors, finger: {REPO / "effectors" / "ring_finger.yaml"}, separation: {{values: [0.005]}}}}
  - {{name: picture, type: ring, object: scissors, finger: {REPO / "effectors" / "ring_finger.yaml"}, separation: {{values: [0.005]}},
      top_view_image: {{file: top.png, pixels_per_metre: {PPM}, origin: [{camera.origin[0]}, {camera.origin[1]}]}}}}
"""
    cages = {c.name: c.family for c in load_config(write_config(text)).cages}
    for picture, mesh in zip(cages["picture"].fingers, cages["mesh"].fingers):
        assert np.linalg.norm(picture.xy - mesh.xy) < 0.5 / PPM
    assert cages["picture"].analytic["analytic_escape_lower"] == pytest.approx(
        cages["mesh"].analytic["analytic_escape_lower"], abs=1e-6
    )


def test_unreadable_picture_is_a_config_error(tmp_path, write_config):
    from cageplan.errors import ConfigError

    (tmp_path / "top.png").write_text("not an image")
    text = f"""
units: m
objects:
  scissors: {{mesh: {REPO / "objects" / "scissors_open.stl"}}}
cages:
  - {{name: picture, type: ring, object: scissors, finger: {REPO / "effectors" / "ring_finger.yaml"}, separation: {{values: [0.005]}},
      top_view_image: {{file: top.png, pixels_per_metre: 4000, origin: [0, 0]}}}}
"""
    with pytest.raises(ConfigError) as error:
        load_config(write_config(text))
    assert error.value.problems == [f"cages[0].top_view_image.file: {tmp_path / 'top.png'}: not a readable image"]


def test_holes_command_lists_the_holes_of_a_picture(tmp_path, capsys):
    from cageplan.cli import main

    mesh = trimesh.load(REPO / "objects" / "scissors_closed.stl")
    image, camera = render_top_view(mesh, PPM)
    cv2.imwrite(str(tmp_path / "top.png"), image)
    origin = [str(v) for v in camera.origin]
    assert main(["holes", str(tmp_path / "top.png"), "--pixels-per-metre", str(PPM), "--origin", *origin]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "top.png: 3 through-holes; handle pair [0, 1]"
    centres = [(float(line.split()[2]), float(line.split()[3])) for line in lines[2:4]]
    assert centres[0] == pytest.approx((-0.058, 0.020), abs=2e-4)
    assert centres[1] == pytest.approx((-0.058, -0.020), abs=2e-4)
    assert main(["holes", str(tmp_path / "missing.png"), "--pixels-per-metre", "4000"]) == 2
    assert (
        capsys.readouterr().err
        == f"error: command line: 1 configuration error\n  {tmp_path / 'missing.png'}: image file not found\n"
    )
