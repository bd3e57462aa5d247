"""Shared by the object generators: catalog entries in objects/catalog.yaml."""

from __future__ import annotations

from pathlib import Path

import yaml

CATALOG = Path(__file__).resolve().parent / "catalog.yaml"


def describe(name: str, mesh, **extra) -> dict:
    """Catalog entry of a generated mesh."""
    return {
        "file": f"{name}.stl",
        "faces": int(len(mesh.faces)),
        "hull_vertices": int(len(mesh.convex_hull.vertices)),
        "extents_m": [round(float(e), 5) for e in mesh.extents],
        **extra,
    }


def update_catalog(entries: dict) -> None:
    """Merge entries into the catalog, keeping the other generators' ones."""
    catalog = yaml.safe_load(CATALOG.read_text()) if CATALOG.is_file() else {}
    catalog.update(entries)
    CATALOG.write_text(yaml.safe_dump(catalog, sort_keys=True))


def export_all(meshes: dict, folder: Path, **extras) -> None:
    """Write each watertight mesh as ``<name>.stl`` in ``folder`` and record it in the catalog.

    ``extras`` maps a name to extra catalog fields.
    """
    entries = {}
    for name, mesh in meshes.items():
        assert mesh.is_watertight, name
        mesh.export(folder / f"{name}.stl")
        entries[name] = describe(name, mesh, **extras.get(name, {}))
        print(name, entries[name])
    update_catalog(entries)
