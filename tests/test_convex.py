"""CoACD convex pieces: cached, error reported, and the same answers as the mesh."""

import pytest
import trimesh

from cageplan.config import load_config
from cageplan.geometry.decompose import cache_dir, decompose
from cageplan.query import QuerySettings, Verdict, run_query

WASHER = dict(r_min=0.01, r_max=0.02, height=0.01)

CONFIG = """
units: m
objects:
  washer: {{mesh: washer.stl, collision: {collision}}}
cages:
  - name: washer
    object: washer
    object_pose: {{position: [0, 0, 0.005]}}
    environment:
      - {{name: table, primitive: {{type: box, extents: [0.3, 0.3, 0.02]}}, pose: {{position: [0, 0, -0.01]}}}}
    effectors:
      - {{name: finger, primitive: {{type: cylinder, radius: 0.004, height: 0.1}}, pose: {{position: [0, 0, 0.05]}}, direction: [0, 0, 1]}}
      - {{name: palm, primitive: {{type: box, extents: [0.2, 0.2, 0.01]}}, pose: {{position: [0, 0, 0.105]}}}}
    separation: {{values: [0.007, 0.014]}}
"""


@pytest.fixture
def washer_file(tmp_path, monkeypatch):
    monkeypatch.setenv("CAGEPLAN_CACHE", str(tmp_path / "cache"))
    trimesh.creation.annulus(**WASHER).export(tmp_path / "washer.stl")
    return tmp_path / "washer.stl"


def test_decomposition_is_cached_and_reports_its_error(washer_file):
    mesh = trimesh.load(washer_file)
    shape, report = decompose(mesh)
    assert shape.kind == "convex" and report.pieces == len(shape.pieces) >= 3  # a ring needs several pieces
    assert report.max_outside < 1e-4
    assert 0.95 < report.volume_ratio < 1.2
    cached = list(cache_dir().glob("*.npz"))
    assert len(cached) == 1
    again, _ = decompose(mesh)
    assert [p.vertices.tolist() for p in again.pieces] == [p.vertices.tolist() for p in shape.pieces]


@pytest.mark.parametrize("collision", ["mesh", "convex"])
def test_washer_under_a_fingertip_same_answer_as_mesh_or_convex(washer_file, write_config, collision):
    config = load_config(write_config(CONFIG.format(collision=collision)))
    cage = config.cages[0]
    if collision == "convex":
        assert any("convex decomposition" in note for note in config.objects["washer"].notes)
    below = run_query(
        cage.family.scene(0.007), QuerySettings(planner="RRT", time_limit=30.0, max_checks=20_000, seed=3)
    )
    above = run_query(cage.family.scene(0.014), QuerySettings(planner="RRT", time_limit=30.0, max_checks=3_000, seed=3))
    assert below.verdict is Verdict.NO_ESCAPE_FOUND  # fingertip lower than the 10 mm washer
    assert above.verdict is Verdict.ESCAPED
