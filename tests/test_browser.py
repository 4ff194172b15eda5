"""The explorers in a real browser: JupyterLab driven through Chromium with Playwright.

The test starts JupyterLab on a free localhost port (random token, isolated configuration, root directory
a temporary copy of the notebooks), opens ``tests/data/explorers_demo.ipynb`` and every chapter notebook
``solutions/NN_*/NN_*.ipynb`` that uses ``course_lib.widgets``, runs all cells and checks:

* no cell has error or stderr output, and the browser console has no error (except the benign messages
  listed in ``browser_support.BENIGN_CONSOLE``);
* every explorer's ipympl canvas is in the page (one per explorer the kernel made) and is not blank;
* for each of the nine explorers of the demo: a slider moved with the keyboard, the play button, and a
  control point (or knot) dragged with the mouse each change the figure's pixels and the explorer's state
  (its readout text; for the drag, the kernel's coordinates of exactly the dragged point).

It also checks that JupyterLab runs with the course's configuration (``tools/configure_lab.py``: the
busy favicon, which changes twice for every message the kernel handles, is off).

While playing and while dragging it counts the images ipympl draws on the canvas and prints frames per
second (a measurement, asserted only to be > 0). The drag is the page's own: one mouse event per display
frame, the pointer going back and forth along a segment of about 30 px at 120-150 px/s, with snapping
off, so that every move ipympl passes on (one per 33 ms) puts the point somewhere new. A slower pointer
would measure the pointer: ipympl reads whole pixels, and a point that moves less than a pixel between
two moves is not redrawn. Each explorer is dragged three times (there, back, there again); the tables
give the median and the lowest. The rates are printed for the nine explorers of the demo page and for every
explorer of every chapter notebook (fewer explorers per page, as a student meets them); the figures also
go to ``artifacts/browser/frame_rates.json``. Screenshots go to ``artifacts/browser/``.

Chromium missing: skipped with the command that installs it; under CI (``CI=true``) that is a failure.
``BROWSER_CHAPTERS=02_de_casteljau,05_rational_bezier`` (or ``none``) limits a local run to some chapters.
"""

from __future__ import annotations

import json
import math
import os
import re
import statistics
import time

import pytest

import browser_support as B

pytestmark = pytest.mark.browser

KINDS = ["casteljau", "subdivision", "elevation", "derivative", "weights", "basis", "deboor", "insertion", "nurbs"]
VIEWPORT = {"width": 1500, "height": 1100}
FRAME_RATES: dict = {}
CHAPTER_RATES: list = []
LAB_CONFIG: dict = {}


# ----------------------------------------------------------------------------------------------
# fixtures
# ----------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def chromium():
    path = B.find_chromium() or B.try_install_chromium()
    problem = None
    if path is None:
        problem = (f"Chromium is not installed (looked for {', '.join(B.CHROMIUM_CANDIDATES)}); "
                   f"install it with: {B.INSTALL_HINT}")
    else:
        try:
            import playwright.sync_api  # noqa: F401
        except ImportError:
            problem = "the Python package playwright is missing; install the test extras: pip install -e '.[test]'"
    if problem:
        if B.in_ci():
            pytest.fail(f"{problem}. Under CI (CI=true) a missing browser is an error, not a skip.")
        pytest.skip(problem)
    return path


@pytest.fixture(scope="module")
def lab(chromium, tmp_path_factory):
    root = tmp_path_factory.mktemp("lab-root")
    work = tmp_path_factory.mktemp("lab-work")
    paths = B.copy_notebooks(root, B.chapter_notebooks())
    server = B.JupyterLab(root, work)
    server.start()
    server.paths = paths
    yield server
    server.stop()


@pytest.fixture(scope="module")
def browser(chromium):
    from playwright.sync_api import sync_playwright

    pw = sync_playwright().start()
    try:
        b = pw.chromium.launch(executable_path=chromium, args=B.CHROMIUM_ARGS, timeout=120_000)
    except Exception:
        pw.stop()
        raise
    yield b
    try:
        b.close()
    finally:
        pw.stop()


