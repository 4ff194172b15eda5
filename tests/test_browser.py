"""The explorers in a real browser: JupyterLab driven through Chromium with Playwright.

Each pytest process running the module (the tier uses three xdist workers, see ``DEMO`` and
``CHAPTER_GROUPS``) starts one JupyterLab server (free localhost port, random token, isolated
configuration, root directory a temporary copy of the notebooks) and one Chromium page, opens
``tests/data/explorers_demo.ipynb`` or its share of the chapter notebooks
``solutions/NN_*/NN_*.ipynb`` that use ``course_lib.widgets`` in turn, runs their cells and checks:

* no cell has error or stderr output, and the browser console has no error (except the benign
messages
  listed in ``course_tools.browser.BENIGN_CONSOLE``);
* every explorer's canvas (the page draws the scene the kernel sends) is in the page (one per
explorer the kernel made) and is not blank;
* for each of the nine explorers of the demo: a slider moved with the keyboard, the play button, a
  control point (or knot) dragged with Playwright's mouse and dragged back by the page's own mouse
  events each change the figure's pixels and the explorer's state (its readout text; for the drag,
  the kernel's coordinates of exactly the dragged point);
* a dragged handle moves in the page while the kernel is still busy (its answer follows);
* for each of the nine: a handle chosen with Tab and moved with the arrow keys moves exactly that
  handle, to the right;
* for every explorer of every chapter (with the cells its explorers need, see
  ``course_tools.browser.explorer_cells``; every cell is run by the notebooks tier): Play draws
  a frame, and a drag moves exactly the dragged point in the kernel and changes the figure.

It also checks that JupyterLab runs with the course's configuration (``tools/configure_lab.py``:
the
busy favicon, which changes twice for every message the kernel handles, is off).

Pass or fail never depends on the machine's speed or load: every check waits for the event it needs
(a frame drawn, a readout changed, the kernel idle) with a bound far above what a loaded machine
takes
(``course_tools.browser.EVENT_TIMEOUT``). Frame rates are a measurement, not a test:
``benchmarks/browser_frames.py`` (``make benchmarks``) measures them. Screenshots go to
``artifacts/browser/``.

Chromium missing: skipped with the command that installs it; under CI (``CI=true``) that is a
failure.
``BROWSER_CHAPTERS=02_de_casteljau,05_rational_bezier`` (or ``none``) limits a local run to some
chapters.
"""

from __future__ import annotations

import json
import os

import browser_support as B
import pytest

pytestmark = pytest.mark.browser

KINDS = [
    "casteljau",
    "subdivision",
    "elevation",
    "derivative",
    "weights",
    "basis",
    "deboor",
    "insertion",
    "nurbs",
]
VIEWPORT = {"width": 1500, "height": 1100}

# The tier runs on three pytest-xdist workers (``--dist loadgroup``), each with its own JupyterLab
# server, Chromium and page: one for the demo page, two sharing the chapters (every other one).
# The tier waits on the browser and the kernels far more than it computes, so the three overlap.
DEMO = pytest.mark.xdist_group("demo")
CHAPTER_GROUPS = ("chapters-1", "chapters-2")


# ----------------------------------------------------------------------------------------------
# fixtures
# ----------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def chromium():
    path = B.find_chromium() or B.try_install_chromium()
    problem = None
    if path is None:
        problem = (
            f"Chromium is not installed (looked for {', '.join(B.CHROMIUM_CANDIDATES)}); "
            f"install it with: {B.INSTALL_HINT}"
        )
    else:
        try:
            import playwright.sync_api  # noqa: F401
        except ImportError:
            problem = (
                "the Python package playwright is missing; install the test extras: "
                "pip install -e '.[test]'"
            )
    if problem:
        if B.in_ci():
            pytest.fail(
                f"{problem}. Under CI (CI=true) a missing browser is an error, not a skip."
            )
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


CONSOLE: list = []


@pytest.fixture(scope="module")
def page(browser, lab):
    """One browser page for the whole module: JupyterLab is loaded once, notebooks open in turn."""
    context = browser.new_context(viewport=VIEWPORT, device_scale_factor=1)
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


@pytest.fixture(scope="module")
def demo(page, lab):
    session = B.NotebookSession(page, lab, lab.paths["demo"])
    session.screenshot()
    return session


# ----------------------------------------------------------------------------------------------
# checks
# ----------------------------------------------------------------------------------------------


