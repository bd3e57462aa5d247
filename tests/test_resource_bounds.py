"""Inputs that used to exhaust memory or time: big hulls for `pairs`, noise pictures for `holes`."""

import time
import tracemalloc

import cv2
import numpy as np
import pytest
import trimesh

from cageplan.cli import main
from cageplan.errors import GeometryError
from cageplan.geometry import hull
from cageplan.vision import MAX_HOLES, MAX_OBJECTS, TopViewCamera, holes_from_image

# -- element pairs: the dense reference -------------------------------------------
#
# The all-pairs implementation element_pairs had before it became linear:
# every vertex pair for double normals, the (facets x vertices) depth matrix,
# and the (edges x edges) Gauss-map prefilter. Quadratic, but short and
# obviously complete: the candidates-based implementation must agree with it.


def dense_pairs(points, tolerance=1e-9):
    topo = hull.hull_topology(points)
    scale = float(np.ptp(topo.vertices, axis=0).max())
    tol = tolerance * scale
    pairs = dense_vertex_vertex(topo, tolerance) + dense_facet_pairs(topo, tol) + dense_edge_edge(topo, tolerance)
    order = {kind: i for i, kind in enumerate(hull.PAIR_KINDS)}
    pairs.sort(key=lambda p: (order[p.kind], round(p.separation / scale, 9), p.labels[0].element))
    return pairs


def dense_vertex_vertex(topo, tolerance):
    v = topo.vertices
    i, j = np.triu_indices(len(v), 1)
    keep = []
    for a, b in zip(i, j):
        na, nb = topo.neighbours[a], topo.neighbours[b]
        if not len(na) or not len(nb):
            continue
        d = (v[a] - v[b]) / np.linalg.norm(v[a] - v[b])
        to_a = (v[na] - v[a]) / np.linalg.norm(v[na] - v[a], axis=1, keepdims=True)
        to_b = (v[nb] - v[b]) / np.linalg.norm(v[nb] - v[b], axis=1, keepdims=True)
        if (to_a @ d < -tolerance).all() and (to_b @ -d < -tolerance).all():
            keep.append((a, b))
    a, b = (np.array([k[0] for k in keep], dtype=int), np.array([k[1] for k in keep], dtype=int))
    direction = v[b] - v[a]
    first, second = hull._labels(v[a], direction, a[:, None]), hull._labels(v[b], -direction, b[:, None])
    lengths = np.linalg.norm(direction, axis=1)
    return [hull.ElementPair("vertex-vertex", float(lengths[k]), (first[k], second[k])) for k in range(len(keep))]


def dense_facet_pairs(topo, tol):
    v = topo.vertices
    depth = topo.offsets[:, None] - topo.normals @ v.T  # (f, n)
    far = depth.max(axis=1)
    support = [np.where(depth[f] > far[f] - tol)[0] for f in range(len(far))]
    count = np.array([len(s) for s in support])
    nearest = depth.argmax(axis=1)
    pairs = []
    for f in np.where(count == 1)[0]:
        foot = v[nearest[f]] + far[f] * topo.normals[f]
        if hull._inside_polygon(foot, v[topo.facets[f]], topo.normals[f], tol * far[f]):
            first = hull._labels(v[nearest[f]][None], topo.normals[f][None], [(nearest[f],)])
            second = hull._labels(foot[None], -topo.normals[f][None], [tuple(topo.facets[f])])
            pairs.append(hull.ElementPair("vertex-face", float(far[f]), (first[0], second[0])))
    ptr = np.concatenate([[0], np.cumsum(count)])
    flat = np.concatenate(support)
    supports = hull._Supports(far, nearest, count, ptr, flat, ptr, flat)
    return pairs + hull._degenerate_facet_pairs(topo, np.where(count > 1)[0], supports, tol)


def dense_edge_edge(topo, tolerance):
    if len(topo.edges) < 2:
        return []
    n1, n2 = topo.normals[topo.edge_facets[:, 0]], topo.normals[topo.edge_facets[:, 1]]
    middle = (n1 + n2) / np.linalg.norm(n1 + n2, axis=1, keepdims=True)
    half = 0.5 * np.arccos(np.clip(np.einsum("ij,ij->i", n1, n2), -1.0, 1.0))
    apart = np.arccos(np.clip(-(middle @ middle.T), -1.0, 1.0))
    i, j = np.nonzero(np.triu(apart <= half[:, None] + half[None, :] + 1e-9, 1))
    return hull._edge_edge_block(topo, i, j, tolerance)


def assert_same_pairs(got, want):
    assert [(p.kind, [label.element for label in p.labels]) for p in got] == [
        (p.kind, [label.element for label in p.labels]) for p in want
    ]
    for p, q in zip(got, want):
        assert p.separation == pytest.approx(q.separation, rel=1e-12, abs=1e-15)
        for a, b in zip(p.labels, q.labels):
            assert a.frame == pytest.approx(b.frame, abs=1e-12)