@pytest.fixture(scope="module", autouse=True)
def frame_report(request):
    yield
    if not FRAME_RATES and not CHAPTER_RATES:
        return
    B.ARTIFACTS.mkdir(parents=True, exist_ok=True)
    (B.ARTIFACTS / "frame_rates.json").write_text(json.dumps({"demo": FRAME_RATES, "chapters": CHAPTER_RATES,
                                                              "lab": LAB_CONFIG}, indent=1))
    lines = ["", "browser frame rates (canvas images per second, Chromium + JupyterLab on this machine)"]
    lines += [f"JupyterLab {key}: {value}" for key, value in LAB_CONFIG.items()]
    if FRAME_RATES:
        lines.append("the demo notebook, all nine explorers in one page:")
        lines.append(f"  {'explorer':31s} {'play':>8s} {'drag':>8s} {'lowest':>8s} {'mouse moves/s':>14s} {'new pixels/s':>13s}")
        lines += _rate_rows([(kind, kind, FRAME_RATES[kind]) for kind in KINDS if kind in FRAME_RATES])
    if CHAPTER_RATES:
        lines.append("the chapter notebooks, where the course embeds them:")
        lines.append(f"  {'chapter, explorer':31s} {'play':>8s} {'drag':>8s} {'lowest':>8s} {'mouse moves/s':>14s} {'new pixels/s':>13s}")
        lines += _rate_rows([(f"{r['chapter'][:17]}, {r['kind']}", r["kind"], r) for r in CHAPTER_RATES])
    lines.append("  (elevation: Play shows one more elevation every 0.5 s by design; drag: snapping off, the page")
    lines.append(f"   moves the mouse once per display frame, back and forth {DRAG_SWEEPS} times over 2 s; ipympl passes")
    lines.append(f"   at most one move per 33 ms to the kernel; drag: the median of {DRAG_REPS} such drags, lowest: the")
    lines.append("   lowest of them; 'new pixels/s': how often the pointer reached a new pixel)")
    reporter = request.config.pluginmanager.get_plugin("terminalreporter")
    capture = request.config.pluginmanager.get_plugin("capturemanager")
    with capture.global_and_fixture_disabled():
        for line in lines:
            if reporter is not None:
                reporter.write_line(line)
            else:  # pragma: no cover
                print(line)


def _rate_rows(rows):
    """Table rows from (label, kind, rates); the median of Play leaves out the elevation explorer,
    whose Play adds one elevation every 0.5 s on purpose."""
    out = [f"  {label:31s} {r['play']:8.1f} {r['drag']:8.1f} {r['drag_lowest']:8.1f} {r['moves']:14.1f} {r['pixels']:13.1f}"
           for label, _kind, r in rows]
    plays = [r["play"] for _label, kind, r in rows if kind != "elevation"]
    drags = [r["drag"] for _label, _kind, r in rows]
    if plays and drags:
        out.append(f"  {'median (Play: no elevation)':31s} {statistics.median(plays):8.1f}"
                   f" {statistics.median(drags):8.1f}")
    return out


CONSOLE: list = []


@pytest.fixture(scope="module")
def page(browser, lab):
    """One browser page for the whole module: JupyterLab is loaded once, notebooks open in turn."""
    context = browser.new_context(viewport=VIEWPORT, device_scale_factor=1)
    context.add_init_script(B.FRAME_COUNTER)
    pg = context.new_page()
    pg.set_default_timeout(90_000)

    def on_console(msg):
        if msg.type == "error":
            CONSOLE.append(("console", msg.text, (msg.location or {}).get("url", "")))

    pg.on("console", on_console)
    pg.on("pageerror", lambda err: CONSOLE.append(("pageerror", str(err), "")))
    yield pg
    try:
        context.close()
    except Exception:  # pragma: no cover - the browser may already be gone
        pass