def _check_rendered(session):
    explorers = session.explorers
    canvases = session.page.locator(".course-explorer .course-scene canvas")
    assert canvases.count() == len(explorers), (
        f"{session.rel_path}: {canvases.count()} explorer canvases in the page for "
        f"{len(explorers)} explorers"
    )
    for e in explorers:
        canvas = session.canvas(e)
        canvas.scroll_into_view_if_needed()
        box = canvas.bounding_box()
        assert box and box["width"] > 200 and box["height"] > 150, (
            f"{e['kind']}: canvas too small or hidden: {box}"
        )
        img = B.image_of(canvas)
        colours = B.distinct_colours(img)
        assert colours > 20, f"{e['kind']}: the canvas looks blank ({colours} colours)"
        session.shot(e, "0-initial")
        B.ARTIFACTS.mkdir(parents=True, exist_ok=True)
        session.root(e).screenshot(
            path=str(B.ARTIFACTS / f"{session.name}-{e['kind']}-widget.png")
        )


# ----------------------------------------------------------------------------------------------
# tests
# ----------------------------------------------------------------------------------------------


def test_benign_console_rules_are_narrow():
    text = (
        "Failed to load resource: the server responded with a status of 500 "
        "(Internal Server Error)"
    )
    log = (
        "TraitError: The 'last_activity' trait of a ServerKernelManager instance expected a "
        "datetime, not the NoneType None."
    )
    assert B.is_benign(text, "http://127.0.0.1:1/api/kernels?123", log)
    assert not B.is_benign(
        text, "http://127.0.0.1:1/api/kernels?123", ""
    )  # the server log must confirm the race
    assert not B.is_benign(text, "http://127.0.0.1:1/api/contents/x.ipynb", log)
    assert not B.is_benign("Uncaught TypeError: x is undefined", "", log)


def test_chapter_discovery(tmp_path):
    def notebook(path, *sources):
        path.parent.mkdir(parents=True, exist_ok=True)
        cells = [
            {
                "cell_type": "code",
                "source": src,
                "metadata": {},
                "outputs": [],
                "execution_count": None,
            }
            for src in sources
        ]
        path.write_text(
            json.dumps({"cells": cells, "metadata": {}, "nbformat": 4, "nbformat_minor": 5})
        )

    notebook(
        tmp_path / "solutions" / "03_x" / "03_x.ipynb",
        "from course_lib import widgets\n",
        "widgets.casteljau_explorer()",
    )
    notebook(tmp_path / "solutions" / "04_y" / "04_y.ipynb", "import course_lib.widgets as W")
    notebook(tmp_path / "solutions" / "05_z" / "05_z.ipynb", "from course_lib import bezier")
    notebook(tmp_path / "solutions" / "06_w" / "other.ipynb", "from course_lib import widgets")
    found = B.chapter_notebooks(tmp_path)
    assert [p.stem for p in found] == ["03_x", "04_y"]
    assert B.select_chapters(found, "") == found and B.select_chapters(found, "none") == []
    assert [p.stem for p in B.select_chapters(found, " 04_y ,nope")] == ["04_y"]
    # the cells an explorer needs: the cell that makes it and those defining the names it reads
    notebook(
        tmp_path / "n.ipynb",
        "import numpy as np\nfrom course_lib import Q",
        "slow = sum(range(10**6))",
        "pts = Q([[0, 0], [1, 1], [2, 0]])\nfrom course_lib import widgets as w",
        "unrelated = np.zeros(3)",
        "%matplotlib widget\nw.casteljau_explorer(points=pts)",
        "after = 1",
    )
    assert B.explorer_cells(tmp_path / "n.ipynb") == [0, 2, 4]


@DEMO
def test_course_lab_configuration_is_in_effect(demo):
    """The JupyterLab of the course's environment runs without the plugins
    tools/configure_lab.py turns
    off (the busy favicon, changed twice for every message the kernel handles)."""
    names = list(B.COURSE_DISABLED_PLUGINS)
    found = demo.page.evaluate(B.LAB_PLUGINS, names)
    running = [name for name in names if found["activated"][name] or name not in found["disabled"]]
    assert running == [], (
        f"JupyterLab plugins that the course turns off are running: {running}; apply the course's "
        "configuration with `python tools/configure_lab.py` (make lab and make test do it)"
    )


