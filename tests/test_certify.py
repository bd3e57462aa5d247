"""Directional conservative advancement: sound against dense checking, cheap where the isotropic bound is not."""

from __future__ import annotations

import numpy as np
import pytest
import scenes
from scenes import TABLE

from cageplan.certify import Separations, certify_path, interpolate, rotation_axis
from cageplan.geometry.shapes import Shape
from cageplan.geometry.support import primitive_support, vertex_support
from cageplan.geometry.transforms import axis_angle_matrix, matrix_to_quat, quat_to_matrix
from cageplan.scene import Body, Scene
from cageplan.world import CollisionWorld

IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])
FLOOR = 1e-6


def state(position, quat=IDENTITY) -> np.ndarray:
    return np.concatenate([np.asarray(position, dtype=np.float64), np.asarray(quat, dtype=np.float64)])


def box_scene(obstacles) -> Scene:
    block = Body("block", Shape.primitive("box", extents=[0.04, 0.02, 0.01]), np.eye(4))
    return Scene(block, tuple(obstacles), (TABLE,), 0.0)


def wall(x: float, thickness: float) -> Body:
    pose = np.eye(4)
    pose[:3, 3] = [x, 0.0, 0.05]
    return Body("wall", Shape.primitive("box", extents=[thickness, 0.2, 0.1]), pose)


def certify(world: CollisionWorld, path, directional: bool = True):
    path = np.asarray(path, dtype=np.float64)
    separations = world.separations() if directional else None
    radius = world.scene.object_radius
    return certify_path(path, world.clearance, radius, FLOOR, 200_000, separations)


def densely_free(world: CollisionWorld, path: np.ndarray, samples: int = 400) -> bool:
    """Whether the certified shape collides nowhere on ``samples`` states per segment (FCL collide)."""
    for a, b in zip(path[:-1], path[1:]):
        for t in np.linspace(0.0, 1.0, samples):
            s = interpolate(a, b, t)
            if world.colliding(s[:3], s[3:]):
                return False
    return True


# -- exact outcomes the issue asks for ---------------------------------------------------------------------------
def test_a_path_through_a_one_millimetre_wall_is_rejected():
    world = CollisionWorld(box_scene([wall(0.05, 0.001)]), contact=1e-5)
    path = [state([0.0, 0.0, 0.0055]), state([0.10, 0.0, 0.0055])]
    certificate = certify(world, path)
    assert not certificate.certified
    assert certificate.reason.startswith("clearance ") and certificate.reason.endswith(" on segment 0")
    assert certificate.failed_at[0] < 0.05 - 0.02  # stopped at the wall's near face, before the block reaches it


def test_a_slide_half_a_millimetre_above_the_table_is_accepted_in_few_steps():
    world = CollisionWorld(box_scene([]), contact=1e-5)
    z = 0.005 + 0.0005  # the block's bottom face 0.5 mm above the table top
    path = [state([0.0, 0.0, z]), state([0.15, 0.05, z])]
    directional = certify(world, path)
    isotropic = certify(world, path, directional=False)
    assert directional.certified and isotropic.certified
    assert directional.steps == 1  # the start only: a slide parallel to the table spends none of its slab
    assert isotropic.steps > 100  # |Δp| / clearance: 158 mm over 0.5 mm


def test_a_slide_that_sinks_into_the_table_is_rejected():
    world = CollisionWorld(box_scene([]), contact=1e-5)
    path = [state([0.0, 0.0, 0.0055]), state([0.15, 0.0, 0.0045])]  # ends 0.5 mm below the table top
    assert not certify(world, path).certified


# -- scenes built to break the bound: random paths, dense checking ----------------------------------------------------
def rotated(degrees: float, axis) -> np.ndarray:
    return matrix_to_quat(axis_angle_matrix(np.asarray(axis, dtype=np.float64), np.radians(degrees)))