class NotebookSession:
    """One notebook open in the page (the previous one is closed and its kernel shut down), all cells run."""

    def __init__(self, page, lab, rel_path):
        self.page = page
        self.lab = lab
        self.rel_path = rel_path
        self.name = rel_path.split("/")[-1].removesuffix(".ipynb")
        lab.start_kernel_for(rel_path)
        B.open_notebook(page, lab, rel_path)
        self.page.evaluate(B.RUN_ALL)
        self.state = B.wait_until_idle(self.page)
        self.problems = self.page.evaluate(B.OUTPUT_PROBLEMS)
        self.unexecuted = [i for i, p in enumerate(self.state["prompts"]) if not re.fullmatch(r"\[\d+\]:", p)]
        self.explorers = []
        if not self.problems and not self.unexecuted:
            self.explorers = B.wait_for(self._all_rendered, 120, interval=0.5,
                                        message="every explorer's canvas to be drawn")

    def check_executed(self):
        assert self.problems == [], f"error or stderr output in {self.rel_path}:\n" + "\n---\n".join(self.problems)
        assert self.unexecuted == [], f"{self.rel_path}: code cells {self.unexecuted} were not executed"

    def _all_rendered(self):
        explorers = self.describe()
        for e in explorers:
            canvas = self.canvas(e)
            if canvas.count() == 0 or B.frames(canvas) < 1:
                return None
        return explorers

    def describe(self):
        return B.kernel_json(self.page, B.DESCRIBE_CODE)

    def root(self, explorer):
        return self.page.locator(f".{explorer['css_class']}")

    def canvas(self, explorer):
        return self.root(explorer).locator(".jupyter-matplotlib-canvas-div canvas").first

    def readout(self, explorer):
        return self.root(explorer).locator(".explorer-readout").first

    def shot(self, explorer, step):
        B.ARTIFACTS.mkdir(parents=True, exist_ok=True)
        self.canvas(explorer).screenshot(path=str(B.ARTIFACTS / f"{self.name}-{explorer['kind']}-{step}.png"))

    def screenshot(self):
        self.page.screenshot(path=str(_artifact(f"{self.name}-page.png")), full_page=True)


@pytest.fixture(scope="module")
def demo(page, lab):
    session = NotebookSession(page, lab, lab.paths["demo"])
    session.screenshot()
    return session


def _artifact(name):
    B.ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return B.ARTIFACTS / name


# ----------------------------------------------------------------------------------------------
# checks
# ----------------------------------------------------------------------------------------------


def _check_rendered(session):
    explorers = session.explorers
    canvases = session.page.locator(".course-explorer .jupyter-matplotlib-canvas-div")
    assert canvases.count() == len(explorers), (
        f"{session.rel_path}: {canvases.count()} ipympl canvases in the page for {len(explorers)} explorers"
    )
    for e in explorers:
        canvas = session.canvas(e)
        canvas.scroll_into_view_if_needed()
        box = canvas.bounding_box()
        assert box and box["width"] > 200 and box["height"] > 150, f"{e['kind']}: canvas too small or hidden: {box}"
        img = B.image_of(canvas)
        colours = B.distinct_colours(img)
        assert colours > 20, f"{e['kind']}: the canvas looks blank ({colours} colours)"
        session.shot(e, "0-initial")
        session.root(e).screenshot(path=str(_artifact(f"{session.name}-{e['kind']}-widget.png")))


def _wait_change(session, explorer, before_text, before_img, what, timeout=30):
    """Wait until the readout differs from ``before_text``, the canvas has settled, and return the new state."""
    readout, canvas = session.readout(explorer), session.canvas(explorer)
    B.wait_for(lambda: readout.inner_text() != before_text, timeout, message=f"{explorer['kind']}: readout change after {what}")
    B.settle(canvas)
    text, img = readout.inner_text(), B.image_of(canvas)
    changed = B.changed_pixels(before_img, img)
    assert changed > 30, f"{explorer['kind']}: {what} changed the readout but only {changed} pixels of the figure"
    return text, img


def _slider_handle(session, explorer):
    handle = session.root(explorer).locator(".explorer-main-slider .noUi-handle").first
    assert handle.count() == 1, f"{explorer['kind']}: no main slider handle"
    handle.scroll_into_view_if_needed()
    return handle


def _press_slider(session, explorer, presses=6):
    """Move the main slider with the keyboard (arrow keys on the focused handle)."""
    handle = _slider_handle(session, explorer)
    handle.focus()
    for _ in range(presses):
        session.page.keyboard.press("ArrowRight")
        time.sleep(0.05)


def _drag_slider(session, explorer, dx=40):
    """Move the main slider with the mouse (used when the keyboard did not move it)."""
    box = _slider_handle(session, explorer).bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    mouse = session.page.mouse
    mouse.move(x, y)
    mouse.down()
    for k in range(1, 9):
        mouse.move(x + dx * k / 8, y)
        time.sleep(0.03)
    mouse.up()


