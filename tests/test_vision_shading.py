"""A piston's two ends told apart by shading; placements dropped when their margin is below what the picture shows."""

import numpy as np
import pytest
import shapely
from data.vision_sets import workpiece, workpiece_camera, workpiece_set

from cageplan.analytic.four_pin import FourPinGripper, caged_opening_max, rank_placements
from cageplan.geometry.silhouette import top_view
from cageplan.vision.contour import object_mask
from cageplan.vision.four_pin import place_from_image, placement_grid, placement_offsets, to_table
from cageplan.vision.pose import estimate_pose, outline_deviation, settle_end_for_end, yaw_error
from cageplan.vision.render import Light, UniformPaint, render
from cageplan.vision.shading import shading_fit


def turned(pose, x, y, yaw):
    """(x, y, yaw) of the same resting pose turned by 180 degrees about its footprint's centroid."""
    c, s = np.cos(np.radians(yaw)), np.sin(np.radians(yaw))
    centroid = np.array([[c, -s], [s, c]]) @ np.asarray(pose.footprint.centroid.coords[0])
    return x + 2 * centroid[0], y + 2 * centroid[1], yaw + 180.0


@pytest.mark.parametrize("light", [[0.4, -0.3, 1.0], [-0.6, 0.2, 0.5], [0.0, 0.0, 1.0]])
def test_the_right_end_of_a_piston_explains_its_shading_under_any_light(light):
    mesh, poses = workpiece("piston")
    side = poses[0]
    camera = workpiece_camera("piston", 320)
    x, y, yaw = 0.012, -0.008, 37.0
    image = render(
        mesh, side.world_transform(x, y, yaw), camera, light=Light(np.array(light)), samples=2, blur=0.6, noise=2.0
    ).image
    mask = object_mask(image).mask
    right = shading_fit(mesh, side.world_transform(x, y, yaw), camera, image, mask)
    wrong = shading_fit(mesh, side.world_transform(*turned(side, x, y, yaw)), camera, image, mask)
    assert right.pixels > 5000
    # the light is fitted, not known: the right end leaves a few per cent of the grey levels' variance
    assert right.unexplained < 0.05 and wrong.unexplained > 0.1
    # and the fitted light points where the picture's light came from
    assert right.light @ np.array(light) / (np.linalg.norm(right.light) * np.linalg.norm(light)) > 0.9


def bench_sample(name, index, width):
    """Picture ``index`` of the bench's set (seed 404)."""
    for k, sample in enumerate(workpiece_set(name, index + 1, seed=404, width=width)):
        if k == index:
            return sample


def test_a_piston_the_silhouette_turns_end_for_end_is_set_right_by_its_shading():
    mesh, poses = workpiece("piston")
    sample = bench_sample("piston", 12, 320)  # the bench's picture 12: the wrong end fits the outline better
    estimate = estimate_pose(mesh, sample.image, sample.camera, poses=poses)
    record = estimate.end_for_end
    assert record.flipped
    assert record.silhouette[1] > record.silhouette[0]  # the right end's outline residual is the larger
    assert record.shading[1] < 0.1 * record.shading[0]
    best = estimate.best
    assert np.hypot(best.x - sample.x, best.y - sample.y) < 1e-3
    assert yaw_error(best.yaw_deg, sample.yaw_deg, poses[0]) < 2.0
    assert yaw_error(record.turned.yaw_deg, sample.yaw_deg, poses[0]) > 178.0  # what the silhouette had said


def test_a_right_end_is_kept():
    mesh, poses = workpiece("piston")
    side = poses[0]
    camera = workpiece_camera("piston", 320)
    image = render(mesh, side.world_transform(-0.01, 0.02, -120.0), camera, samples=2, blur=0.6, noise=2.0).image
    mask = object_mask(image).mask
    fit = estimate_pose(mesh, image, camera, poses=poses, mask=mask).best
    chosen, record = settle_end_for_end(mesh, fit, camera, image, mask, 0.0)
    assert chosen is fit and not record.flipped
    assert yaw_error(record.turned.yaw_deg, fit.yaw_deg, side) == pytest.approx(180.0, abs=2.0)


