"""Self-contained HTML pages: ``cageplan show`` (one cage, animated escape) and ``cageplan report`` (tables, plots, 3D).

Every page works offline from a single file: three.js, the viewer script, the
scene data and the plots are all inside it, and nothing is fetched.

three.js comes from trimesh, a dependency already: trimesh's notebook viewer
template (``trimesh/resources/templates/viewer.zip``) inlines the whole
three.js build (MIT licence, its header kept) followed by trimesh's own small
app script. :func:`three_js` takes the library part and drops trimesh's app.
The viewer itself (``viewer.js`` beside this module) uses only core API
common to the builds trimesh ships (checked: r115 in trimesh 4.0.0, r140 in
trimesh 5.2.5). Should a trimesh release lay its template out otherwise,
:func:`three_js` raises :class:`ViewerAssetError` (and the tests fail) rather
than writing a broken page.
"""

from __future__ import annotations

import base64
import functools
import html
import io
import json
import logging
import re
import zipfile
from pathlib import Path

from ..errors import CageplanError, ConfigError
from .scene_export import (
    SUMMARY_FILE,
    CageView,
    cage_view,
    load_results,
    rebuild_config,
    scene_document,
    scene_glb,
)

log = logging.getLogger(__name__)

#: trimesh's viewer template, inside its package resources.
TRIMESH_TEMPLATE = "templates/viewer.zip"
TEMPLATE_MEMBER = "viewer.html.template"
#: Where trimesh's own app script starts after the bundled libraries.
_APP_START = re.compile(r"\bvar\s+camera\s*,")
#: Columns of the report's summary table (from summary.json).
SUMMARY_COLUMNS = (
    "cage",
    "object",
    "type",
    "contact_separation",
    "caged_max",
    "escape_min",
    "monotone",
    "queries",
    "time_s",
)


class ViewerAssetError(CageplanError):
    """The bundled three.js (or the viewer script) cannot be found where this version of cageplan expects it."""


@functools.lru_cache(maxsize=1)
def three_js() -> str:
    """The three.js library bundled in trimesh's viewer template (global ``THREE``).

    Returns
    -------
    source : str
        JavaScript defining ``THREE`` (with the bundle's licence header);
        safe to inline in a ``<script>`` element.

    Raises
    ------
    ViewerAssetError
        trimesh's template is missing or laid out differently.
    """
    from trimesh import resources

    where = f"trimesh's {TRIMESH_TEMPLATE}"
    try:
        with zipfile.ZipFile(io.BytesIO(resources.get_bytes(TRIMESH_TEMPLATE))) as archive:
            template = archive.read(TEMPLATE_MEMBER).decode("utf-8")
    except (OSError, KeyError, zipfile.BadZipFile, UnicodeDecodeError) as exc:
        raise ViewerAssetError(
            f"{where}: no usable {TEMPLATE_MEMBER} ({exc}); the 3D viewer needs the three.js it bundles"
        ) from None
    match = re.search(r"<script>(.*)</script>", template, re.S)
    script = match.group(1) if match else ""
    app = _APP_START.search(script)
    library = script[: app.start()] if app else ""
    if "THREE" not in library or "REVISION" not in library or "WebGLRenderer" not in library:
        raise ViewerAssetError(
            f"{where}: the bundled three.js was not found where expected (trimesh's template changed?)"
        )
    return library.replace("</script", "<\\/script")


def viewer_js() -> str:
    """The viewer script shipped beside this module (``viewer.js``)."""
    from importlib import resources

    try:
        return resources.files("cageplan.view").joinpath("viewer.js").read_text(encoding="utf-8")
    except (OSError, FileNotFoundError) as exc:
        raise ViewerAssetError(f"cageplan/view/viewer.js is missing from the installed package ({exc})") from None


