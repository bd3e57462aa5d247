import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

REPO = Path(__file__).resolve().parents[1]
#: the real YCB scan, vendored with its licence (objects/ycb_scissors/README.md)
SCISSORS_SCAN = REPO / "objects" / "ycb_scissors" / "scissors.stl"


@pytest.fixture(scope="session", autouse=True)
def _seed_ompl():
    """Seed OMPL once for in-process queries (the runner seeds each query's own process)."""
    from cageplan.planning import seed_process

    seed_process(12345)


@pytest.fixture
def write_config(tmp_path):
    """Write a YAML text to tmp_path/name and return its path."""

    def write(text: str, name: str = "config.yaml") -> Path:
        path = tmp_path / name
        path.write_text(text)
        return path

    return write
