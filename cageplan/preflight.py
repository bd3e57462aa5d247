"""Checks that need geometry but no planning, run before a batch starts.

A cage whose object penetrates a body at the start pose at *every*
separation is a configuration mistake (an object placed inside the table,
say), not a result: it is reported like any config error, with the pair.
"""

from __future__ import annotations

import time
from typing import Callable

from .query import QuerySettings, check_start, resolve_tolerances
from .world import CollisionWorld


def preflight_problems(config, report: Callable[[str], None] | None = None) -> list[str]:
    """Config-error messages for cages that cannot start at any separation.

    Parameters
    ----------
    config : Config
    report : callable, optional
        Receives one line per cage as it is checked: on a large mesh this is
        the wait before the first query (collision structures are built here).
    """
    problems = []
    for index, cage in enumerate(config.cages):
        began = time.perf_counter()
        values = cage.separation.values if cage.search == "sweep" else (cage.separation.low, cage.separation.high)
        settings = QuerySettings(
            contact=cage.tolerances.contact,
            margin=cage.tolerances.margin,
            clearance_floor=cage.tolerances.clearance_floor,
        )
        messages = []
        for separation in values:
            scene = cage.family.scene(separation)
            tolerances = resolve_tolerances(scene, settings)
            world = CollisionWorld(scene, contact=tolerances["contact_tolerance"], margin=tolerances["margin"])
            start = check_start(world, scene.object.name)
            if start.ok:
                break
            messages.append(start.message)
        else:
            shown = ", ".join(f"{v:g}" for v in values)
            problems.append(f"cages[{index}] ({cage.name}): invalid_start at every separation ({shown}): {messages[0]}")
        if report is not None:
            verdict = "valid start" if start.ok else "no valid start"
            report(
                f"preflight [{index + 1}/{len(config.cages)}] {cage.name}: {verdict} "
                f"({time.perf_counter() - began:.1f} s)"
            )
    return problems
