"""course_lib.widgets on the kernel side (no browser): building, controls, in-place redraw, dragging,
reset, exact readouts, validation messages, and a headless run of the demo notebook."""

from __future__ import annotations

import pathlib
import re

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
import sympy
from matplotlib.backend_bases import MouseEvent

from course_lib import Q, bezier, bspline, fmt, nurbs, plotting, rational
from course_lib import widgets as W
from course_lib.widgets import base, basis, png

ROOT = pathlib.Path(__file__).resolve().parents[1]
MAKERS = {
    "casteljau": W.casteljau_explorer,
    "subdivision": W.subdivision_explorer,
    "elevation": W.elevation_explorer,
    "derivative": W.derivative_explorer,
    "weights": W.weights_explorer,
    "basis": W.basis_explorer,
    "deboor": W.deboor_explorer,
    "insertion": W.knot_insertion_explorer,
    "nurbs": W.nurbs_explorer,
}
# the main slider of each explorer and a new value for it
MAIN = {
    "casteljau": ("t", 0.25),
    "subdivision": ("tau", 0.3),
    "elevation": ("times", 3),
    "derivative": ("t", 0.7),
    "basis": ("t", 8.0),
    "deboor": ("t", 2.9),
    "insertion": ("value", 2.9),
    "nurbs": ("t", 0.6),
    "weights": ("weights", 2.5),
}


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    for e in W.live_explorers():
        e.close()


def _walk(widget):
    yield widget
    for child in getattr(widget, "children", ()):
        yield from _walk(child)


def _artist_data(a):
    from matplotlib.collections import PolyCollection
    from matplotlib.patches import FancyArrowPatch

    if isinstance(a, PolyCollection):  # its bands are in its paths, its offsets stay 0
        return [np.asarray(p.vertices).copy() for p in a.get_paths()]
    if isinstance(a, FancyArrowPatch):  # its two ends in data coordinates (its path has the head's size in pixels)
        return np.asarray(a._posA_posB, dtype=float).copy()
    for getter in ("get_xydata", "get_offsets", "get_segments", "get_xy", "get_x"):
        if hasattr(a, getter):
            value = getattr(a, getter)()
            if getter == "get_segments":
                return [np.asarray(v).copy() for v in value]
            return np.asarray(value).copy()
    if hasattr(a, "xy"):
        return np.asarray(a.xy).copy()
    raise AssertionError(f"no data getter for {a}")


def _same_data(a, b):
    if isinstance(a, list) or isinstance(b, list):
        return isinstance(a, list) and isinstance(b, list) and len(a) == len(b) and all(
            x.shape == y.shape and np.allclose(x, y, equal_nan=True) for x, y in zip(a, b))
    return a.shape == b.shape and np.allclose(a, b, equal_nan=True)


def _snapshot(e):
    return {k: _artist_data(a) for k, a in e.artists.items()}


def _structure(e):
    return [(ax, list(ax.get_children())) for ax in e.fig.axes]


def _mouse(e, kind, x, y):
    event = MouseEvent(kind, e.canvas, x, y, button=1)
    e.canvas.callbacks.process(kind, event)


def _drag(e, name, index, dx, dy):
    """Press on a handle, move by (dx, dy) display pixels, release; return the target in data coordinates."""
    e.canvas.draw()
    (ax, pts, _), = [(a, p, h) for n, a, p, h in e._handles() if n == name]
    x, y = ax.transData.transform(np.asarray(pts, dtype=float)[index])
    target = ax.transData.inverted().transform((x + dx, y + dy))
    _mouse(e, "button_press_event", x, y)
    _mouse(e, "motion_notify_event", x + dx / 2, y + dy / 2)
    _mouse(e, "motion_notify_event", x + dx, y + dy)
    _mouse(e, "button_release_event", x + dx, y + dy)
    return target


