"""Shared helpers of the benchmarks: the analytic scenes of the tests, and reporting."""

from __future__ import annotations

import json
import platform
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

import scenes  # noqa: E402,F401  (tests/scenes.py: the analytic scenes, re-exported)


def report(name: str, figures: dict) -> None:
    """Print a benchmark's figures as one JSON line (plus the machine)."""
    figures = {"benchmark": name, "machine": platform.processor() or platform.machine(), **figures}
    sys.stdout.write(json.dumps(figures) + "\n")


def median(values):
    return statistics.median(values) if values else float("nan")