def json_for_script(data) -> str:
    """JSON that can sit inside a ``<script>`` element (no ``<``, ``>`` or ``&`` characters)."""
    text = json.dumps(data, separators=(",", ":"), allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


STYLE = """
body { margin: 0; font: 14px/1.4 system-ui, -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; color: #222; }
.cp-viewer { position: relative; overflow: hidden; background: #fff; }
.cp-viewer canvas { display: block; }
.cp-panel { position: absolute; top: 10px; left: 10px; max-width: min(480px, 62%); padding: 6px 10px;
  background: rgba(255, 255, 255, 0.86); border: 1px solid #ddd; border-radius: 6px; font-size: 12px; }
.cp-title { margin: 0 0 4px; font-size: 15px; cursor: pointer; }
.cp-folded > :not(.cp-title) { display: none; }
.cp-note { margin-top: 4px; padding: 3px 6px; background: #fff4d6; border-left: 3px solid #e0a800; }
.cp-legend { margin-top: 6px; }
.cp-key { margin-right: 12px; white-space: nowrap; }
.cp-swatch { display: inline-block; width: 11px; height: 11px; margin-right: 4px; vertical-align: -1px;
  border-radius: 2px; }
.cp-help { margin-top: 4px; color: #777; font-size: 12px; }
.cp-controls { position: absolute; left: 10px; right: 10px; bottom: 10px; display: flex; gap: 10px; align-items: center;
  padding: 6px 10px; background: rgba(255, 255, 255, 0.86); border: 1px solid #ddd; border-radius: 6px;
  font-size: 13px; }
.cp-slider { flex: 1; }
.cp-play { min-width: 4.5em; }
.cp-error { padding: 2em; color: #a00; }
#cp-view.cp-full { position: fixed; inset: 0; }
.report { max-width: 1100px; margin: 0 auto; padding: 16px 24px 48px; }
.report table { border-collapse: collapse; margin: 8px 0 16px; }
.report th, .report td { border: 1px solid #ccc; padding: 3px 8px; text-align: right; }
.report th:first-child, .report td:first-child { text-align: left; }
.report img { max-width: 100%; border: 1px solid #eee; margin: 6px 0; }
.report .meta { color: #666; font-size: 13px; }
.report .note { padding: 4px 8px; background: #fff4d6; border-left: 3px solid #e0a800; }
#cp-report-view { height: 70vh; min-height: 420px; border: 1px solid #ccc; border-radius: 6px; }
.verdict-escaped { color: #b02a1a; } .verdict-no_escape_found { color: #2b6a2b; }
"""


def _page(title: str, body: str, scripts: list[str]) -> str:
    """A complete HTML document: inline style, body, then the scripts in order."""
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en">',
        "<head>",
        '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{html.escape(title)}</title>",
        f"<style>{STYLE}</style>",
        "</head>",
        "<body>",
        body,
    ]
    parts += scripts
    parts += ["</body>", "</html>", ""]
    return "\n".join(parts)


def _library_scripts() -> list[str]:
    return [
        "<script>/* three.js (MIT licence, Copyright 2010-2022 Three.js Authors),"
        " as bundled in trimesh's viewer template */\n" + three_js() + "\n</script>",
        "<script>\n" + viewer_js().replace("</script", "<\\/script") + "\n</script>",
    ]


def show_page(document: dict) -> str:
    """The HTML of ``cageplan show``: one full-window view of one scene document."""
    body = '<div id="cp-view" class="cp-full"></div>'
    boot = (
        '<script type="application/json" id="cageplan-scenes">' + json_for_script([document]) + "</script>\n"
        "<script>\n"
        'window.cageplanMount(document.getElementById("cp-view"), '
        'JSON.parse(document.getElementById("cageplan-scenes").textContent), {});\n'
        "</script>"
    )
    return _page(f"cageplan: {document['title']}", body, _library_scripts() + [boot])


def default_show_path(results_dir: Path, view: CageView) -> Path:
    """``RESULTS_DIR/views/<cage>-s<separation>.html``."""
    safe = re.sub(r"[^A-Za-z0-9._-]+", "_", view.cage) or "cage"
    return Path(results_dir) / "views" / f"{safe}-s{view.separation:.12g}.html"


def write_show(results_dir, cage: str | None = None, separation: float | None = None, out=None) -> Path:
    """Write the ``cageplan show`` page of one cage, and a GLB beside it.

    Parameters
    ----------
    results_dir : path-like
        An output folder of ``cageplan verify``.
    cage : str, optional
        Cage name; may be omitted when the run has one cage.
    separation : float, optional
        One of the cage's queried separations. Default: ``escape_min`` (the
        smallest separation with a certified escape), else ``caged_max`` (no
        path then; the page says so).
    out : path-like, optional
        The HTML file (default ``RESULTS_DIR/views/<cage>-s<separation>.html``);
        the GLB gets the same name with ``.glb``.

    Returns
    -------
    path : Path
        The HTML file written.

    Raises
    ------
    ConfigError
        Not a results folder, unknown cage, separation not queried, or a
        config that no longer rebuilds.
    """
    results = load_results(results_dir)
    config = rebuild_config(results)
    view = cage_view(results, config, cage, separation)
    document = scene_document(view)
    path = Path(out) if out is not None else default_show_path(results.directory, view)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(show_page(document), encoding="utf-8")
    glb = path.with_suffix(".glb")
    glb.write_bytes(scene_glb(view))
    log.info("wrote %s (%d bytes) and %s", path, path.stat().st_size, glb)
    return path


