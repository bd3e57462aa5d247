"""`cageplan show` / `cageplan report`: scene export, GLB, exact error messages, and a real headless-Chromium render."""

import argparse
import base64
import io
import json
import os
import re
import select
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
import trimesh

from cageplan.cli import main
from cageplan.errors import ConfigError
from cageplan.geometry.transforms import quat_angle, quat_to_matrix, rpy_to_matrix
from cageplan.view import add_cli, run_cli, write_report, write_show
from cageplan.view.html import three_js
from cageplan.view.scene_export import (
    cage_view,
    decode_array,
    load_results,
    rebuild_config,
    scene_document,
    state_pose,
)

CHROMIUM = Path("/usr/bin/chromium")

# A box-shaped mesh whose origin is off its centre (so the centred frame matters), turned by 30 degrees, between two
# pins with a wide gap (it escapes at once), under a lid and over a table; and a ball caged by four tight pins.
CONFIG = """
units: m
planner: {{name: RRTConnect, time_limit: 5.0, checks: 20000, trials: 1, seed: 3}}
objects:
  block: {{mesh: block.stl}}
  ball: {{primitive: {{type: sphere, radius: 0.02}}}}
cages:
  - name: escape
    type: custom
    object: block
    object_pose: {{position: {position}, rpy: {rpy}}}
    environment: &slabs
      - {{name: table, primitive: {{type: box, extents: [0.3, 0.3, 0.02]}}, pose: {{position: [0, 0, -0.031]}}}}
      - {{name: lid, primitive: {{type: box, extents: [0.3, 0.3, 0.02]}}, pose: {{position: [0, 0, 0.031]}}}}
    effectors:
      - {{name: pin-a, primitive: {{type: cylinder, radius: 0.005, height: 0.06}}, direction: [1, 0, 0]}}
      - {{name: pin-b, primitive: {{type: cylinder, radius: 0.005, height: 0.06}}, direction: [-1, 0, 0]}}
    separation: {{values: [0.04, 0.06]}}
  - name: caged
    type: custom
    object: ball
    object_pose: {{position: [0, 0, 0]}}
    environment: *slabs
    effectors:
{pins}
    planner: {{checks: 1500}}
    separation: {{values: [0.03]}}
"""
POSITION, RPY = [0.002, -0.001, 0.0], [0.0, 0.0, 30.0]
#: where block.stl has its own origin relative to the box's centre
MESH_OFFSET = np.array([0.004, -0.003, 0.0])


def pins_text(radius=0.005):
    return "\n".join(
        f"      - {{name: p{x}{y}, primitive: {{type: cylinder, radius: {radius}, height: 0.06}}, "
        f"pose: {{position: [0, 0, 0]}}, direction: [{x}, {y}, 0]}}"
        for x, y in ((1, 0), (0, 1), (-1, 0), (0, -1))
    )


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """A finished `cageplan verify` folder: 'escape' escapes at 0.04 and 0.06, 'caged' is proven caged at 0.03."""
    root = tmp_path_factory.mktemp("view")
    block = trimesh.creation.box(extents=[0.03, 0.02, 0.015])
    block.apply_translation(MESH_OFFSET)
    block.export(root / "block.stl")
    config = root / "cages.yaml"
    config.write_text(CONFIG.format(position=POSITION, rpy=RPY, pins=pins_text()))
    out = root / "out"
    assert main(["verify", str(config), "--out", str(out), "--no-plots", "-q"]) == 0
    verdicts = {(r["cage"], r["separation"]): r["verdict"] for r in map(json.loads, (out / "queries.jsonl").open())}
    assert verdicts == {
        ("escape", 0.04): "escaped",
        ("escape", 0.06): "escaped",
        ("caged", 0.03): "proven",
    }  # a sphere: proven by default
    return out


def _view(results, cage, separation=None):
    folder = load_results(results)
    return cage_view(folder, rebuild_config(folder), cage, separation)


def _html_document(html: str) -> list:
    text = re.search(r'<script type="application/json" id="cageplan-scenes">(.*?)</script>', html, re.S).group(1)
    return json.loads(text)