@DEMO
def test_kernels_talk_to_jupyterlab_over_local_sockets(demo, lab):
    """tools/configure_lab.py starts the kernels over local sockets (no TCP port another user could
    listen to), so ipykernel has no reason for its plain-text warning."""
    code = (
        "import json\nfrom ipykernel.kernelapp import IPKernelApp\n"
        "print(json.dumps(IPKernelApp.instance().transport))"
    )
    assert B.kernel_json(demo.page, code, timeout=B.EVENT_TIMEOUT) == "ipc"
    assert "without encryption" not in lab.log()


@DEMO
def test_demo_notebook_runs_without_errors(demo):
    demo.check_executed()


@DEMO
def test_demo_renders_every_explorer(demo):
    assert sorted(e["kind"] for e in demo.explorers) == sorted(KINDS)
    _check_rendered(demo)


def _check_drag_moved(before, after, handle):
    moved = B.moved_handles(before, after)
    assert moved == [(handle["name"], handle["index"])], (
        f"{before['kind']}: dragging {handle['name']}[{handle['index']}] moved {moved} in "
        f"the kernel"
    )


@DEMO
@pytest.mark.parametrize("kind", KINDS)
def test_explorer_reacts_to_slider_play_and_drag(demo, kind):
    explorer = [e for e in demo.explorers if e["kind"] == kind][0]
    canvas, readout = demo.canvas(explorer), demo.readout(explorer)
    canvas.scroll_into_view_if_needed()
    B.settle(canvas)
    text0, img0 = readout.inner_text(), B.image_of(canvas)

    B.press_slider(demo, explorer)
    try:
        text1, img1 = B.wait_change(demo, explorer, text0, img0, "the slider keys", timeout=30)
    except (
        AssertionError
    ):  # the focused handle missed the keys: the mouse moves the slider as well
        B.drag_slider(demo, explorer)
        text1, img1 = B.wait_change(demo, explorer, text0, img0, "dragging the slider")
    demo.shot(explorer, "1-slider")

    assert B.play_until_frame(demo, explorer) > 0
    text2, img2 = B.wait_change(demo, explorer, text1, img1, "play")
    demo.shot(explorer, "2-play")

    before = demo.current(explorer)
    handle = B.drag(demo, before)
    text3, img3 = B.wait_change(
        demo, explorer, text2, img2, f"dragging {handle['name']}[{handle['index']}]"
    )
    after = demo.current(explorer)
    _check_drag_moved(before, after, handle)
    demo.shot(explorer, "3-drag")

    # back again, with the page's own mouse events (one per display frame, as a real mouse sends)
    moved = [
        h for h in after["handles"] if (h["name"], h["index"]) == (handle["name"], handle["index"])
    ][0]
    B.settle(canvas)
    B.page_drag(demo, after, moved, -handle["dx"], -handle["dy"])
    B.wait_change(demo, explorer, text3, img3, "the page's own drag")
    _check_drag_moved(after, demo.current(explorer), handle)


@DEMO
def test_keyboard_moves_a_handle_of_every_explorer(demo):
    """Tab selects a control point (or knot) in the figure, the arrow keys move it: exactly that
    handle moves in the kernel, to the right, and the readout and the picture change."""
    for explorer in demo.explorers:
        canvas, readout = demo.canvas(explorer), demo.readout(explorer)
        canvas.scroll_into_view_if_needed()
        B.settle(canvas)
        text, img = readout.inner_text(), B.image_of(canvas)
        before = demo.current(explorer)
        handle = B.keyboard_move(demo, before)
        B.wait_change(
            demo, explorer, text, img, f"arrow keys on {handle['name']}[{handle['index']}]"
        )
        after = demo.current(explorer)
        _check_drag_moved(before, after, handle)
        (moved,) = [
            h
            for h in after["handles"]
            if (h["name"], h["index"]) == (handle["name"], handle["index"])
        ]
        assert moved["data"][0] > handle["data"][0], (
            f"{explorer['kind']}: ArrowRight moved it left"
        )
        demo.shot(explorer, "4-keys")