# ----------------------------------------------------------------------------
# report
# ----------------------------------------------------------------------------
def _cell(value) -> str:
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def _data_uri(path: Path) -> str:
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _image(path: Path, alt: str) -> str:
    caption = f'<figcaption class="meta">{html.escape(path.name)}</figcaption>'
    return f'<figure><img alt="{html.escape(alt)}" src="{_data_uri(path)}">{caption}</figure>'


def _plots(directory: Path, names: list[str]) -> tuple[dict, Path | None, list[Path]]:
    """PNG plots of the folder: per cage (``<cage>.png``, ``<cage>-setup.png``), the overview, and the rest."""
    folder = directory / "plots"
    files = sorted(folder.glob("*.png")) if folder.is_dir() else []
    per_cage: dict[str, list[Path]] = {name: [] for name in names}
    used = set()
    for name in names:
        for candidate in (folder / f"{name}.png", folder / f"{name}-setup.png"):
            if candidate in files:
                per_cage[name].append(candidate)
                used.add(candidate)
    overview = folder / "overview.png"
    overview = overview if overview in files else None
    if overview:
        used.add(overview)
    return per_cage, overview, [f for f in files if f not in used]


def _summary_table(entries: list[dict], units: str) -> str:
    head = "".join(f"<th>{html.escape(c)}</th>" for c in SUMMARY_COLUMNS)
    rows = []
    for entry in entries:
        cells = "".join(f"<td>{html.escape(_cell(entry.get(c)))}</td>" for c in SUMMARY_COLUMNS)
        rows.append(f"<tr>{cells}</tr>")
    return f'<p class="meta">Lengths in {html.escape(units)}.</p><table><tr>{head}</tr>{"".join(rows)}</table>'


def _budget(entry: dict) -> str:
    units = entry.get("units", "")
    checks = entry.get("checks")
    limit = entry.get("time_limit")
    budget = f"{checks} validity checks each (capped at {_cell(limit)} s)" if checks else f"{_cell(limit)} s each"
    return (
        f"Budget per query: planners {entry.get('planners', '?')} over {_cell(entry.get('trials'))} trials, {budget}; "
        f"search {entry.get('search', '?')}; contact tolerance δ = {_cell(entry.get('contact_tolerance'))} {units}, "
        f"planning margin ε = {_cell(entry.get('margin'))} {units}, "
        f"final resolution {_cell(entry.get('resolution'))} {units}."
    )