def breaking_paths(rng: np.random.Generator):
    """Paths that slide along the table, turn near a thin wall and approach it at grazing angles."""
    paths = []
    for _ in range(12):  # sliding along the table with a small tilt and drift
        z0 = 0.0052 + rng.uniform(0.0, 0.002)
        tilt = rotated(rng.uniform(-3.0, 3.0), [0.0, 1.0, 0.0])
        end = [rng.uniform(-0.02, 0.02), rng.uniform(-0.05, 0.05), z0 + rng.uniform(-0.0006, 0.0006)]
        paths.append([state([-0.04, 0.0, z0]), state(end, tilt)])
    for _ in range(12):  # turning in place near the wall (its near face at x = 0.0495)
        x = 0.0495 - 0.02 - rng.uniform(0.0002, 0.004)
        quat = rotated(rng.uniform(5.0, 40.0) * rng.choice([-1.0, 1.0]), [0.0, 0.0, 1.0])
        paths.append([state([x, 0.0, 0.02]), state([x, 0.0, 0.02], quat)])
    for _ in range(12):  # approaching the wall at a grazing angle, ending just short of it or just past its face
        start = [0.0, rng.uniform(-0.05, 0.05), 0.02]
        end = [0.0495 - 0.02 + rng.uniform(-0.0015, 0.0005), start[1] + rng.uniform(0.05, 0.1), 0.02]
        paths.append([state(start), state(end, rotated(rng.uniform(-2.0, 2.0), [0.0, 0.0, 1.0]))])
    return [np.array(p) for p in paths]


def test_directional_certificates_are_confirmed_by_dense_checking():
    world = CollisionWorld(box_scene([wall(0.05, 0.001)]), contact=1e-5)
    certified = rejected = 0
    for path in breaking_paths(np.random.default_rng(3)):
        start_free = not world.colliding(path[0, :3], path[0, 3:])
        certificate = certify(world, path)
        if certificate.certified:
            certified += 1
            assert start_free and densely_free(world, path), path
        else:
            rejected += 1
    assert certified >= 12 and rejected >= 6  # the scenes exercise both outcomes


def test_directional_advancement_never_accepts_what_dense_checking_rejects_for_a_turning_torus():
    """A non-convex (BVH) torus turning and sliding round a finger through its hole: no separating slab exists."""
    scene = scenes.torus_finger(0.020, 0.006)
    world = CollisionWorld(scene, contact=1e-4)
    rng = np.random.default_rng(5)
    start = state([0.0, 0.0, scenes.TORUS_MINOR + 2e-4])
    outcomes = []
    for _ in range(10):
        end = start.copy()
        end[:3] += [rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), rng.uniform(0.0, 0.003)]
        end[3:] = rotated(rng.uniform(-8.0, 8.0), [rng.uniform(-1, 1), rng.uniform(-1, 1), 1.0])
        path = np.array([start, end])
        certificate = certify(world, path)
        if certificate.certified:
            assert densely_free(world, path, samples=150), path
        outcomes.append(certificate.certified)
    assert any(outcomes) and not all(outcomes)


def test_the_torus_slides_out_under_the_fingertip_in_a_few_steps():
    scene = scenes.torus_finger(0.020, 0.006)  # tip 4 mm above the tube
    world = CollisionWorld(scene, contact=1e-4)
    z = scenes.TORUS_MINOR + 2e-4
    path = np.array([state([0.0, 0.0, z]), state([0.12, 0.0, z])])
    directional = certify(world, path)
    isotropic = certify(world, path, directional=False)
    assert directional.certified and isotropic.certified
    assert 3 * directional.queries < isotropic.steps * world.pair_count