def random_hulls():
    rng = np.random.default_rng(11)
    sphere = rng.normal(size=(400, 3))
    sphere /= np.linalg.norm(sphere, axis=1, keepdims=True)
    faces = rng.uniform(-1, 1, size=(300, 3))  # points on a box's faces, 1e-9 off: merged facets with inner vertices
    axis = rng.integers(0, 3, len(faces))
    faces[np.arange(len(faces)), axis] = np.sign(faces[np.arange(len(faces)), axis])
    return {
        "normal": rng.normal(size=(300, 3)) * [1.0, 0.6, 0.3],
        "cube": rng.uniform(-1, 1, size=(400, 3)),
        "ellipsoid": sphere * [1.3, 1.0, 0.7],
        "grid": np.round(rng.normal(size=(150, 3)) * 3) / 3,  # exact ties and parallel facets
        "box-faces": faces + rng.normal(scale=1e-9, size=faces.shape),
        "cylinder": trimesh.creation.cylinder(radius=0.05, height=0.12, sections=90).vertices,
        "cone": trimesh.creation.cone(radius=0.05, height=0.12, sections=70).vertices,
        "icosphere": trimesh.creation.icosphere(subdivisions=2).vertices,  # centrally symmetric: arcs on arcs
    }


HULLS = random_hulls()


@pytest.mark.parametrize("name", list(HULLS))
def test_pairs_agree_with_the_dense_all_pairs_reference(name):
    assert_same_pairs(hull.element_pairs(HULLS[name]), dense_pairs(HULLS[name]))


@pytest.mark.parametrize("name", ["normal", "box-faces", "cylinder", "icosphere"])
def test_blocked_paths_give_the_same_pairs(name, monkeypatch):
    want = hull.element_pairs(HULLS[name])
    monkeypatch.setattr(hull, "CHUNK_ENTRIES", 7)  # every vectorised step in blocks of a few entries
    monkeypatch.setattr(hull, "CORNER_PRODUCT", 0)  # every facet corner through the sector search
    assert_same_pairs(hull.element_pairs(HULLS[name]), want)


def test_pairs_memory_grows_linearly_not_quadratically():
    # 2562 hull vertices: the dense version held 3.3 million vertex pairs (1.1 GB peak RSS)
    points = trimesh.creation.icosphere(subdivisions=4).vertices
    tracemalloc.start()
    try:
        pairs = hull.element_pairs(points)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 64 * 2**20, f"{peak / 2**20:.1f} MiB"
    kinds = {kind: sum(p.kind == kind for p in pairs) for kind in hull.PAIR_KINDS}
    assert kinds == {"vertex-vertex": 1281, "vertex-face": 0, "edge-edge": 0, "edge-face": 0, "face-face": 2560}


# -- holes: noise pictures ----------------------------------------------------------

PPM = 4000.0
CAMERA = TopViewCamera(PPM, np.array([0.0, 0.0]))
QUESTION = "is it a top view of one object on a plain background?"


def noise_image():
    return np.random.default_rng(0).integers(0, 256, size=(300, 400), dtype=np.uint8)


def test_a_noise_picture_is_refused_quickly():
    began = time.perf_counter()
    with pytest.raises(GeometryError) as error:
        holes_from_image(noise_image(), CAMERA)
    assert time.perf_counter() - began < 5.0  # was more than ten minutes
    assert str(error.value) == f"image has 3984 candidate holes of at least 4 pixels (limit {MAX_HOLES}): {QUESTION}"


def test_the_hole_floor_follows_min_area():
    # 1 mm^2 at 4000 px/m is 16 px: fewer candidates, still far too many
    with pytest.raises(GeometryError) as error:
        holes_from_image(noise_image(), CAMERA, min_area=1e-6)
    assert str(error.value) == f"image has 1187 candidate holes of at least 16 pixels (limit {MAX_HOLES}): {QUESTION}"


def test_noise_under_the_limits_gives_a_bounded_result_quickly():
    # 5 mm^2 (80 px): under 200 candidates, which are processed
    began = time.perf_counter()
    holes = holes_from_image(noise_image(), CAMERA, min_area=5e-6)
    assert time.perf_counter() - began < 10.0
    assert 0 < len(holes) <= MAX_HOLES
    assert min(h.area for h in holes) >= 5e-6


def test_too_many_objects_are_refused():
    image = np.zeros((300, 400), dtype=np.uint8)
    for k in range(150):  # 150 separate 3 x 3 squares on a 15-pixel grid
        row, col = divmod(k, 25)
        image[5 + 15 * row : 8 + 15 * row, 5 + 15 * col : 8 + 15 * col] = 255
    with pytest.raises(GeometryError) as error:
        holes_from_image(image, CAMERA)
    assert str(error.value) == f"image has 150 candidate objects of at least 4 pixels (limit {MAX_OBJECTS}): {QUESTION}"


def test_specks_are_ignored_and_real_holes_kept():
    image = np.zeros((300, 400), dtype=np.uint8)
    image[50:250, 50:350] = 255
    image[100:140, 100:160] = 0  # a real hole, 40 x 60 pixels
    image[160:240:4, 60:340:4] = 0  # 1400 one-pixel specks: over the hole limit if they counted
    speck_free = image.copy()
    speck_free[160:240, 60:340] = 255
    holes = holes_from_image(image, CAMERA)
    assert len(holes) == 1
    assert holes[0].area == pytest.approx(holes_from_image(speck_free, CAMERA)[0].area)
    assert holes[0].area == pytest.approx(40 * 60 / PPM**2, rel=0.05)


def test_holes_command_on_a_noise_picture_fails_with_the_reason(tmp_path, capsys):
    cv2.imwrite(str(tmp_path / "noise.png"), noise_image())
    code = main(["holes", str(tmp_path / "noise.png"), "--pixels-per-metre", str(PPM)])
    err = capsys.readouterr().err
    assert code == 2
    assert err == (
        "error: command line: 1 configuration error\n"
        f"  {tmp_path / 'noise.png'}: image has 1187 candidate holes of at least 16 pixels (limit {MAX_HOLES}): {QUESTION}\n"
    )
    assert "Traceback" not in err
