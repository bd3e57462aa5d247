"""See the results: self-contained HTML pages (three.js, offline) and GLB files of certified cages.

- :func:`write_show`: one cage at one separation, with the certified escape
  path animated (``cageplan show``);
- :func:`write_report`: the summary tables, the plots and a 3D view of every
  cage (``cageplan report``);
- :func:`add_cli` / :func:`run_cli`: the CLI wiring.

Importing this package is cheap (argparse only): the page writers load
trimesh, the config and the scene builders when called.
"""

from __future__ import annotations

from .commands import add_cli, run_cli

__all__ = ["add_cli", "run_cli", "write_report", "write_show"]


def write_show(results_dir, cage=None, separation=None, out=None):
    """Write the ``cageplan show`` page and its GLB; see :func:`cageplan.view.html.write_show`."""
    from .html import write_show as write

    return write(results_dir, cage, separation, out)


def write_report(results_dir, out=None):
    """Write the ``cageplan report`` page; see :func:`cageplan.view.html.write_report`."""
    from .html import write_report as write

    return write(results_dir, out)