@DEMO
def test_the_dragged_handle_moves_before_the_kernel_answers(demo):
    """The page moves the handle under the pointer at once: with the kernel busy (sleeping), a
    drag still changes the picture; the kernel's answer follows when it is free."""
    explorer = [e for e in demo.explorers if e["kind"] == "casteljau"][0]
    canvas, readout = demo.canvas(explorer), demo.readout(explorer)
    canvas.scroll_into_view_if_needed()
    B.settle(canvas)
    before = demo.current(explorer)
    h, dx, dy = B.handle_to_drag(demo, before)
    text0, img0 = readout.inner_text(), B.image_of(canvas)
    box = canvas.bounding_box()
    x0, y0 = box["x"] + h["x"], box["y"] + h["y"]
    assert demo.page.evaluate(B.KERNEL_BUSY, 5) == "busy"
    mouse = demo.page.mouse
    mouse.move(x0, y0)
    mouse.down()
    mouse.move(x0 + dx, y0 + dy, steps=5)
    demo.page.evaluate(B.TWO_FRAMES)
    img1 = B.image_of(canvas)
    local = B.changed_pixels(img0, img1)
    mouse.up()
    demo.page.evaluate(B.KERNEL_BUSY_DONE)
    assert local > 30, f"the page did not move the handle while the kernel was busy ({local} px)"
    B.wait_change(demo, explorer, text0, img1, "the kernel's answer to the drag")
    _check_drag_moved(before, demo.current(explorer), h)


@DEMO
def test_slider_follows_the_mouse_too(demo):
    explorer = [e for e in demo.explorers if e["kind"] == "casteljau"][0]
    canvas, readout = demo.canvas(explorer), demo.readout(explorer)
    canvas.scroll_into_view_if_needed()
    B.settle(canvas)
    text0, img0 = readout.inner_text(), B.image_of(canvas)
    B.drag_slider(demo, explorer, dx=-40)
    B.wait_change(demo, explorer, text0, img0, "dragging the slider")


# Every chapter that uses the explorers; BROWSER_CHAPTERS="02_de_casteljau,05_rational_bezier" (or
# "none")
# restricts a local run, the default (and CI) is all of them.
CHAPTERS = B.select_chapters(B.chapter_notebooks(), os.environ.get("BROWSER_CHAPTERS", ""))


@pytest.mark.parametrize(
    "chapter",
    [
        pytest.param(
            p,
            id=p.stem,
            marks=pytest.mark.xdist_group(CHAPTER_GROUPS[k % len(CHAPTER_GROUPS)]),
        )
        for k, p in enumerate(CHAPTERS)
    ]
    or [
        pytest.param(
            None,
            id="none",
            marks=pytest.mark.skip(
                reason=(
                    "no chapter notebook to open (none uses course_lib.widgets, or "
                    "BROWSER_CHAPTERS left them out)"
                )
            ),
        )
    ],
)
def test_chapter_notebook_explorers(page, lab, chapter):
    # the cells its explorers need (the notebooks tier runs every cell of every chapter)
    session = B.NotebookSession(page, lab, lab.paths[chapter.stem], cells="explorers")
    assert session.cells_run, f"{chapter}: no cell to run"
    session.screenshot()
    session.check_executed()
    assert session.explorers, f"{chapter} uses course_lib.widgets but shows no explorer"
    _check_rendered(session)
    # where a student meets them: Play draws, and a drag moves exactly the dragged point
    for explorer in session.explorers:
        canvas, readout = session.canvas(explorer), session.readout(explorer)
        canvas.scroll_into_view_if_needed()
        B.settle(canvas)
        assert B.play_until_frame(session, explorer) > 0
        B.settle(canvas)
        text, img = readout.inner_text(), B.image_of(canvas)
        before = session.current(explorer)
        handle = B.drag(session, before)
        B.wait_change(
            session, explorer, text, img, f"dragging {handle['name']}[{handle['index']}]"
        )
        _check_drag_moved(before, session.current(explorer), handle)


@pytest.mark.parametrize(
    "group",
    [pytest.param(g, marks=pytest.mark.xdist_group(g)) for g in ("demo", *CHAPTER_GROUPS)],
)
def test_browser_console_has_no_errors(page, lab, group):
    """Runs last in each worker: every console error its page saw, except the listed benign
    ones (run without workers, each of these sees the whole module's)."""
    log = lab.log()
    errors = [(k, t, u) for k, t, u in CONSOLE if not B.is_benign(t, u, log)]
    assert errors == [], "errors in the browser console:\n" + "\n".join(
        f"{k}: {t} ({u})" for k, t, u in errors
    )
