"""The picture of a proof: its component holds every position the object's centre can reach, and nothing far."""

from __future__ import annotations

import numpy as np
import scenes

from cageplan.proof import ProofChain, ProofSettings, far_region
from cageplan.proof.picture import component_of, plot_component

SEPARATION = 0.033  # below the sphere's threshold of 35.36 mm
REACH = scenes.SPHERE_RADIUS + scenes.PIN_RADIUS  # the sphere's centre keeps 25 mm from every pin's axis
PALM_UNDERSIDE = 0.06


def proven_component():
    scene = scenes.sphere_four_pins(SEPARATION)
    chain = ProofChain(ProofSettings(budget_s=600.0))
    result = chain.prove(scene)
    assert result.proven
    centre, radius = far_region(scene)
    return scene, result, component_of(chain.trees[result.stage], centre, radius, SEPARATION)


def test_the_component_holds_every_reachable_centre_and_stays_between_the_pins():
    scene, result, component = proven_component()
    rng = np.random.default_rng(7)
    points = np.column_stack(
        [
            rng.uniform(-0.012, 0.012, 4000),
            rng.uniform(-0.012, 0.012, 4000),
            rng.uniform(scenes.SPHERE_RADIUS, PALM_UNDERSIDE - scenes.SPHERE_RADIUS, 4000),
        ]
    )
    pins = np.array([[SEPARATION, 0], [0, SEPARATION], [-SEPARATION, 0], [0, -SEPARATION]])
    clear = (np.linalg.norm(points[:, None, :2] - pins[None], axis=2) >= REACH).all(axis=1)
    reachable = points[clear]  # the free centres between the pins form one convex-ish region about the start
    assert len(reachable) > 1000
    inside = (
        (component.lower[None] <= reachable[:, None] + 1e-12) & (reachable[:, None] <= component.upper[None] + 1e-12)
    ).all(axis=2)
    assert inside.any(axis=1).all()  # an over-approximation of the free space holds all of it
    # and no further than the slack beyond it: along an axis the centre stops at s - 25 mm, on a diagonal at
    # t = (s - sqrt(2 * 25**2 - s**2)) / 2 per axis (10.16 mm at s = 33)
    diagonal = 0.5 * (SEPARATION - np.sqrt(2 * REACH**2 - SEPARATION**2))
    extent = np.abs(np.concatenate([component.lower[:, :2], component.upper[:, :2]])).max()
    assert diagonal <= extent <= diagonal + result.slack
    assert component.lower[:, 2].min() >= scenes.SPHERE_RADIUS - result.slack
    assert component.upper[:, 2].max() <= PALM_UNDERSIDE - scenes.SPHERE_RADIUS + result.slack


def test_the_picture_is_a_png(tmp_path):
    scene, _, component = proven_component()
    path = tmp_path / "proof.png"
    plot_component(component, scene, path, units="mm", scale=1e3)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