def _same_value(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.asarray(a).shape == np.asarray(b).shape and bool(np.all(np.asarray(a) == np.asarray(b)))
    return a == b


def _state_equal(a, b):
    assert set(a) == set(b)
    for k in a:
        if isinstance(a[k], np.ndarray) or isinstance(b[k], np.ndarray):
            assert np.asarray(a[k]).shape == np.asarray(b[k]).shape and np.all(np.asarray(a[k]) == np.asarray(b[k])), k
        else:
            assert a[k] == b[k], k


# ----------------------------------------------------------------------------------------------
# every explorer
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("kind", list(MAKERS))
def test_explorer_builds_and_displays(kind):
    e = MAKERS[kind]()
    from ipympl.backend_nbagg import Canvas

    assert isinstance(e.canvas, Canvas) and e.canvas.figure is e.fig
    assert e.canvas in list(_walk(e.widget)), "the canvas must be part of the widget"
    assert "course-explorer" in e.widget._dom_classes and f"course-explorer-{e.kind}" in e.widget._dom_classes
    bundle = e._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert e.reset_button in list(_walk(e.widget))
    assert e.readout.value and "explorer-point" in e.readout.value or kind == "elevation"
    assert e in W.live_explorers()
    e.fig.canvas.draw()  # renders headless


@pytest.mark.parametrize("kind", list(MAIN))
def test_main_slider_updates_state_and_artists_in_place(kind):
    e = MAKERS[kind]()
    name, value = MAIN[kind]
    fig, artists, structure = e.fig, dict(e.artists), _structure(e)
    before, state0 = _snapshot(e), e.state()
    if kind == "weights":
        e.controls["weights"][1].value = value
        state0, state1 = {name: state0[name][1]}, {name: e.state()[name][1]}
    else:
        e.controls[name].value = value
        state1 = e.state()
    assert float(state1[name]) == pytest.approx(value), "the slider must set the state"
    assert e.fig is fig and all(e.artists[k] is a for k, a in artists.items()), "artists must be updated in place"
    assert _structure(e) == structure, "no artist may be added or removed"
    after = _snapshot(e)
    assert any(not _same_data(before[k], after[k]) for k in before), "no artist changed"
    assert not _same_value(state0[name], state1[name])


@pytest.mark.parametrize("kind", list(MAKERS))
def test_play_moves_the_explorer(kind):
    e = MAKERS[kind]()
    play = e.controls["play"]
    text0, before = e.readout.value, _snapshot(e)
    play.value = (play.value + play.max // 3 + 1) % (play.max + 1)
    assert e.readout.value != text0
    after = _snapshot(e)
    assert any(not _same_data(before[k], after[k]) for k in before)


@pytest.mark.parametrize("kind", ["casteljau", "deboor", "weights"])
def test_play_is_timed_by_the_kernel(kind):
    e = MAKERS[kind]()
    play = e.controls["play"]
    assert play.interval >= 10**9, "the front end must not step the Play widget itself"
    play.playing = True
    assert e._play_timer is not None and e._animating and e._playing
    assert e._play_timer.interval == e._frame_interval <= 50
    state0 = e.state()
    k = play.value
    e._tick()
    state1 = e.state()
    assert play.value == k + 1 and not all(_same_value(state0[n], state1[n]) for n in state0)
    play.value = play.max
    e._tick()
    assert play.value == play.min, "Play repeats: after the last step comes the first"
    play.playing = False
    assert not e._animating and not e._playing


def test_frames_are_pushed_at_most_every_min_frame_while_animating(monkeypatch):
    e = W.casteljau_explorer()
    drawn, idle = [], []
    monkeypatch.setattr(e.canvas, "draw", lambda: drawn.append(e.canvas._force_full))
    monkeypatch.setattr(e.canvas, "draw_idle", lambda: idle.append(1))
    e.update(t=Q("0.3"))
    assert idle and not drawn, "without an animation the browser asks for the frame"
    e._animating = True
    e._last_frame = 0.0
    e.update(t=Q("0.4"))
    assert drawn == [True], "a pushed frame is a full image (the browser may skip frames)"
    e.update(t=Q("0.5"))
    assert len(drawn) == 1 and e._pending_frame is not None, "the second frame within MIN_FRAME_S waits"
    e.update(t=Q("0.6"))
    assert e._pending_frame is not None and len(drawn) == 1, "one pending frame at most"
    e._deferred_frame()
    assert len(drawn) == 2 and e._pending_frame is None


def _compressors():
    import zlib

    out = [pytest.param(zlib.compress, id="zlib")]
    try:
        from isal.isal_zlib import compress
    except ImportError:  # pragma: no cover
        out.append(pytest.param(None, id="isal", marks=pytest.mark.skip(reason="isal is not installed")))
    else:
        out.append(pytest.param(compress, id="isal"))
    return out


@pytest.mark.parametrize("compress", _compressors())
@pytest.mark.parametrize("level", [0, 1, 3])
@pytest.mark.parametrize("channels", [3, 4])
def test_png_frames_decode_to_the_same_pixels(channels, level, compress, monkeypatch):
    import io

    from PIL import Image

    monkeypatch.setattr(png, "_DEFLATE", compress)
    rng = np.random.default_rng(5)
    pixels = rng.integers(0, 256, size=(7, 11, channels), dtype=np.uint8)
    pixels[2:5, 3:9] = 255  # a flat patch, as in the figures
    decoded = np.asarray(Image.open(io.BytesIO(png.encode_png(pixels, level))))
    assert decoded.shape == pixels.shape and np.array_equal(decoded, pixels)
    if channels == 4:  # and an explorer's frame, which is mostly flat
        e = W.derivative_explorer()
        e.canvas.draw()
        frame = np.asarray(e.canvas.get_renderer().buffer_rgba())
        assert np.array_equal(np.asarray(Image.open(io.BytesIO(png.encode_png(frame, level)))), frame)


def test_frames_use_isal_when_it_is_installed(monkeypatch):
    pytest.importorskip("isal")
    from isal.isal_zlib import compress

    monkeypatch.setattr(png, "_DEFLATE", None)
    assert png.deflate_function() is compress


@pytest.mark.parametrize("level", [-1, 4, 1.0, True, "1"])
def test_png_rejects_a_level_outside_0_to_3(level):
    with pytest.raises(ValueError, match="integer from 0 to 3; got"):
        png.encode_png(np.zeros((2, 2, 3), dtype=np.uint8), level)


@pytest.mark.parametrize("bad", [np.zeros((2, 2, 3), dtype=float), np.zeros((2, 2), dtype=np.uint8),
                                 np.zeros((2, 2, 2), dtype=np.uint8), np.zeros((0, 2, 3), dtype=np.uint8)])
def test_png_rejects_what_is_not_an_rgb_or_rgba_image(bad):
    with pytest.raises(ValueError, match="non-empty uint8 array of shape"):
        png.encode_png(bad)


def test_canvas_frames_are_the_full_figure_or_its_changed_pixels(monkeypatch):
    import io

    from PIL import Image

    e = W.casteljau_explorer()
    sent = []
    monkeypatch.setattr(e.canvas, "send_binary", lambda data: sent.append((e.canvas._image_mode, data)))
    e.canvas._force_full = True
    e.canvas.draw()
    before = np.asarray(e.canvas.get_renderer().buffer_rgba()).copy()
    mode, data = sent[-1]
    full = Image.open(io.BytesIO(data))
    assert mode == "full" and np.array_equal(np.asarray(full), before)
    e.update(t=Q("0.9"))
    e.canvas.draw()
    after = np.asarray(e.canvas.get_renderer().buffer_rgba())
    mode, data = sent[-1]
    diff = np.asarray(Image.open(io.BytesIO(data)))
    assert mode == "diff" and diff.shape == after.shape
    changed = np.any(after != before, axis=2)
    assert changed.any() and np.array_equal(diff[changed], after[changed])
    assert not diff[~changed].any(), "unchanged pixels are 0 in a diff image"


def test_pointer_messages_are_not_sent_to_a_hidden_footer():
    e = W.casteljau_explorer()
    e.canvas.draw()
    (ax, pts, _), = [(a, p, h) for n, a, p, h in e._handles() if n == "points"]
    x, y = ax.transData.transform(np.asarray(pts, dtype=float)[1])
    assert not e.canvas.footer_visible
    _mouse(e, "motion_notify_event", x + 3, y + 3)
    assert e.canvas._message == "", "a hidden footer gets no pointer coordinates"
    e.canvas.footer_visible = True
    _mouse(e, "motion_notify_event", x + 4, y + 4)
    assert "(x, y) =" in e.canvas._message, "a visible footer shows them, as in ipympl"


def test_readout_and_controls_catch_up_at_the_end_of_an_animation():
    e = W.casteljau_explorer()
    play = e.controls["play"]
    play.playing = True
    play.value = 10
    play.value = 11  # within READOUT_S of the previous step: readout and slider wait
    assert e._readout_pending is not None and e._sync_pending
    assert "0.11" not in e.readout.value and e.controls["t"].value != pytest.approx(0.11)
    play.playing = False
    assert e._readout_pending is None and not e._sync_pending
    assert e.controls["t"].value == pytest.approx(0.11)
    assert "t = 11/100" in e.readout.value


def test_slider_echoes_are_ignored_while_playing():
    e = W.casteljau_explorer()
    play = e.controls["play"]
    play.playing = True
    play.value = 40
    t_playing = e.state()["t"]
    e.controls["t"].value = 0.12  # what a front end sends back for an earlier frame
    assert e.state()["t"] == t_playing
    play.playing = False
    e.controls["t"].value = 0.12  # a user's move after the animation
    assert e.state()["t"] == Q("0.12")


@pytest.mark.parametrize("kind", [k for k in MAKERS if k != "basis"])
def test_dragging_moves_the_right_control_point(kind):
    e = MAKERS[kind]()
    P0 = np.array([[float(v) for v in row] for row in e.points])
    index = 1
    fig, line = e.fig, e.artists["polygon"]
    target = _drag(e, "points", index, 30, -25)
    P1 = np.array([[float(v) for v in row] for row in e.points])
    moved = [i for i in range(len(P0)) if not np.allclose(P0[i], P1[i])]
    assert moved == [index]
    tolerance = float(e._snap) if e.snap else 1e-9
    assert np.allclose(P1[index], target, atol=tolerance), (P1[index], target)
    assert e.fig is fig and e.artists["polygon"] is line
    assert np.allclose(line.get_xydata()[index], P1[index])
    assert e._drag is None, "the release must end the drag"


def test_drag_with_snap_keeps_points_exact_and_without_gives_floats():
    e = W.casteljau_explorer()
    assert e.snap
    _drag(e, "points", 2, 17, 9)
    assert e.points.dtype == object and fmt(e.state()["point"]).count("/") >= 1
    e.update(snap=False)
    _drag(e, "points", 2, 13, 7)
    assert e.points.dtype == float
    assert re.search(r"C\(t\) = <span class='explorer-point'>\(\d+\.\d+", e.readout.value)


def test_a_move_that_stays_on_the_snapped_point_draws_nothing(monkeypatch):
    e = W.casteljau_explorer()
    assert e.snap
    e.canvas.draw()
    pushed = []
    monkeypatch.setattr(e, "_push_frame", lambda: pushed.append(e.points.copy()))
    monkeypatch.setattr(base, "MIN_FRAME_S", 0.0)
    x, y = e.ax.transData.transform(np.asarray(e.points, dtype=float)[1])
    step = e.ax.transData.transform((float(e._snap), 0))[0] - e.ax.transData.transform((0, 0))[0]
    assert step > 8, "the grid step should be several pixels wide"
    _mouse(e, "button_press_event", x, y)
    readout = e.readout.value
    for k in range(1, 4):  # within a third of a grid step: the point stays where it is
        _mouse(e, "motion_notify_event", x + k * step / 10, y)
    assert pushed == [] and e.readout.value == readout
    _mouse(e, "motion_notify_event", x + step, y)  # one grid step: the point moves, one frame
    assert len(pushed) == 1 and pushed[0][1][0] == e.points[1][0] != W.casteljau_explorer().points[1][0]
    _mouse(e, "button_release_event", x + step, y)
    assert e._drag is None


def test_press_away_from_points_does_not_drag():
    e = W.casteljau_explorer()
    e.canvas.draw()
    P0 = e.points.copy()
    ax = e.ax
    x, y = ax.transAxes.transform((0.02, 0.98))
    _mouse(e, "button_press_event", x, y)
    _mouse(e, "motion_notify_event", x + 40, y - 40)
    _mouse(e, "button_release_event", x + 40, y - 40)
    assert np.all(e.points == P0)


@pytest.mark.parametrize("kind", list(MAKERS))
def test_reset_restores_the_initial_state(kind):
    e = MAKERS[kind]()
    initial, pictures = e.state(), _snapshot(e)
    if kind == "weights":
        e.controls["weights"][1].value = 3.0
    elif kind in MAIN:
        name, value = MAIN[kind]
        e.controls[name].value = value
    if kind == "basis":
        _drag(e, "knots", 3, 20, 0)
    else:
        _drag(e, "points", 0, 20, 15)
    assert e.state().keys() == initial.keys()
    e.reset_button.click()
    now = e.state()
    for key in e._initial:
        a, b = now[key], initial[key]
        if isinstance(a, np.ndarray):
            assert np.all(a == b), key
        else:
            assert a == b, key
    after = _snapshot(e)
    assert all(_same_data(pictures[k], after[k]) for k in pictures)


@pytest.mark.parametrize("kind", list(MAKERS))
def test_update_rejects_unknown_entries_and_bad_values(kind):
    e = MAKERS[kind]()
    state = e.state()
    with pytest.raises(TypeError, match="unknown state entries"):
        e.update(nonsense=1)
    key = "points" if "points" in e._state else "knots"
    with pytest.raises((TypeError, ValueError)):
        e.update(**{key: "abc"})
    _state_equal({k: state[k] for k in e._state}, {k: e.state()[k] for k in e._state})


def test_control_errors_become_messages_not_exceptions():
    e = W.deboor_explorer(degree=2)
    e._from_control(t=100)  # outside the domain
    assert "outside" in e.message.value and "explorer-error" in e.message.value
    assert e.t == sympy.Rational(17, 4)
    e.update(t=5)
    assert e.message.value == ""


# ----------------------------------------------------------------------------------------------
# de Casteljau
# ----------------------------------------------------------------------------------------------


def test_casteljau_exact_readout_and_decimals_for_floats():
    e = W.casteljau_explorer()
    assert "(5/2, 3/8)" in e.readout.value  # Bensid exemple 2.2
    assert "(3/2, -1/2)" in e.readout.value and "(2, 1/4)" in e.readout.value
    e.controls["t"].value = 0.25
    assert e.t == sympy.Rational(1, 4)
    assert fmt(bezier.de_casteljau(e.points, sympy.Rational(1, 4))) in e.readout.value
    f = W.casteljau_explorer([[1.0, -2.0], [2.0, 1.0], [3.0, 1.0], [4.0, -1.0]])
    assert re.search(r"explorer-point'>([^<]*)<", f.readout.value).group(1) == "(2.5, 0.375)"
    assert re.search(r"explorer-point'>([^<]*)<", e.readout.value).group(1) == "(7/4, -19/64)"


def test_casteljau_level_trace_hull_and_extrapolation():
    e = W.casteljau_explorer()
    assert len(e.artists["point"].get_xdata()) == 1
    e.controls["level"].value = 1
    assert len(e.artists["point"].get_xdata()) == 0
    assert len(e.artists["levels"].get_segments()) == 1
    e.controls["hull"].value = True
    assert e.artists["hull"].get_visible()
    e.controls["trace"].value = True
    trace = e.artists["trace"].get_xydata()
    assert e.artists["trace"].get_visible() and trace[-1][0] <= float(e.state()["point"][0]) + 1e-9
    e.controls["t"].value = 1.4
    assert e.t == Q("1.4")
    assert np.allclose([float(v) for v in e.state()["point"]], bezier.evaluate(e.points, [1.4])[0])


def test_casteljau_update_with_new_number_of_points():
    e = W.casteljau_explorer()
    line = e.artists["levels"]
    e.update(points=[[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]])
    assert e.level == 4 and e.controls["level"].max == 4 and e.artists["levels"] is line
    assert fmt(e.state()["point"]) == fmt(bezier.de_casteljau(e.points, sympy.Rational(1, 2)))


# ----------------------------------------------------------------------------------------------
# subdivision, elevation, derivatives
# ----------------------------------------------------------------------------------------------


def test_subdivision_halves_and_depth():
    e = W.subdivision_explorer()
    left, right = bezier.subdivide(e.points, sympy.Rational(1, 2))
    assert fmt(e.state()["left"]) == fmt(left) and fmt(e.state()["right"]) == fmt(right)
    assert fmt(left) in e.readout.value
    for depth in (0, 1, 3):
        e.controls["depth"].value = depth
        assert len(e.artists["left"].get_segments()) == 2 ** depth == len(e.artists["right"].get_segments())
    with pytest.raises(ValueError, match="tau must lie"):
        e.update(tau=2)


def test_elevation_polygon():
    e = W.elevation_explorer()
    e.controls["times"].value = 2
    E = bezier.elevate(e.points, 2)
    assert np.allclose(e.artists["elevated"].get_xydata(), np.array(E, dtype=float))
    assert fmt(E[1]) in e.readout.value


def test_derivative_polynomial_and_rational():
    e = W.derivative_explorer()
    t = e.t
    assert t == sympy.Rational(3, 10)
    assert fmt(e.state()["velocity"]) == fmt(bezier.derivative(e.points, t, 1))
    H = np.array(bezier.hodograph(e.points), dtype=float)
    assert np.allclose(e.artists["hodograph_polygon"].get_xydata(), H)
    assert np.allclose(e.artists["hodograph_point"].get_xydata()[0], [float(v) for v in e.state()["velocity"]])
    assert e.state()["curvature"] == pytest.approx(float(bezier.curvature(e.points, t)))
    # the arrows: C'(t)/n from the curve's point, C'(t) from the hodograph's origin (vermillion pixels
    # along each shaft, the last tenth being the head)
    e.canvas.draw()
    img = np.asarray(e.canvas.get_renderer().buffer_rgba())[..., :3].astype(int)
    red = np.array([int(plotting.PALETTE["vermillion"][k:k + 2], 16) for k in (1, 3, 5)])
    pt = np.array([float(c) for c in e.state()["point"]])
    v = np.array([float(c) for c in e.state()["velocity"]])
    for ax, start, vec in ((e.ax, pt, v / 3), (e.hax, np.zeros(2), v)):
        for f in (0.3, 0.6, 0.9):
            x, y = ax.transData.transform(start + f * vec)
            r, c = img.shape[0] - int(round(y)), int(round(x))
            near = np.abs(img[r - 1:r + 2, c - 1:c + 2] - red).max(axis=2).min()  # a 2-px shaft, antialiased
            assert near <= 30, f"no arrow at {f} of {start} + {vec}: {img[r, c]}"
    base = e._derived["comb_base"]
    e.update(comb_scale=2.5)
    want = plotting.curvature_comb(e.points, e._derived["comb_ts"], base * 2.5)
    for got, ref in zip(e._derived["comb"], want):
        assert np.allclose(got, ref, equal_nan=True), "the comb at a new scale is the comb computed at that scale"
    assert np.allclose(e.artists["comb"].get_segments()[5], [want[0][5], want[1][5]])
    e.controls["comb"].value = False
    assert not e.artists["comb"].get_visible()
    r = W.derivative_explorer([[1, 0], [1, 1], [0, 1]], [1, 1, 2], t=0.5)
    want = rational.rational_derivatives([[1, 0], [1, 1], [0, 1]], [1, 1, 2], sympy.Rational(1, 2), 1)
    assert fmt(r.state()["velocity"]) == fmt(want[1]) and r.state()["hodograph_points"] is None
    assert r.state()["curvature"] == pytest.approx(1.0)
    assert len(r.artists["hodograph_polygon"].get_xdata()) == 0
    with pytest.raises(ValueError, match="one weight per control point"):
        W.derivative_explorer([[1, 0], [1, 1], [0, 1]], [1, 2])


# ----------------------------------------------------------------------------------------------
# weights, NURBS
# ----------------------------------------------------------------------------------------------


def test_weights_conic_types_and_presets():
    e = W.weights_explorer()
    assert e.state()["conic"] == "ellipse" and "(3/5, 4/5)" in e.readout.value  # Bensid exemple 3.3
    e.controls["weights"][1].value = 2.0
    assert e.state()["conic"] == "hyperbola" and e.weights[1] == 2.0
    e.preset("parabola")
    assert e.state()["conic"] == "parabola"
    e.preset("circle")
    assert fmt(e.state()["shoulder"]) == "(sqrt(2)/2, sqrt(2)/2)" and e.state()["conic"] == "ellipse"
    xy = e.artists["curve"].get_xydata()
    np.testing.assert_allclose(np.hypot(xy[:, 0], xy[:, 1]), 1, atol=1e-12)
    e.presets["hyperbola"].click()
    assert e.state()["conic"] == "hyperbola"
    with pytest.raises(ValueError, match="positive"):
        e.update(weights=[1, -1, 1])


def test_nurbs_circle_exact_and_weight_sliders():
    e = W.nurbs_explorer()
    assert "x² + y² = 1" in e.readout.value and "(4/5, 3/5)" in e.readout.value
    assert len(e.controls["weights"]) == 7
    e.controls["weights"][1].value = 1.5
    assert e.weights[1] == Q("1.5")
    xy = e.artists["curve"].get_xydata()
    assert np.abs(np.hypot(xy[:, 0], xy[:, 1]) - 1).max() > 0.01
    e.controls["kind"].value = "nine"
    assert len(e.points) == 9 and len(e.controls["weights"]) == 9
    P, w, U, d = nurbs.circle(kind="nine")
    assert fmt(e.state()["point"]) == fmt(nurbs.de_boor(P, w, U, d, sympy.Rational(1, 8)))
    assert "x² + y² = 1" in e.readout.value


# ----------------------------------------------------------------------------------------------
# basis functions and knots
# ----------------------------------------------------------------------------------------------


def test_basis_values_support_and_knot_editing():
    e = W.basis_explorer()
    assert list(e.knots) == [1, 2, 4, 5, 7, 9, 11]
    e.update(t=6)
    assert list(e.state()["values_at_t"]) == list(bspline.basis_all(2, e.knots, 6))
    assert "17/24" in e.readout.value  # N_{2,2}(6), Bensid exemple 4.1
    e.controls["selected"].value = 1
    # support [t_1, t_4) = [2, 7) of N_{1,2}, domain [t_2, t_4] = [4, 7]
    assert e.shading == [(2.0, 4.0, "support"), (4.0, 7.0, "both")]
    spans = [(p.vertices[:, 0].min(), p.vertices[:, 0].max()) for p in e.artists["shading"].get_paths()]
    assert spans == [(2.0, 4.0), (4.0, 7.0)]
    e.controls["knot"].value = 3
    e.duplicate_knot()
    assert list(e.knots) == [1, 2, 4, 5, 5, 7, 9, 11]
    e.remove_knot(0)
    assert list(e.knots) == [2, 4, 5, 5, 7, 9, 11]
    e.add_knot(Q("13/2"))
    assert list(e.knots) == [2, 4, 5, 5, Q("13/2"), 7, 9, 11]
    e.controls["degree"].value = 3
    assert e.degree == 3 and e.controls["selected"].max == len(e.knots) - 5
    labels = e.knot_labels
    assert labels == [(2.0, "2"), (4.0, "4"), (5.0, "5"), (6.5, "13/2"), (7.0, "7"), (9.0, "9"), (11.0, "11")]
    assert [seg[0][0] for seg in e.artists["knot_ticks"].get_segments()] == [x for x, _ in labels]
    drawn = e.artists["knot_labels"]
    assert len(drawn.get_paths()) == len(labels)
    assert [float(x) for x, _y in drawn.get_offsets()] == [x for x, _ in labels]
    e.update(knots=[0, 0, 0, 1, 1, 1])
    assert [text for _x, text in e.knot_labels] == ["0", "1"] and len(drawn.get_paths()) == 2


@pytest.mark.parametrize("support, domain, bands", [
    ((2, 7), (4, 9), [(2, 4, "support"), (4, 7, "both"), (7, 9, "domain")]),
    ((4, 5), (2, 9), [(2, 4, "domain"), (4, 5, "both"), (5, 9, "domain")]),
    ((0, 1), (2, 3), [(0, 1, "support"), (2, 3, "domain")]),
    ((1, 1), (0, 2), [(0, 1, "domain"), (1, 2, "domain")]),
    ((1, 3), None, [(1, 3, "support")]),
    ((1, 1), None, []),
])
def test_shading_bands_cut_support_and_domain(support, domain, bands):
    assert basis.shading_bands(support, domain) == bands


@pytest.mark.parametrize("support, domain, what", [((3, 2), (0, 1), "support"), ((0, 1), (5, 4), "domain")])
def test_shading_bands_reject_reversed_intervals(support, domain, what):
    with pytest.raises(ValueError, match=f"x0 <= x1; got the {what}"):
        basis.shading_bands(support, domain)


def test_basis_shading_looks_like_translucent_bands():
    """The opaque bands have the colours that the translucent yellow and sky rectangles, drawn by
    matplotlib over the axes' background, give (an independent rendering, compared pixel by pixel)."""
    from matplotlib.figure import Figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    e = W.basis_explorer()
    e.controls["selected"].value = 1  # support [2, 7), domain [4, 7]: a band of each of two kinds
    e.update(t=Q(10))  # the cursor's dotted line away from the pixels read
    e.canvas.draw()
    img = np.asarray(e.canvas.get_renderer().buffer_rgba())[..., :3].astype(int)
    fig = Figure(figsize=(1, 1), dpi=40)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_facecolor(e.fig.get_facecolor())  # the explorer's axes have no background of their own
    assert not e.ax.axison
    ax.set_xlim(0, 3)
    pal = plotting.PALETTE
    ax.axvspan(0.5, 2.5, facecolor=pal["yellow"], alpha=W.SUPPORT_ALPHA, lw=0)
    ax.axvspan(1.5, 3, facecolor=pal["sky"], alpha=W.DOMAIN_ALPHA, lw=0)
    ref_canvas = FigureCanvasAgg(fig)
    ref_canvas.draw()
    ref = np.asarray(ref_canvas.buffer_rgba())[..., :3].astype(int)
    expected = {"support": ref[20, 13], "both": ref[20, 27]}  # x = 0.98 (yellow alone) and 2.0 (both)
    height = img.shape[0]
    for x, what in ((3.0, "support"), (6.5, "both")):
        px, py = e.ax.transData.transform((x, 0.95))
        got = img[height - int(py), int(px)]
        assert np.abs(got - expected[what]).max() <= 2, f"{what} band at x = {x}: {got} against {expected[what]}"
    blank = e.ax.transData.transform((9.5, 0.95))
    assert np.abs(img[height - int(blank[1]), int(blank[0])] - 255).max() <= 2, "outside both bands: background"


def test_basis_knot_labels_are_drawn_under_their_ticks():
    e = W.basis_explorer(knots=[0, 0, 0, 1, 2, Q("5/2"), 4, 4, 4])
    e.canvas.draw()
    img = np.asarray(e.canvas.get_renderer().buffer_rgba())[..., :3].astype(int)
    height = img.shape[0]
    _x0, y_bottom = e.kax.transAxes.transform((0, 0))  # the knot axis line, in pixels from the bottom
    band = img[height - int(y_bottom) + 3: height - int(y_bottom) + 20]  # rows just under the ticks
    dark = band.sum(axis=2) < 300
    assert [t for _x, t in e.knot_labels] == ["0", "1", "2", "5/2", "4"]
    widths = {}
    for x, text in e.knot_labels:
        px = e.kax.transData.transform((x, 0))[0]
        cols = np.nonzero(dark[:, int(px) - 14: int(px) + 15].any(axis=0))[0] + int(px) - 14
        assert len(cols), f"no pixels of the label {text!r} under the knot at x = {x}"
        assert abs((cols.min() + cols.max()) / 2 - px) <= 1.5, f"label {text!r} is not centred under its tick"
        widths[text] = cols.max() - cols.min() + 1
    assert widths["5/2"] > 2 * widths["4"], f"'5/2' should be about three digits wide: {widths}"


def test_basis_label_outlines_are_cached_within_bounds():
    e = W.basis_explorer()
    first = e._label_path("7")
    assert e._label_path("7") is first, "the outline of a label is made once"
    for k in range(300):  # a drag without snapping: a new label at every frame
        e._label_path(f"{k / 7:.4f}")
    assert 0 < len(e._label_paths) <= 256


@pytest.mark.parametrize("text, message", [("0, 2, 1", "non-decreasing"), ("0, a, 1", "must be a number"),
                                           ("", "at least two numbers"), ("0, 1", "at least degree + 2")])
def test_invalid_knot_text_shows_a_message(text, message):
    e = W.basis_explorer()
    knots = e.knots.copy()
    e.knot_text.value = text
    assert message in e.message.value and "explorer-error" in e.message.value
    assert list(e.knots) == list(knots)
    assert e.knot_text.value == text, "the text stays so that it can be corrected"
    e.knot_text.value = "0, 0, 0, 1/2, 1, 1, 1"
    assert e.message.value == "" and list(e.knots) == Q([0, 0, 0, "1/2", 1, 1, 1]).tolist()


def test_parse_knots():
    assert W.parse_knots("[0, 1.5; 2]").tolist() == [0, Q("3/2"), 2]
    with pytest.raises(TypeError):
        W.parse_knots([0, 1])


def test_dragging_a_knot_is_clamped_between_its_neighbours():
    e = W.basis_explorer()
    assert e.snap
    _drag(e, "knots", 3, -400, 0)  # far to the left: stops at t_2 = 4
    assert list(e.knots) == [1, 2, 4, 4, 7, 9, 11]
    assert e.knot == 3
    _drag(e, "knots", 3, 25, 0)
    assert e.knots[2] == 4 and 4 < e.knots[3] < 7 and e.knots.dtype == object


# ----------------------------------------------------------------------------------------------
# de Boor and knot insertion
# ----------------------------------------------------------------------------------------------


def test_deboor_table_matches_bensid_5_3_exactly():
    e = W.deboor_explorer(degree=2)
    tab = bspline.de_boor_levels(*W.BENSID_5_1[:3], sympy.Rational(17, 4))
    assert e.state()["span"] == 2
    for alpha in ("α=3/4", "α=1/12", "α=1/4"):
        assert alpha in e.readout.value
    assert fmt(tab.point) in e.readout.value
    e.controls["level"].value = 1
    assert len(e.artists["point"].get_xdata()) == 0 and e.readout.value.count("α=") == 2
    e.controls["t"].value = 5.5
    assert e.state()["span"] == 3


def test_deboor_default_cubic_and_given_points():
    e = W.deboor_explorer()
    assert e.degree == 3 and e.t == Q("2.7") and e.state()["span"] == 4  # Bensid exemple 6.2: r = 4
    f = W.deboor_explorer([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]], degree=2)
    assert list(f.knots) == list(bspline.clamped_knots(5, 2))
    with pytest.raises(ValueError, match="knots"):
        W.deboor_explorer([[0, 0], [1, 2], [2, 2]], knots=[0, 1, 2], degree=2)


def test_knot_insertion_preview_commit_and_point_on_curve():
    e = W.knot_insertion_explorer(degree=2)  # Bensid exemple 5.4
    assert fmt(e.state()["new_points"]) == "[(0, 0), (6, 12), (10, 12), (14, 8), (16, 4)]"
    assert e.state()["on_curve"] is None and len(e.artists["on_curve"].get_xdata()) == 0
    e.controls["times"].value = 2
    k = e.state()["on_curve"]
    assert k == 3 and list(e.state()["new_points"][k]) == list(bspline.de_boor(e.points, e.knots, 2, 2))
    assert np.allclose(e.artists["on_curve"].get_xydata(), [[12, 10]])
    assert "lies on the curve" in e.readout.value
    from course_lib import plotting

    ts, new_xy = plotting.bspline_samples(e.state()["new_points"], e.state()["new_knots"], 2, W.CURVE_SAMPLES)
    np.testing.assert_allclose(e.artists["new_curve"].get_xydata(), new_xy)
    np.testing.assert_allclose(new_xy, bspline.evaluate(e.points, e.knots, 2, ts), atol=1e-12)  # the same curve
    e.insert_button.click()
    assert len(e.points) == 6 and list(e.knots) == [0, 0, 0, 1, 2, 2, 3, 3, 3]
    e.controls["times"].value = 3
    assert e.state()["times_used"] == 1 and "at most 1 more" in e.message.value


# ----------------------------------------------------------------------------------------------
# headless notebook
# ----------------------------------------------------------------------------------------------


def test_demo_notebook_executes_headless():
    """ipympl without a front end (nbclient, as nbval runs it): every cell runs cleanly."""
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.read(ROOT / "tests" / "data" / "explorers_demo.ipynb", as_version=4)
    nbclient.NotebookClient(nb, timeout=600, kernel_name="python3").execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error" or o.get("name") == "stderr"]
    views = [o for o in outputs if "application/vnd.jupyter.widget-view+json" in o.get("data", {})]
    assert len(views) == 9


def test_slider_grid_rounding_from_the_front_end_keeps_exact_values():
    """A front end snaps a value that is not on the slider grid and sends it back: not a user's move."""
    e = W.weights_explorer()
    e.controls["weights"][2].value = 10 ** (round(np.log10(2) / 0.005) * 0.005)
    assert list(e.weights) == [1, 1, 2] and e.weights.dtype == object
    e.controls["weights"][2].value = 2.5
    assert e.weights[2] == 2.5
    n = W.nurbs_explorer("nine")
    n.controls["weights"][1].value = 0.71
    assert n.weights[1] == sympy.sqrt(2) / 2
    assert "x² + y² = 1" in n.readout.value
    c = W.casteljau_explorer(t=Q("1/3"))
    c.controls["t"].value = 0.33
    assert c.t == Q("1/3")
    c.controls["t"].value = 0.4
    assert c.t == Q("2/5")