# -- the scene document --------------------------------------------------------------------------------------------
def test_scene_document_places_the_object_at_the_first_path_state_which_is_its_start(results):
    view = _view(results, "escape")
    assert view.separation == 0.04  # escape_min
    document = scene_document(view)
    start, first = np.array(document["start"]), np.array(document["path"][0])
    assert len(document["path"]) >= 2
    assert np.allclose(first[:3], start[:3], atol=1e-12) and quat_angle(first[3:], start[3:]) < 1e-9
    body = document["bodies"][0]
    assert body["role"] == "object" and body["name"] == "block"
    assert np.allclose(np.reshape(body["pose"], (4, 4)), state_pose(start), atol=1e-12)
    # the drawn object at the first path state (R(q) v + p, as the collision world poses it) is the STL's box at the
    # config's object pose: its own origin at POSITION, turned by RPY
    local = decode_array(body["vertices"], "float32")
    drawn = local @ quat_to_matrix(first[3:]).T + first[:3]
    stl = trimesh.creation.box(extents=[0.03, 0.02, 0.015])
    stl.apply_translation(MESH_OFFSET)
    expected = stl.vertices @ rpy_to_matrix(RPY).T + POSITION
    distances = np.linalg.norm(drawn[:, None, :] - expected[None, :, :], axis=2)
    assert distances.min(axis=1).max() < 1e-6 and distances.min(axis=0).max() < 1e-6  # same vertex set
    assert [b["role"] for b in document["bodies"]] == ["object", "effector", "effector", "environment", "environment"]
    assert [b["see_through"] for b in document["bodies"][1:]] == [False, False, True, True]
    faces = decode_array(body["faces"], body["index_type"])
    assert faces.shape == (body["face_count"], 3) and faces.max() < body["vertex_count"]


def test_default_separation_without_an_escape_is_caged_max_and_the_page_says_there_is_no_path(results):
    view = _view(results, "caged")
    document = scene_document(view)
    assert view.separation == 0.03 and document["path"] == []
    assert document["lines"][1] == (
        "no certified escape at any separation: showing caged_max = 0.03 m, the largest separation where none was found"
    )
    assert document["notes"] == ["proven caged at 0.03 m: no escape path exists, so there is none to show"]


def test_write_show_writes_a_self_contained_page_and_a_glb_that_loads_back(results, tmp_path):
    out = write_show(results, "escape", separation=0.06, out=tmp_path / "escape.html")
    html = out.read_text()
    (document,) = _html_document(html)
    assert document["separation"] == 0.06 and document["lines"][1] == "separation 0.06 m (asked for)"
    # nothing is fetched: no external (or any) src/href, no stylesheet links, no imports
    assert not re.search(r"""\b(?:src|href)\s*=\s*["']?\s*(?!data:)[a-z]+:""", html, re.I)
    assert not re.search(r"""\b(?:src|href)\s*=\s*["']?\s*//""", html, re.I)
    assert not re.search(r"<link\b|@import|\bimport\s*\(|url\(\s*['\"]?(?:https?:)?//", html, re.I)
    assert "THREE.WebGLRenderer" in three_js() or "WebGLRenderer" in three_js()
    scene = trimesh.load(out.with_suffix(".glb"), file_type="glb")
    assert sorted(scene.geometry) == [
        "effector:pin-a",
        "effector:pin-b",
        "environment:lid",
        "environment:table",
        "object:block",
        "path",
    ]
    node = next(n for n in scene.graph.nodes_geometry if scene.graph[n][1] == "object:block")
    assert np.allclose(scene.graph[node][0], state_pose(document["start"]), atol=1e-9)
    assert isinstance(scene.geometry["path"], trimesh.path.Path3D)
    positions = np.array(document["path"])[:, :3]
    distinct = positions[np.r_[True, np.linalg.norm(np.diff(positions, axis=0), axis=1) > 0]]
    assert np.allclose(scene.geometry["path"].vertices, distinct)


