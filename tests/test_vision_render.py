"""The ray-traced test pictures agree with the exact silhouettes and carry true depths."""

import numpy as np
import pytest
import trimesh
from conftest import REPO

from cageplan.geometry.silhouette import handle_pair, through_holes, top_view
from cageplan.vision import object_mask
from cageplan.vision.camera import PinholeCamera, intrinsic_matrix
from cageplan.vision.contour import holes_from_image
from cageplan.vision.render import HandlePaint, Light, Table, TableTexture, UniformPaint, render, render_top_view

PPM = 2000.0  # 0.5 mm pixels


@pytest.fixture(scope="module")
def scissors():
    return trimesh.load(REPO / "objects" / "scissors_open.stl")


def orthographic_like(camera_top, shape, height: float = 100.0) -> PinholeCamera:
    """A pinhole camera far above the table whose pixels match an orthographic TopViewCamera's."""
    # a TopViewCamera pixel (i, j) has its centre at origin + ((i + 0.5), -(j + 0.5)) / ppm
    x0, y0 = camera_top.origin + np.array([0.5, -0.5]) / camera_top.pixels_per_metre
    focal = camera_top.pixels_per_metre * (height - 0.004)  # the scale at the scissors' mid-height
    size = (shape[1], shape[0])
    pose = PinholeCamera.looking_down(focal, size, [x0, y0, height]).pose
    return PinholeCamera(intrinsic_matrix(focal, focal, 0.0, 0.0), size, pose)


def test_the_ray_traced_silhouette_is_the_exact_one(scissors):
    import cv2
    import shapely

    exact_image, top = render_top_view(scissors, PPM)
    camera = orthographic_like(top, exact_image.shape)
    rendering = render(scissors, np.eye(4), camera, samples=4)
    silhouette = top_view(scissors.vertices, scissors.faces)
    # 16 rays a pixel measure the area to a fraction of a pixel per boundary pixel
    assert rendering.coverage.sum() / PPM**2 == pytest.approx(silhouette.area, rel=1e-3)
    traced = rendering.object_mask
    drawn = exact_image > 127
    differ = np.argwhere(traced != drawn)
    assert 0 < len(differ) < 0.6 * silhouette.length * PPM  # fillPoly's inclusive edges: about half a pixel
    centres = top.to_table(differ[:, ::-1] + 0.5)
    boundary = silhouette.boundary
    distance = np.array([boundary.distance(shapely.Point(p)) for p in centres[::7]])
    assert distance.max() <= 1.0 / PPM  # every pixel that differs sits on the outline
    # the hole finder reads the traced picture as it reads the exact one
    holes = holes_from_image(cv2.cvtColor((traced * 255).astype(np.uint8), cv2.COLOR_GRAY2BGR), top, 1e-6)
    exact = through_holes(silhouette, min_area=1e-6)
    assert handle_pair(holes) == handle_pair(exact)
    for a, b in zip(holes, exact):
        assert np.linalg.norm(a.ellipse.center - b.ellipse.center) < 0.5 / PPM


def test_depth_is_the_distance_along_the_optical_axis(scissors):
    camera = PinholeCamera.looking_down(500.0, (160, 120), [-0.02, 0.0, 0.4])
    rendering = render(scissors, np.eye(4), camera)
    table = rendering.coverage == 0
    assert rendering.depth[table] == pytest.approx(0.4, abs=1e-12)
    # the handle rings' tops are 6 mm up, the pivot boss's 8 mm
    tops = rendering.depth[rendering.coverage == 1]
    assert tops.min() == pytest.approx(0.392, abs=1e-9)
    assert np.any(np.abs(tops - 0.394) < 1e-9)


def test_shading_follows_lambert(scissors):
    camera = PinholeCamera.looking_down(500.0, (160, 120), [-0.02, 0.0, 0.4])
    table = Table(colour=np.array([0.2, 0.4, 0.6]))
    for elevation in (90.0, 30.0):
        light = Light(np.array([np.cos(np.radians(elevation)), 0.0, np.sin(np.radians(elevation))]), 0.3, 0.6)
        image = render(scissors, np.eye(4), camera, table=table, light=light).image
        expected = np.array([0.6, 0.4, 0.2]) * (0.3 + 0.6 * np.sin(np.radians(elevation))) * 255  # BGR
        assert image[2, 2] == pytest.approx(np.round(expected), abs=0.5)


def test_the_object_mask_finds_the_rendered_object_to_a_fraction_of_a_pixel(scissors):
    import cv2

    camera = PinholeCamera.looking_down(600.0, (320, 240), [-0.01, 0.0, 0.45])
    rng = np.random.default_rng(7)
    paint = HandlePaint(
        np.array([0.7, 0.7, 0.73]),
        np.array([[0.05, 0.08, 0.35]]),
        np.array([[-0.053, 0.032], [-0.053, -0.032]]),
        np.array([0.026, 0.023]),
    )
    for table in (Table(), Table(colour=np.array([0.62, 0.48, 0.3]), texture=TableTexture.WOOD, contrast=0.1)):
        rendering = render(
            scissors, np.eye(4), camera, table=table, paint=paint, samples=2, blur=0.7, noise=2.0, rng=rng
        )
        found = object_mask(rendering.image)
        truth = rendering.object_mask
        contours, _ = cv2.findContours(truth.astype(np.uint8), cv2.RETR_LIST, cv2.CHAIN_APPROX_NONE)
        perimeter = sum(cv2.arcLength(c, True) for c in contours)
        assert (found.mask ^ truth).sum() < 0.35 * perimeter  # a third of a pixel along the outline


def test_uniform_paint_is_uniform_and_handle_paint_paints_the_handles_only():
    points = np.array([[0.0, 0.0, 0.0], [-0.05, 0.03, 0.003], [0.05, 0.0, 0.001]])
    assert UniformPaint(np.array([0.1, 0.2, 0.3])).albedo(points) == pytest.approx(np.tile([0.1, 0.2, 0.3], (3, 1)))
    paint = HandlePaint(
        np.array([0.7, 0.7, 0.7]),
        np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
        np.array([[-0.05, 0.03]]),
        np.array([0.01]),
        stripe=0.004,
        angle_deg=0.0,
    )
    colours = paint.albedo(points)
    assert colours[0] == pytest.approx([0.7, 0.7, 0.7]) and colours[2] == pytest.approx([0.7, 0.7, 0.7])
    # x = -0.05 lies in stripe floor(-0.05 / 0.004) = -13, an odd stripe: the second colour
    assert colours[1] == pytest.approx([0.0, 0.0, 1.0])
    assert paint.decorated