def _play(session, explorer, seconds=3.0):
    root, canvas = session.root(explorer), session.canvas(explorer)
    buttons = root.locator(".explorer-play button")
    assert buttons.count() >= 2, f"{explorer['kind']}: play widget without play/pause buttons"
    f0 = B.frames(canvas)
    buttons.nth(0).click()
    t0 = time.monotonic()
    time.sleep(seconds)
    f1, dt = B.frames(canvas), time.monotonic() - t0
    buttons.nth(1).click()  # pause
    return (f1 - f0) / dt


def _handle_to_drag(session, explorer):
    """The handle the tests drag, and by how much: an interior knot (basis) or the second point."""
    handles = [h for h in session.describe() if h["uid"] == explorer["uid"]][0]["handles"]
    assert handles, f"{explorer['kind']}: nothing to drag"
    if explorer["kind"] == "basis":
        # an interior knot with room on its right (a knot is held between its neighbours)
        inner = [h for h in handles[1:-1] if h["data"][0] < handles[h["index"] + 1]["data"][0]]
        assert inner, f"basis: no interior knot can move right: {[h['data'][0] for h in handles]}"
        return inner[len(inner) // 2], 28.0, 0.0
    return (handles[1] if len(handles) > 2 else handles[-1]), 26.0, -22.0


def _drag(session, explorer, steps=60):
    canvas = session.canvas(explorer)
    canvas.scroll_into_view_if_needed()
    h, dx, dy = _handle_to_drag(session, explorer)
    box = canvas.bounding_box()
    x0, y0 = box["x"] + h["x"], box["y"] + h["y"]
    mouse = session.page.mouse
    mouse.move(x0, y0)
    mouse.down()
    mouse.move(x0 + dx, y0 + dy, steps=steps)
    mouse.up()
    return {**h, "dx": dx, "dy": dy}


# how many times the measured drag crosses its segment (28-34 px) in 2 s: 9 gives 120-150 px/s,
# a slow hand; once (15 px/s) the pointer reaches a new pixel only 13-20 times a second, which is then
# all that a drag can show, whatever the explorer's speed
DRAG_SWEEPS = int(os.environ.get("DRAG_SWEEPS", "9"))


def _drag_rate(session, explorer, handle, dx, dy, seconds=2.0, sweeps=None):
    """Frames per second while the page itself drags ``handle`` with one mouse event per display
    frame (Playwright's own mouse waits for each event to be handled, so it cannot say how fast the
    explorer follows a real mouse), the pointer going back and forth ``sweeps`` times between the
    handle and ``(dx, dy)`` away from it (ending there). Snapping is off meanwhile, so that every
    move to a new pixel changes the figure: while snapping, the moves within one grid step leave the
    point where it is and draw nothing.

    Returns frames, mouse moves and moves to a new pixel, each per second."""
    canvas = session.canvas(explorer)
    snapping = B.set_snap(session.page, explorer["uid"], False)
    try:
        B.settle(canvas)
        box = canvas.bounding_box()
        x0, y0 = box["x"] + handle["x"], box["y"] + handle["y"]
        f0 = B.frames(canvas)
        sweeps = DRAG_SWEEPS if sweeps is None else sweeps
        run = canvas.evaluate(f"(c) => ({B.SYNTHETIC_DRAG})([c, {x0}, {y0}, {dx}, {dy}, {seconds * 1000}, {sweeps}])")
        rates = tuple(v / run["seconds"] for v in (B.frames(canvas) - f0, run["moves"], run["changes"]))
    finally:
        B.set_snap(session.page, explorer["uid"], snapping)
    return rates


DRAG_REPS = 3  # drags per explorer, there and back; the table gives their median and the lowest


def _drag_rates(session, explorer, handle, dx, dy, reps=DRAG_REPS):
    """``reps`` drags of the same handle (looked up again before each, where the last one left it),
    alternately by (dx, dy) and back. Returns the frame rate of each drag, and the medians of the
    mouse moves and of the moves to a new pixel per second."""
    canvas = session.canvas(explorer)
    fps, moves, pixels = [], [], []
    for k in range(reps):
        now = [e for e in session.describe() if e["uid"] == explorer["uid"]][0]["handles"]
        current = [h for h in now if (h["name"], h["index"]) == (handle["name"], handle["index"])][0]
        sign = 1 if k % 2 == 0 else -1
        f, m, p = _drag_rate(session, explorer, current, sign * dx, sign * dy)
        fps.append(f)
        moves.append(m)
        pixels.append(p)
        B.settle(canvas)
    return fps, statistics.median(moves), statistics.median(pixels)


def _rates(fps_play, drags, moves, pixels):
    return {"play": round(fps_play, 2), "drag": round(statistics.median(drags), 2), "drag_lowest": round(min(drags), 2),
            "drags": [round(d, 2) for d in drags], "moves": round(moves, 2), "pixels": round(pixels, 2)}


def _check_drag_moved(session, explorer, handle):
    after = [h for h in session.describe() if h["uid"] == explorer["uid"]][0]["handles"]
    before = {(h["name"], h["index"]): h["data"] for h in explorer["handles"]}
    moved = [(h["name"], h["index"]) for h in after
             if (h["name"], h["index"]) in before and not all(math.isclose(a, b, abs_tol=1e-9)
                                                              for a, b in zip(h["data"], before[(h["name"], h["index"])]))]
    assert moved == [(handle["name"], handle["index"])], (
        f"{explorer['kind']}: dragging {handle['name']}[{handle['index']}] moved {moved} in the kernel"
    )


# ----------------------------------------------------------------------------------------------
# tests
# ----------------------------------------------------------------------------------------------


def test_benign_console_rules_are_narrow():
    text = "Failed to load resource: the server responded with a status of 500 (Internal Server Error)"
    log = "TraitError: The 'last_activity' trait of a ServerKernelManager instance expected a datetime, not the NoneType None."
    assert B.is_benign(text, "http://127.0.0.1:1/api/kernels?123", log)
    assert not B.is_benign(text, "http://127.0.0.1:1/api/kernels?123", "")  # the server log must confirm the race
    assert not B.is_benign(text, "http://127.0.0.1:1/api/contents/x.ipynb", log)
    assert not B.is_benign("Uncaught TypeError: x is undefined", "", log)


def test_chapter_discovery(tmp_path):
    def notebook(path, *sources):
        path.parent.mkdir(parents=True, exist_ok=True)
        cells = [{"cell_type": "code", "source": src, "metadata": {}, "outputs": [], "execution_count": None}
                 for src in sources]
        path.write_text(json.dumps({"cells": cells, "metadata": {}, "nbformat": 4, "nbformat_minor": 5}))

    notebook(tmp_path / "solutions" / "03_x" / "03_x.ipynb", "from course_lib import widgets\n", "widgets.casteljau_explorer()")
    notebook(tmp_path / "solutions" / "04_y" / "04_y.ipynb", "import course_lib.widgets as W")
    notebook(tmp_path / "solutions" / "05_z" / "05_z.ipynb", "from course_lib import bezier")
    notebook(tmp_path / "solutions" / "06_w" / "other.ipynb", "from course_lib import widgets")
    found = B.chapter_notebooks(tmp_path)
    assert [p.stem for p in found] == ["03_x", "04_y"]
    assert B.select_chapters(found, "") == found and B.select_chapters(found, "none") == []
    assert [p.stem for p in B.select_chapters(found, " 04_y ,nope")] == ["04_y"]


def test_course_lab_configuration_is_in_effect(demo):
    """The JupyterLab of the course's environment runs without the plugins tools/configure_lab.py turns
    off (the busy favicon, changed twice for every message the kernel handles), so the frame
    rates below are those of the course's configuration."""
    names = list(B.COURSE_DISABLED_PLUGINS)
    found = demo.page.evaluate(B.LAB_PLUGINS, names)
    running = [name for name in names if found["activated"][name] or name not in found["disabled"]]
    assert running == [], (
        f"JupyterLab plugins that the course turns off are running: {running}; apply the course's "
        "configuration with `python tools/configure_lab.py` (make lab and make test do it)")
    LAB_CONFIG["busy favicon"] = "off (the course's configuration, tools/configure_lab.py)"


def test_demo_notebook_runs_without_errors(demo):
    demo.check_executed()


def test_demo_renders_every_explorer(demo):
    assert sorted(e["kind"] for e in demo.explorers) == sorted(KINDS)
    _check_rendered(demo)


@pytest.mark.parametrize("kind", KINDS)
def test_explorer_reacts_to_slider_play_and_drag(demo, kind):
    explorer = [e for e in demo.explorers if e["kind"] == kind][0]
    canvas, readout = demo.canvas(explorer), demo.readout(explorer)
    canvas.scroll_into_view_if_needed()
    B.settle(canvas)
    text0, img0 = readout.inner_text(), B.image_of(canvas)

    _press_slider(demo, explorer)
    try:
        text1, img1 = _wait_change(demo, explorer, text0, img0, "the slider keys", timeout=15)
    except AssertionError:
        _drag_slider(demo, explorer)
        text1, img1 = _wait_change(demo, explorer, text0, img0, "dragging the slider")
    demo.shot(explorer, "1-slider")

    fps_play = _play(demo, explorer)
    text2, img2 = _wait_change(demo, explorer, text1, img1, "play")
    demo.shot(explorer, "2-play")

    explorer = [e for e in demo.describe() if e["uid"] == explorer["uid"]][0]
    handle = _drag(demo, explorer)
    text3, img3 = _wait_change(demo, explorer, text2, img2, f"dragging {handle['name']}[{handle['index']}]")
    _check_drag_moved(demo, explorer, handle)
    demo.shot(explorer, "3-drag")

    # the frame rate while dragging, with a mouse event per display frame; the handle goes back
    explorer = [e for e in demo.describe() if e["uid"] == explorer["uid"]][0]
    moved = [h for h in explorer["handles"] if (h["name"], h["index"]) == (handle["name"], handle["index"])][0]
    B.settle(canvas)
    drags, moves, pixels = _drag_rates(demo, explorer, moved, -handle["dx"], -handle["dy"])
    _wait_change(demo, explorer, text3, img3, "the page's own drag")

    FRAME_RATES[kind] = _rates(fps_play, drags, moves, pixels)
    assert fps_play > 0, f"{kind}: no frame drawn while playing"
    assert min(drags) > 0, f"{kind}: no frame drawn while dragging"


# Every chapter that uses the explorers; BROWSER_CHAPTERS="02_de_casteljau,05_rational_bezier" (or "none")
# restricts a local run, the default (and CI) is all of them.
CHAPTERS = B.select_chapters(B.chapter_notebooks(), os.environ.get("BROWSER_CHAPTERS", ""))


@pytest.mark.parametrize(
    "chapter",
    [pytest.param(p, id=p.stem) for p in CHAPTERS]
    or [pytest.param(None, id="none", marks=pytest.mark.skip(
        reason="no chapter notebook to open (none uses course_lib.widgets, or BROWSER_CHAPTERS left them out)"))],
)
def test_chapter_notebook_explorers(page, lab, chapter):
    session = NotebookSession(page, lab, lab.paths[chapter.stem])
    session.screenshot()
    session.check_executed()
    assert session.explorers, f"{chapter} uses course_lib.widgets but shows no explorer"
    _check_rendered(session)
    # the frame rates where a student meets the explorers: Play, then a drag with a mouse event per
    # display frame (a measurement, like the demo's)
    for explorer in session.explorers:
        canvas = session.canvas(explorer)
        canvas.scroll_into_view_if_needed()
        B.settle(canvas)
        fps_play = _play(session, explorer)
        B.settle(canvas)
        handle, dx, dy = _handle_to_drag(session, explorer)
        drags, moves, pixels = _drag_rates(session, explorer, handle, dx, dy)
        CHAPTER_RATES.append({"chapter": chapter.stem, "kind": explorer["kind"], **_rates(fps_play, drags, moves, pixels)})
        assert fps_play > 0 and min(drags) > 0, f"{chapter.stem}, {explorer['kind']}: no frame drawn"


def test_browser_console_has_no_errors(page, lab):
    """Runs last: every console error seen during the whole module, except the listed benign ones."""
    log = lab.log()
    errors = [(k, t, u) for k, t, u in CONSOLE if not B.is_benign(t, u, log)]
    assert errors == [], "errors in the browser console:\n" + "\n".join(f"{k}: {t} ({u})" for k, t, u in errors)