def test_old_rows_without_paths_still_show_the_scene_and_say_why_there_is_no_path(results, tmp_path):
    old = tmp_path / "old"
    shutil.copytree(results, old)
    rows = [json.loads(line) for line in (results / "queries.jsonl").open()]
    (old / "queries.jsonl").write_text(
        "".join(json.dumps({k: v for k, v in r.items() if k != "path"}) + "\n" for r in rows)
    )
    (document,) = _html_document(write_show(old, "escape").read_text())
    assert document["path"] == []
    assert document["notes"] == [
        "the escaped rows at 0.04 m were written by a cageplan that did not record paths (no 'path' in queries.jsonl); "
        f"rerun `cageplan verify CONFIG --out {old} --overwrite` to replay the escape"
    ]
    assert (old / "views" / "escape-s0.04.html").is_file() and (old / "views" / "escape-s0.04.glb").is_file()


def test_a_path_that_does_not_start_at_the_start_pose_is_flagged(results, tmp_path):
    moved = tmp_path / "moved"
    shutil.copytree(results, moved)
    rows = [json.loads(line) for line in (results / "queries.jsonl").open()]
    for row in rows:
        if row["path"]:
            row["path"][0][0] += 0.01
    (moved / "queries.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    assert _view(moved, "escape").notes == [
        "the recorded path starts 0.01 m away from the object's start pose: "
        "the config changed since the run, so the replay may not match the certified escape"
    ]


# -- exact errors ------------------------------------------------------------------------------------------------
def test_unknown_cage_names_the_cages_of_the_folder(results):
    with pytest.raises(ConfigError) as caught:
        write_show(results, "nope")
    assert (
        str(caught.value)
        == f"command line: 1 configuration error\n  --cage: unknown cage 'nope'; cages in {results}: escape, caged"
    )


def test_a_cage_must_be_named_when_the_run_has_several(results):
    with pytest.raises(ConfigError) as caught:
        write_show(results)
    assert caught.value.problems == [f"--cage: required, the run has 2 cages; cages in {results}: escape, caged"]


def test_a_separation_that_was_not_queried_lists_the_queried_ones(results):
    with pytest.raises(ConfigError) as caught:
        write_show(results, "escape", separation=0.05)
    assert caught.value.problems == [
        "--separation: cage 'escape' has no query at 0.05; queried separations: 0.04, 0.06"
    ]


def test_folders_that_are_not_results_give_clear_errors(results, tmp_path):
    with pytest.raises(ConfigError) as caught:
        write_show(tmp_path / "missing", "escape")
    assert caught.value.problems == [f"RESULTS_DIR: {tmp_path / 'missing'} is not a folder"]
    partial = tmp_path / "partial"
    partial.mkdir()
    shutil.copy(results / "queries.jsonl", partial)
    with pytest.raises(ConfigError) as caught:
        write_report(partial)
    assert str(caught.value) == (
        "command line: 1 configuration error\n"
        f"  RESULTS_DIR: {partial} has no config.resolved.yaml (is it an output folder of `cageplan verify`?)"
    )
    (partial / "queries.jsonl").unlink()
    shutil.copy(results / "config.resolved.yaml", partial)
    with pytest.raises(ConfigError) as caught:
        write_show(partial, "escape")
    assert caught.value.problems == [f"RESULTS_DIR: {partial} has no queries.jsonl (the batch wrote no rows)"]


def test_cli_wiring_parses_and_runs_show_and_report(results, tmp_path):
    parser = argparse.ArgumentParser(prog="cageplan")
    add_cli(parser.add_subparsers(dest="command"))
    stdout = io.StringIO()
    args = parser.parse_args(["show", str(results), "--cage", "caged", "--out", str(tmp_path / "c.html")])
    assert run_cli(args, stdout) == 0
    assert re.fullmatch(
        rf"wrote {re.escape(str(tmp_path / 'c.html'))} \(\d+ kB\) and {re.escape(str(tmp_path / 'c.glb'))}\n",
        stdout.getvalue(),
    )
    with pytest.raises(SystemExit):
        parser.parse_args(["show", str(results), "--separation", "nan"])


