"""course_lib.widgets.base on the kernel side (no browser): controls, in-place redraw, Play,
frames,
dragging, reset and error messages, for every explorer."""

from __future__ import annotations

import re

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
import sympy
from widget_support import (
    MAIN,
    MAKERS,
    axes_children,
    close_all,
    drag,
    mouse,
    same_data,
    same_value,
    snapshot,
    state_equal,
)

from course_lib import Q, fmt
from course_lib import widgets as W
from course_lib.widgets import base


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


@pytest.mark.parametrize("kind", list(MAIN))
def test_main_slider_updates_state_and_artists_in_place(kind):
    e = MAKERS[kind]()
    name, value = MAIN[kind]
    fig, artists, structure = e.fig, dict(e.artists), axes_children(e)
    before, state0 = snapshot(e), e.state()
    if kind == "weights":
        e.controls["weights"][1].value = value
        state0, state1 = {name: state0[name][1]}, {name: e.state()[name][1]}
    else:
        e.controls[name].value = value
        state1 = e.state()
    assert float(state1[name]) == pytest.approx(value), "the slider must set the state"
    assert e.fig is fig and all(e.artists[k] is a for k, a in artists.items()), (
        "artists must be updated in place"
    )
    assert axes_children(e) == structure, "no artist may be added or removed"
    after = snapshot(e)
    assert any(not same_data(before[k], after[k]) for k in before), "no artist changed"
    assert not same_value(state0[name], state1[name])