def report_page(results, documents: list[dict], problems: list[str]) -> str:
    """The HTML of ``cageplan report``."""
    directory = results.directory
    summary = results.summary or {}
    provenance = summary.get("provenance") or {}
    entries = summary.get("cages") or []
    names = [e.get("cage") for e in entries] or results.cage_names
    units = results.units
    per_cage, overview, others = _plots(directory, [str(n) for n in names])
    title = f"cageplan report: {provenance.get('config') or directory.name}"
    packages = provenance.get("packages") or {}
    meta = ", ".join(
        text
        for text in (
            f"started {provenance['started']}" if provenance.get("started") else "",
            f"wall time {provenance['wall_s']} s" if provenance.get("wall_s") is not None else "",
            f"{provenance['workers']} workers" if provenance.get("workers") else "",
            f"cageplan {packages['cageplan']}" if packages.get("cageplan") else "",
            provenance.get("platform") or "",
        )
        if text
    )
    parts = ['<div class="report">', f"<h1>{html.escape(title)}</h1>"]
    parts.append(f'<p class="meta">Results folder {html.escape(str(directory))}. {html.escape(meta)}</p>')
    parts.append(
        "<p><code>escape_min</code> is the smallest separation with a <em>certified</em> escape. "
        "<code>caged_max</code> "
        "is the largest separation below it where no escape was found within the budget: evidence, not proof. "
        "— means the value does not exist.</p>"
    )
    if entries:
        parts.append(_summary_table(entries, units))
    else:
        parts.append(f'<p class="note">No {SUMMARY_FILE} in the folder (the batch did not finish): no tables.</p>')
    if overview:
        parts.append(_image(overview, "escape distances of every cage"))
    parts.append("<h2>3D views</h2>")
    if documents:
        options = "".join(
            f'<option value="{html.escape(d["cage"])}">{html.escape(d["title"])}</option>' for d in documents
        )
        parts.append(
            '<p>Cage: <select id="cp-cage">' + options + "</select> "
            '<span class="meta">the object at its start, the effectors and environment at the separation shown, '
            "and the certified escape path (where there is one).</span></p>"
        )
        parts.append('<div id="cp-report-view"></div>')
    for problem in problems:
        parts.append(f'<p class="note">{html.escape(problem)}</p>')
    shown = {d["cage"] for d in documents}
    for entry in entries or [{"cage": n} for n in names]:
        name = str(entry.get("cage"))
        parts.append(f'<h2 id="cage-{html.escape(name)}">{html.escape(name)}</h2>')
        if name in shown:
            parts.append(f'<p><button class="cp-goto" data-cage="{html.escape(name)}">view in 3D</button></p>')
        if "planners" in entry:
            parts.append(f"<p>{html.escape(_budget(entry))}</p>")
        verdicts = entry.get("verdicts") or {}
        if verdicts:
            rows = "".join(
                f'<tr><td>{html.escape(sep)}</td><td class="verdict-{html.escape(v)}">{html.escape(v)}</td></tr>'
                for sep, v in verdicts.items()
            )
            parts.append(f"<table><tr><th>separation ({html.escape(units)})</th><th>verdict</th></tr>{rows}</table>")
        for plot in per_cage.get(name, []):
            parts.append(_image(plot, name))
    if others:
        parts.append("<h2>Other plots</h2>")
        parts += [_image(p, p.stem) for p in others]
    parts.append(
        '<p class="meta">Written by <code>cageplan report</code>; '
        '3D drawn with three.js r<span id="cp-three-rev"></span> '
        "(MIT licence, Three.js Authors), embedded in this file.</p></div>"
    )
    boot = [
        '<script type="application/json" id="cageplan-scenes">' + json_for_script(documents) + "</script>",
        "<script>",
        'document.getElementById("cp-three-rev").textContent = THREE.REVISION;',
        "(function () {",
        '  var docs = JSON.parse(document.getElementById("cageplan-scenes").textContent);',
        "  if (!docs.length) { document.documentElement.setAttribute('data-ready', 'no-views'); return; }",
        '  var select = document.getElementById("cp-cage");',
        '  var api = window.cageplanMount(document.getElementById("cp-report-view"), docs,',
        "    { onSelect: function (name) { select.value = name; } });",
        "  select.addEventListener('change', function () { api.select(select.value); });",
        "  Array.prototype.forEach.call(document.querySelectorAll('.cp-goto'), function (b) {",
        "    b.addEventListener('click', function () {",
        "      api.select(b.getAttribute('data-cage'));",
        "      document.getElementById('cp-report-view').scrollIntoView({ behavior: 'smooth' });",
        "    });",
        "  });",
        "})();",
        "</script>",
    ]
    return _page(title, "\n".join(parts), _library_scripts() + ["\n".join(boot)])


def write_report(results_dir, out=None) -> Path:
    """Write the ``cageplan report`` page: summary tables, the plots and a 3D view of every cage.

    Each cage is shown at ``escape_min`` (with its certified escape path), or
    at ``caged_max`` when it never escaped. The plots of ``RESULTS_DIR/plots``
    are embedded as data URIs: the page is one self-contained file.

    Parameters
    ----------
    results_dir : path-like
        An output folder of ``cageplan verify``.
    out : path-like, optional
        Default ``RESULTS_DIR/report.html``.

    Returns
    -------
    path : Path

    Raises
    ------
    ConfigError
        Not a results folder (no ``config.resolved.yaml`` or ``queries.jsonl``).
        A config that no longer rebuilds (e.g. moved meshes) does not fail the
        report: the page says why it has no 3D views.
    """
    results = load_results(results_dir)
    documents: list[dict] = []
    problems: list[str] = []
    try:
        config = rebuild_config(results)
    except ConfigError as exc:
        log.warning("no 3D views: %s", exc)
        problems.append(f"No 3D views: the run's config no longer rebuilds. {exc}")
        config = None
    if config is not None:
        for name in results.cage_names:
            try:
                documents.append(scene_document(cage_view(results, config, name)))
            except ConfigError as exc:
                log.warning("cage %r: no 3D view: %s", name, exc)
                problems.append(f"No 3D view of {name}: " + "; ".join(exc.problems))
    path = Path(out) if out is not None else Path(results.directory) / "report.html"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(report_page(results, documents, problems), encoding="utf-8")
    log.info("wrote %s (%d bytes, %d 3D views)", path, path.stat().st_size, len(documents))
    return path