def test_the_outline_deviation_is_a_pixel_for_a_good_fit_and_the_size_of_a_mask_s_error():
    import cv2

    mesh, poses = workpiece("hex_nut")
    camera = workpiece_camera("hex_nut")
    image = render(mesh, poses[0].world_transform(0.004, -0.003, 11.0), camera, paint=UniformPaint(), samples=2).image
    estimate = estimate_pose(mesh, image, camera, poses=poses)
    good = outline_deviation(mesh, estimate.best, camera, estimate.mask)
    assert 0.0 < good <= 1.5  # two pixel masks of one outline: about a pixel apart at most
    rows, cols = np.nonzero(estimate.mask)
    top, bottom = int(rows.min()), int(rows.max())
    column = int(np.median(cols[rows == top]))
    # a 6-pixel bump on the outline (a speck joined to the object), and a 10-pixel bite out of it (a part the
    # mask misses, which can pull a fit into the gap): each is its size
    bumped = estimate.mask.astype(np.uint8)
    cv2.circle(bumped, (column, top), 6, 1, -1)
    bitten = estimate.mask.astype(np.uint8)
    cv2.circle(bitten, (column, top), 10, 0, -1)
    assert outline_deviation(mesh, estimate.best, camera, bumped.astype(bool)) == pytest.approx(6.0, abs=1.5)
    assert outline_deviation(mesh, estimate.best, camera, bitten.astype(bool)) == pytest.approx(10.0, abs=1.5)
    # a 4-pixel crack across the nut where the shading matches the table, and the bore marked as object: no pin
    # stands there, and neither counts (the closing leaves the crack's two mouths on the outline a pixel dented)
    cracked = estimate.mask.copy()
    middle = (top + bottom) // 2
    cracked[middle - 2 : middle + 2] = False
    filled = estimate.mask.astype(np.uint8)
    contours, _ = cv2.findContours(filled, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    cv2.drawContours(filled, contours, -1, 1, cv2.FILLED)
    for damaged in (cracked, filled.astype(bool)):
        assert outline_deviation(mesh, estimate.best, camera, damaged) <= 2.5


def test_placements_with_a_margin_below_the_picture_s_are_dropped_and_would_have_put_pins_inside():
    mesh, poses = workpiece("piston")
    sample = bench_sample("piston", 2, 320)  # the bench's picture 2: a standing piston, a disc 90 pixels across
    assert sample.pose_index == 1
    estimate = estimate_pose(mesh, sample.image, sample.camera, poses=poses)
    opening = 0.9 * caged_opening_max(poses[1].width, 0.003)
    gripper = FourPinGripper(0.003, opening, opening)
    result = place_from_image(mesh, sample.image, sample.camera, gripper, poses=poses, estimate=estimate)
    pixel = sample.camera.metres_per_pixel([sample.x, sample.y, 0.035])
    assert result.required_margin >= 0.999 * pixel and result.dropped > 0 and result.placements
    assert all(p.placement.margin >= result.required_margin for p in result.placements)
    world = mesh.vertices @ sample.transform[:3, :3].T + sample.transform[:3, 3]
    truth = top_view(world, mesh.faces)

    def inside(placed) -> bool:
        return min(truth.distance(shapely.Point(p)) for p in placed.pins) <= gripper.pin_radius

    assert not any(inside(p) for p in result.placements)
    # every placement the analysis ranks, margins of hundredths of a millimetre included: some pins land inside
    grid = placement_grid(np.linspace(0.0, 180.0, 20, endpoint=False), placement_offsets(gripper, 20))
    ranked = rank_placements(poses[1].hull, poses[1].width, gripper, grid)
    assert min(p.margin for p in ranked) < 1e-4
    assert any(inside(to_table(estimate, p, gripper, sample.camera)) for p in ranked)