@pytest.mark.parametrize("kind", list(MAKERS))
def test_play_moves_the_explorer(kind):
    e = MAKERS[kind]()
    play = e.controls["play"]
    text0, before = e.readout.value, snapshot(e)
    play.value = (play.value + play.max // 3 + 1) % (play.max + 1)
    assert e.readout.value != text0
    after = snapshot(e)
    assert any(not same_data(before[k], after[k]) for k in before)


@pytest.mark.parametrize("kind", ["casteljau", "deboor", "weights"])
def test_play_is_timed_by_the_kernel(kind, monkeypatch):
    e = MAKERS[kind]()
    play = e.controls["play"]
    assert play.interval >= 10**9, "the front end must not step the Play widget itself"
    play.playing = True
    assert e._animating and e._playing
    timer = e._play_timer
    assert timer is not None and timer.single_shot and 1 <= timer.interval <= W.base.PLAY_FRAME_MS
    # the next frame shows where Play's clock is: one step per interval
    clock, k0 = e._play_clock
    monkeypatch.setattr(W.base.time, "perf_counter", lambda: clock + 10 * e._frame_interval / 1e3)
    frames, state0 = e.canvas.frames_sent, e.state()
    e._play_frame()
    state1 = e.state()
    assert e.canvas.frames_sent == frames + 1
    assert not all(same_value(state0[n], state1[n]) for n in state0)
    assert e._play_fraction() == pytest.approx((k0 + 10) / play.max, abs=0.02)
    # the same instant again: nothing new to show, no frame
    e._play_frame()
    assert e.canvas.frames_sent == frames + 1
    play.playing = False
    assert not e._animating and not e._playing


def test_play_position_and_grid():
    from course_lib.widgets.values import play_grid, play_position

    assert play_position(0, 0.0, 33, 0, 100) == (0.0, False)
    assert play_position(10, 0.33, 33, 0, 100) == (pytest.approx(20.0), False)
    # after the last step comes the first, then on
    assert play_position(100, 0.033, 33, 0, 100)[0] == pytest.approx(0.0, abs=1e-9)
    assert play_position(100, 0.066, 33, 0, 100)[0] == pytest.approx(1.0)
    assert play_position(95, 1.0, 33, 0, 100, repeat=False) == (100.0, True)
    assert play_grid(0.01, 2.0, 100) == 0.01, "a frame at twice Play's rate moves 0.01"
    assert play_grid(0.01, 1.0, 100) == 0.005
    assert play_grid(0.005, 1.0, 200) == 0.0025
    with pytest.raises(TypeError, match="elapsed must be a finite number; got 'x'"):
        play_position(0, "x", 33, 0, 100)
    with pytest.raises(ValueError, match="lo < hi; got 5 and 5"):
        play_position(0, 0.1, 33, 5, 5)
    with pytest.raises(ValueError, match="interval > 0; got elapsed=0.1, interval=0"):
        play_position(0, 0.1, 0, 0, 100)
    with pytest.raises(ValueError, match="step must be a positive number; got 0"):
        play_grid(0, 1.0, 100)
    with pytest.raises(ValueError, match="steps must be a positive integer; got 0"):
        play_grid(0.01, 1.0, 0)


def test_frames_are_pushed_at_most_every_min_frame_while_animating(monkeypatch):
    # a long MIN_FRAME_S: "within MIN_FRAME_S" must hold on a loaded machine too
    monkeypatch.setattr(W, "MIN_FRAME_S", 60.0)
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
    assert len(drawn) == 1 and e._pending_frame is not None, (
        "the second frame within MIN_FRAME_S waits"
    )
    e.update(t=Q("0.6"))
    assert e._pending_frame is not None and len(drawn) == 1, "one pending frame at most"
    e._deferred_frame()
    assert len(drawn) == 2 and e._pending_frame is None


def test_readout_and_controls_catch_up_at_the_end_of_an_animation(monkeypatch):
    # a long READOUT_S: "within READOUT_S" must hold on a loaded machine too
    monkeypatch.setattr(W, "READOUT_S", 60.0)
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
    target = drag(e, "points", index, 30, -25)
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
    drag(e, "points", 2, 17, 9)
    assert e.points.dtype == object and fmt(e.state()["point"]).count("/") >= 1
    e.update(snap=False)
    drag(e, "points", 2, 13, 7)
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
    mouse(e, "button_press_event", x, y)
    readout = e.readout.value
    for k in range(1, 4):  # within a third of a grid step: the point stays where it is
        mouse(e, "motion_notify_event", x + k * step / 10, y)
    assert pushed == [] and e.readout.value == readout
    mouse(e, "motion_notify_event", x + step, y)  # one grid step: the point moves, one frame
    assert (
        len(pushed) == 1
        and pushed[0][1][0] == e.points[1][0] != W.casteljau_explorer().points[1][0]
    )
    mouse(e, "button_release_event", x + step, y)
    assert e._drag is None


def test_press_away_from_points_does_not_drag():
    e = W.casteljau_explorer()
    e.canvas.draw()
    P0 = e.points.copy()
    ax = e.ax
    x, y = ax.transAxes.transform((0.02, 0.98))
    mouse(e, "button_press_event", x, y)
    mouse(e, "motion_notify_event", x + 40, y - 40)
    mouse(e, "button_release_event", x + 40, y - 40)
    assert np.all(e.points == P0)


@pytest.mark.parametrize("kind", list(MAKERS))
def test_reset_restores_the_initial_state(kind):
    e = MAKERS[kind]()
    initial, pictures = e.state(), snapshot(e)
    if kind == "weights":
        e.controls["weights"][1].value = 3.0
    elif kind in MAIN:
        name, value = MAIN[kind]
        e.controls[name].value = value
    if kind == "basis":
        drag(e, "knots", 3, 20, 0)
    else:
        drag(e, "points", 0, 20, 15)
    assert e.state().keys() == initial.keys()
    e.reset_button.click()
    now = e.state()
    for key in e._initial:
        a, b = now[key], initial[key]
        if isinstance(a, np.ndarray):
            assert np.all(a == b), key
        else:
            assert a == b, key
    after = snapshot(e)
    assert all(same_data(pictures[k], after[k]) for k in pictures)


@pytest.mark.parametrize("kind", list(MAKERS))
def test_update_rejects_unknown_entries_and_bad_values(kind):
    e = MAKERS[kind]()
    state = e.state()
    with pytest.raises(TypeError, match="unknown state entries"):
        e.update(nonsense=1)
    key = "points" if "points" in e._state else "knots"
    with pytest.raises((TypeError, ValueError)):
        e.update(**{key: "abc"})
    state_equal({k: state[k] for k in e._state}, {k: e.state()[k] for k in e._state})


def test_control_errors_become_messages_not_exceptions():
    e = W.deboor_explorer(degree=2)
    e._from_control(t=100)  # outside the domain
    assert "outside" in e.message.value and "explorer-error" in e.message.value
    assert e.t == sympy.Rational(17, 4)
    e.update(t=5)
    assert e.message.value == ""


def test_slider_grid_rounding_from_the_front_end_keeps_exact_values():
    """A front end snaps a value that is not on the slider grid and sends it back: not a user's
    move."""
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
