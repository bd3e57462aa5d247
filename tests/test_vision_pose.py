"""Workpiece pose from one picture: resting poses, position and yaw on small fixed sets, exact refusals."""

import numpy as np
import pytest
from data.vision_sets import workpiece, workpiece_camera, workpiece_set

from cageplan.errors import GeometryError
from cageplan.vision.pose import estimate_pose, symmetry_order, yaw_error
from cageplan.vision.render import Table, UniformPaint, render


def test_the_hex_nut_rests_flat_on_a_flat_side_or_on_a_bevel():
    _, poses = workpiece("hex_nut")
    assert [len(p.members) for p in poses] == [2, 6, 6]  # both faces; six flats; six bevels
    assert sum(p.probability for p in poses) == pytest.approx(1.0)
    assert [p.symmetry for p in poses] == [6, 2, 2]
    # heights: 8 mm thick; 17 mm across flats; 16.63 mm across the bevels (corners cut 1.5 mm)
    assert [p.height for p in poses] == pytest.approx([0.008, 2 * (0.017 / np.sqrt(3) - 0.0015), 0.017], abs=1e-6)
    for pose in poses:  # canonical frame: centre of mass over the origin, the narrowest direction along y
        assert pose.width == pytest.approx(np.ptp(pose.hull[:, 1]), abs=1e-9)
        assert pose.footprint.centroid.x == pytest.approx(0.0, abs=1e-9)


def test_the_piston_lies_on_its_side_or_stands_and_standing_either_way_looks_the_same():
    _, poses = workpiece("piston")
    assert len(poses) == 2
    side, standing = poses
    assert len(side.members) == 296 and side.symmetry == 1  # the ring grooves tell the crown from the skirt
    assert len(standing.members) == 2 and standing.symmetry == 0  # on its skirt or on its crown: a disc
    assert side.height == pytest.approx(0.08, abs=1e-4) and standing.height == pytest.approx(0.07, abs=1e-9)


def test_symmetry_orders_of_simple_outlines():
    import shapely

    square = shapely.Polygon([(0, 0), (2, 0), (2, 2), (0, 2)])
    rectangle = shapely.Polygon([(0, 0), (3, 0), (3, 1), (0, 1)])
    triangle = shapely.Polygon([(0, 0), (1, 0), (0.5, np.sqrt(3) / 2)])
    kite = shapely.Polygon([(0, 0), (2, 1), (0, 3), (-2, 1)])
    assert [symmetry_order(p) for p in (square, rectangle, triangle, kite)] == [4, 2, 3, 1]
    assert symmetry_order(shapely.Point(0, 0).buffer(1.0, 128)) == 0


def assert_recovered(sample, estimate, position=1e-3, yaw=2.0):
    best = estimate.best
    _, poses = workpiece(sample.name)
    assert best.pose.index == sample.pose_index
    assert np.hypot(best.x - sample.x, best.y - sample.y) < position
    assert yaw_error(best.yaw_deg, sample.yaw_deg, poses[sample.pose_index]) < yaw


def test_hex_nut_poses_are_recovered_to_a_tenth_of_a_millimetre_and_half_a_degree():
    mesh, poses = workpiece("hex_nut")
    samples = list(workpiece_set("hex_nut", 3, seed=11))
    kinds = {s.pose_index for s in samples}
    assert 0 in kinds and len(kinds) >= 2  # flat and on its side: the set can fail either way
    for sample in samples:
        estimate = estimate_pose(mesh, sample.image, sample.camera, poses=poses)
        assert_recovered(sample, estimate, position=1e-4, yaw=0.5)


def test_piston_poses_are_recovered_from_small_pictures():
    mesh, poses = workpiece("piston")
    for sample in workpiece_set("piston", 2, seed=5, width=320):
        estimate = estimate_pose(mesh, sample.image, sample.camera, poses=poses)
        assert_recovered(sample, estimate, position=5e-4, yaw=1.0)


def test_a_distorted_lens_is_undistorted_before_the_fit():
    from cageplan.vision.camera import PinholeCamera

    mesh, poses = workpiece("hex_nut")
    ideal = workpiece_camera("hex_nut")
    camera = PinholeCamera(ideal.matrix, ideal.image_size, ideal.pose, np.array([-0.35, 0.12, 0.0, 0.0, 0.0]))
    truth = poses[0].world_transform(0.036, -0.024, 17.0)  # near a corner, where the lens bends most
    image = render(mesh, truth, camera, samples=2, blur=0.6, noise=1.5).image
    best = estimate_pose(mesh, image, camera, poses=poses).best
    assert np.hypot(best.x - 0.036, best.y + 0.024) < 1e-4
    assert yaw_error(best.yaw_deg, 17.0, poses[0]) < 0.5
    # without the undistortion the same picture puts the nut a millimetre off
    naive = estimate_pose(mesh, image, ideal, poses=poses).best
    assert np.hypot(naive.x - 0.036, naive.y + 0.024) > 0.8e-3


def test_a_picture_of_the_table_alone_has_no_object():
    mesh, poses = workpiece("hex_nut")
    camera = workpiece_camera("hex_nut")
    far = poses[0].world_transform(5.0, 5.0, 0.0)  # far out of view
    image = render(mesh, far, camera, noise=2.0).image
    with pytest.raises(GeometryError) as error:
        estimate_pose(mesh, image, camera, poses=poses)
    assert (
        str(error.value) == "no object found in the image (no pixel differs from the table colour by more than 6 sigma)"
    )


def test_two_nuts_are_several_candidate_objects():
    import trimesh

    mesh, poses = workpiece("hex_nut")
    camera = workpiece_camera("hex_nut")
    pair = trimesh.util.concatenate(
        [mesh.copy().apply_translation([-0.02, 0, 0]), mesh.copy().apply_translation([0.02, 0, 0])]
    )
    image = render(pair, np.eye(4), camera, table=Table(), paint=UniformPaint()).image
    with pytest.raises(GeometryError) as error:
        estimate_pose(mesh, image, camera, poses=poses)
    assert str(error.value) == (
        "image has 2 candidate objects (areas 9014, 8951 pixels; each at least 20% of the largest): "
        "expected one object on the table"
    )


def test_a_nut_cut_by_the_border_is_refused():
    mesh, poses = workpiece("hex_nut")
    camera = workpiece_camera("hex_nut")
    image = render(mesh, poses[0].world_transform(0.045, 0.0, 0.0), camera).image
    with pytest.raises(GeometryError) as error:
        estimate_pose(mesh, image, camera, poses=poses)
    assert str(error.value) == (
        "the object touches the image border (right): its outline is cut; expected the whole object inside the picture"
    )