def test_report_embeds_the_tables_the_plots_and_every_cage(results, tmp_path):
    folder = tmp_path / "withplots"
    shutil.copytree(results, folder)
    (folder / "plots").mkdir()
    from PIL import Image

    Image.new("RGB", (8, 8), (200, 30, 30)).save(folder / "plots" / "escape.png")
    page = write_report(folder).read_text()
    assert [d["cage"] for d in _html_document(page)] == ["escape", "caged"]
    assert page.count('src="data:image/png;base64,') == 1
    assert "<td>escape</td><td>block</td><td>custom</td><td>—</td><td>—</td><td>0.04</td>" in page
    assert not re.search(r"""\b(?:src|href)\s*=\s*["']?\s*(?!data:)[a-z]+:""", page, re.I)


# -- a real browser ---------------------------------------------------------------------------------------------
class Chromium:
    """Headless Chromium driven over the DevTools protocol on a pipe (``--remote-debugging-pipe``: fds 3 and 4).

    One browser serves every test of the module (a launch costs seconds here); WebGL is SwiftShader's software one.
    """

    def __init__(self, executable: str, profile: Path, size=(640, 480)):
        child_in, self._send = os.pipe()
        self._receive, child_out = os.pipe()

        def arrange_pipe():  # in the child: the protocol's fixed descriptors
            os.dup2(child_in, 3)
            os.dup2(child_out, 4)

        self.process = subprocess.Popen(
            [
                executable,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                f"--user-data-dir={profile}",
                "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader",
                "--hide-scrollbars",
                f"--window-size={size[0]},{size[1]}",
                "--remote-debugging-pipe",
                "about:blank",
            ],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            pass_fds=(3, 4),
            preexec_fn=arrange_pipe,
        )
        os.close(child_in)
        os.close(child_out)
        self._buffer, self._id, self.events = b"", 0, []
        page = next(t for t in self.call("Target.getTargets")["targetInfos"] if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", targetId=page["targetId"], flatten=True)["sessionId"]
        for domain in ("Page", "Runtime", "Network"):
            self.call(f"{domain}.enable", self.session)
        self.call(
            "Emulation.setDeviceMetricsOverride",
            self.session,
            width=size[0],
            height=size[1],
            deviceScaleFactor=1,
            mobile=False,
        )

    def call(self, method: str, session: str | None = None, timeout: float = 30.0, **params):
        self._id += 1
        message = {"id": self._id, "method": method, "params": params, **({"sessionId": session} if session else {})}
        os.write(self._send, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            while b"\0" in self._buffer:
                raw, self._buffer = self._buffer.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self._id:
                    if "error" in reply:
                        raise RuntimeError(f"{method}: {reply['error']}")
                    return reply["result"]
                self.events.append(reply)
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"chromium did not answer {method} in {timeout} s")
            if select.select([self._receive], [], [], left)[0]:
                chunk = os.read(self._receive, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed the protocol pipe")
                self._buffer += chunk

    def evaluate(self, expression: str):
        """The value of a JS expression (awaited when it is a promise); fails on a JS exception."""
        reply = self.call(
            "Runtime.evaluate", self.session, expression=expression, awaitPromise=True, returnByValue=True
        )
        assert "exceptionDetails" not in reply, reply["exceptionDetails"]
        return reply["result"].get("value")

    def open(self, url: str) -> None:
        """Load ``url`` and wait until the viewer rendered its first frame."""
        self.events.clear()
        self.call("Page.navigate", self.session, url=url)
        ready = self.evaluate(
            "new Promise(function (done) { var n = 0; (function wait() {"
            " var v = window.cageplanView; if (v && v.ready !== false) done(String(v.ready));"
            " else if (++n > 1500) done('timeout'); else setTimeout(wait, 10); })(); })"
        )
        assert ready == "true", f"viewer not ready: {ready}"

    def set_time(self, t: float) -> float:
        """``cageplanView.setTime(t)``, then two animation frames so that the frame is drawn."""
        return self.evaluate(
            f"window.cageplanView.setTime({t}); new Promise(function (done) {{ requestAnimationFrame(function () {{"
            " requestAnimationFrame(function () { done(window.cageplanView.time()); }); }); })"
        )

    def screenshot(self, path: Path) -> Path:
        path.write_bytes(base64.b64decode(self.call("Page.captureScreenshot", self.session, format="png")["data"]))
        return path

    def problems(self, page_url: str) -> list[str]:
        """Script exceptions, and requests for anything but the page itself and data: URIs, since the last open()."""
        found = []
        for event in self.events:
            method, params = event.get("method"), event.get("params", {})
            if method == "Runtime.exceptionThrown":
                found.append(f"exception: {params['exceptionDetails'].get('exception', {}).get('description')}")
            if method == "Network.requestWillBeSent":
                url = params["request"]["url"]
                if url.split("#")[0] != page_url.split("#")[0] and not url.startswith("data:"):
                    found.append(f"request: {url}")
        return found

    def close(self) -> None:
        try:
            self.call("Browser.close", timeout=10)
            self.process.wait(timeout=10)
        except (RuntimeError, TimeoutError, subprocess.TimeoutExpired, OSError):
            self.process.kill()  # the browser this fixture started, by its own handle
            self.process.wait(timeout=10)
        finally:
            os.close(self._send)
            os.close(self._receive)


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    if not CHROMIUM.exists():
        if os.environ.get("CI", "").lower() not in ("", "0", "false"):
            pytest.fail(f"{CHROMIUM} is missing under CI (apt-get install chromium): the page's render test must run")
        pytest.skip(f"{CHROMIUM} not installed (apt-get install chromium)")
    chromium = Chromium(str(CHROMIUM), tmp_path_factory.mktemp("chromium-profile"))
    yield chromium
    chromium.close()


def _object_pixels(png: Path) -> np.ndarray:
    """(row, column) of the pixels in the object's red (no other body, nor the faint start ghost, is that red)."""
    from PIL import Image

    rgb = np.asarray(Image.open(png).convert("RGB")).astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return np.argwhere((r > 110) & (g < 0.6 * r) & (b < 0.6 * r))


def test_the_page_renders_in_chromium_and_the_object_moves_along_its_path(results, tmp_path, browser):
    page = write_show(results, "escape", out=tmp_path / "escape.html")
    url = page.as_uri() + "#ui=0"  # no text panel over the scene
    browser.open(url)
    assert browser.evaluate("document.querySelectorAll('canvas').length") == 1
    assert browser.evaluate("performance.getEntriesByType('resource').length") == 0  # nothing loaded but the page
    centroids = []
    for t in (0.0, 1.0):
        assert browser.set_time(t) == t and browser.evaluate("window.cageplanView.playing()") is False
        pixels = _object_pixels(browser.screenshot(tmp_path / f"t{t}.png"))
        assert len(pixels) > 300, f"object hardly visible at t={t}: {len(pixels)} pixels"
        centroids.append(pixels.mean(axis=0))
    shift = float(np.linalg.norm(centroids[1] - centroids[0]))
    assert shift > 60, f"the object moved {shift:.1f} px between t=0 and t=1"
    assert browser.problems(url) == []


def test_the_report_renders_in_chromium_and_the_hash_picks_the_cage_and_time(results, tmp_path, browser):
    page = write_report(results, out=tmp_path / "report.html")
    url = page.as_uri() + "#cage=caged&t=0.25"
    browser.open(url)
    assert browser.evaluate("[cageplanView.current(), cageplanView.time(), cageplanView.playing()]") == [
        "caged",
        0.25,
        False,
    ]
    assert browser.evaluate("document.documentElement.getAttribute('data-cage')") == "caged"
    assert browser.evaluate("cageplanView.select('escape') && document.getElementById('cp-cage').value") == "escape"
    assert browser.problems(url) == []