# -- the pieces ------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "shape",
    [
        Shape.primitive("box", extents=[0.03, 0.02, 0.01]),
        Shape.primitive("sphere", radius=0.01),
        Shape.primitive("cylinder", radius=0.01, height=0.03),
        Shape.primitive("capsule", radius=0.01, height=0.03),
    ],
)
def test_primitive_supports_bound_fcl_contact_from_outside_exactly(shape):
    """A probe sphere placed along ``d`` at the support plus r touches; 1 µm closer it collides (FCL)."""
    import fcl

    from cageplan.world import fcl_geometries

    support = primitive_support(shape.kind, shape)
    body = fcl.CollisionObject(fcl_geometries(shape)[0], fcl.Transform())
    rng = np.random.default_rng(2)
    for direction in rng.normal(size=(20, 3)):
        d = direction / np.linalg.norm(direction)
        h = support.value(d)
        plane = fcl.CollisionObject(fcl.Halfspace(-d, -(h + 1e-6)), fcl.Transform())  # n.x >= h + 1e-6
        assert not fcl.collide(body, plane, fcl.CollisionRequest(), fcl.CollisionResult())
        deeper = fcl.CollisionObject(fcl.Halfspace(-d, -(h - 1e-6)), fcl.Transform())
        assert fcl.collide(body, deeper, fcl.CollisionRequest(), fcl.CollisionResult())


def test_the_cone_support_is_the_maximum_over_its_base_rim_and_apex():
    """FCL's cone-halfspace test reports contacts that are not there (measured: 1 mm away), so the cone's support
    is checked against its exact extreme points, in FCL's frame (base at z = -h/2, apex at +h/2)."""
    cone = Shape.primitive("cone", radius=0.01, height=0.03)
    support = primitive_support("cone", cone)
    angles = np.linspace(0.0, 2 * np.pi, 4001)
    rim = np.column_stack([0.01 * np.cos(angles), 0.01 * np.sin(angles), np.full_like(angles, -0.015)])
    extreme = np.vstack([rim, [[0.0, 0.0, 0.015]]])
    for direction in np.random.default_rng(2).normal(size=(20, 3)):
        d = direction / np.linalg.norm(direction)
        assert support.value(d) == pytest.approx((extreme @ d).max(), abs=1e-8)


def test_vertex_support_is_the_maximum_over_vertices():
    vertices = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, -3.0]])
    support = vertex_support(vertices)
    assert support.value(np.array([0.0, 0.0, -1.0])) == 3.0
    assert support.value(np.array([1.0, 1.0, 0.0]) / np.sqrt(2)) == pytest.approx(np.sqrt(2))
    assert support.radius == 3.0


def test_the_separation_gap_equals_the_distance_for_convex_pairs():
    world = CollisionWorld(box_scene([wall(0.05, 0.001)]), contact=0.0)
    quat = rotated(20.0, [0.3, 0.2, 1.0])
    for pair in range(world.pair_count):
        d, n, gap = world.separation(np.array([0.0, 0.01, 0.02]), quat, pair)
        assert gap == pytest.approx(d, abs=1e-9)
        assert np.linalg.norm(n) == pytest.approx(1.0)


def test_rotation_axis_is_the_world_axis_of_the_slerp():
    start = rotated(30.0, [1.0, 0.0, 0.0])
    turn = axis_angle_matrix(np.array([0.0, 0.6, 0.8]), np.radians(50.0))
    end = matrix_to_quat(turn @ quat_to_matrix(start))
    assert np.allclose(rotation_axis(start, end), [0.0, 0.6, 0.8])
    assert np.allclose(rotation_axis(start, -end), [0.0, 0.6, 0.8])  # either sign of the quaternion


def test_the_core_runs_on_an_analytic_world():
    """A point over the plane z = 0 (no FCL): the directional oracle is the height itself."""

    def measure(position, quat, pair):
        return float(position[2]), np.array([0.0, 0.0, -1.0]), float(position[2])

    separations = Separations(measure, np.array([0.0]))
    glide = np.array([state([0.0, 0.0, 1e-3]), state([5.0, 0.0, 1e-3])])
    dive = np.array([state([0.0, 0.0, 1e-3]), state([5.0, 0.0, -1e-3])])
    assert certify_path(glide, None, 0.0, 1e-6, 1000, separations).steps == 1
    landing = certify_path(dive, None, 0.0, 1e-6, 1000, separations)
    assert not landing.certified and landing.failed_at[2] > 0.0
