"""The base of the explorers: state, controls, in-place redraw, Play, dragging, reset
(:class:`Explorer`), and :class:`PointsExplorer` for the explorers of control points.
"""

from __future__ import annotations

import itertools
import os
import time
import weakref

import numpy as np
import sympy

from .. import plotting
from .._validate import is_exact_array, to_float
from .canvas import new_scene_canvas
from .markup import esc, html_legend, value_text
from .values import (
    as_bool,
    as_planar,
    copy_state,
    play_grid,
    play_position,
    same_value,
    slider_decimal,
    slider_digits,
    snap_step,
    within_half_step,
)

PICK_RADIUS = 12  # CSS pixels around a handle that start a drag
# while playing or dragging, at most one frame per MIN_FRAME_S is drawn; 0: every one (the page
# sends the next mouse move when the kernel has answered the previous one, and Play's timer sets
# its own pace, so nothing needs holding back)
MIN_FRAME_S = 0.0
# ... and the readout and the controls are refreshed at most every 0.2 s (always at the end)
READOUT_S = 0.2
_NEVER_MS = 10**9  # the Play widget's own step interval: never (the kernel times the frames)
# while Play runs, a frame every PLAY_FRAME_MS milliseconds (50 a second), each showing where Play
# is by then
PLAY_FRAME_MS = 20
CURVE_SAMPLES = 200


_ids = itertools.count(1)
_live: weakref.WeakValueDictionary[int, Explorer] = weakref.WeakValueDictionary()


def live_explorers():
    """The explorers that still exist in this kernel, oldest first (used by the browser test)."""
    return [_live[k] for k in sorted(_live.keys()) if k in _live]


class Explorer:
    """Base class of the explorers: state, controls, in-place redraw, dragging, reset.

    Subclasses define ``_normalize`` (validate one state entry), ``_compute`` (call the pure
    functions, return the derived values), ``_build`` (axes, artists, controls), ``_draw`` (update
    the artists), ``_sync_controls``, ``_handles`` (what can be dragged) and ``_drag_to``
    (:class:`PointsExplorer` defines the last two for control points). Play sweeps the state entry
    named by ``played`` over ``_played_range()`` (0 to 1 by default, rounded to ``played_step``);
    an explorer that plays something else defines ``_play_to`` and ``_play_fraction``.
    """

    kind = "explorer"
    title = ""
    figsize = (5.6, 3.8)
    play_steps = 100
    play_interval = 33
    played = None
    played_step = 0.01

    def __init__(self, state):
        self._uid = next(_ids)
        self._quiet = 0
        self._drag = None
        self._animating = False  # a drag or Play is running: frames are drawn at once
        self._playing = False
        self._play_timer = None
        self._play_clock = None  # (perf_counter, Play position) when Play started
        self._stepping = False  # a Play step is being applied
        self._pending_frame = None
        self._last_frame = 0.0
        self._readout_pending = None
        self._last_readout = 0.0
        self._sync_pending = False
        self._last_sync = 0.0
        self._frame_interval = self.play_interval
        self._state = {}
        self._derived = {}
        normalized = {}
        for k, v in state.items():
            normalized[k] = self._normalize(k, v, {**state, **normalized})
        self._state = dict(normalized)
        normalized = self._adjust(normalized, set(normalized))
        self._state = {}
        self._derived = self._compute(normalized, set(normalized))
        self._state = normalized
        self._initial = copy_state(normalized)
        self.fig, self.canvas = new_scene_canvas(self.figsize)
        self.canvas.handles = self.control_positions
        self.canvas.on_key = self._on_key
        self.artists = {}
        self.controls = {}
        self._grids = {}
        self.readout = self._html("explorer-readout")
        self.message = self._html("explorer-message")
        self.legend = self._html("explorer-legend")
        import ipywidgets as W

        self.reset_button = W.Button(
            description="Reset",
            icon="undo",
            tooltip="restore the initial state",
            layout=W.Layout(width="90px"),
        )
        self.reset_button.add_class("explorer-reset")
        self.reset_button.on_click(lambda _b: self.reset())
        self._build()
        self._fit_views()
        self._draw(set(self._state))
        self._sync()
        self.canvas.draw()  # the first scene, in the widget's state when it is displayed
        self.canvas.mpl_connect("button_press_event", self._on_press)
        self.canvas.mpl_connect("motion_notify_event", self._on_motion)
        self.canvas.mpl_connect("button_release_event", self._on_release)
        self.widget = self._layout()
        for cls in ("course-explorer", f"course-explorer-{self.kind}", self._css_id()):
            self.widget.add_class(cls)
        _live[self._uid] = self

    # -- display ------------------------------------------------------------------------------

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def __repr__(self):
        return (
            f"<{type(self).__name__} #{self._uid}: "
            + ", ".join(
                f"{k}={value_text(v) if isinstance(v, (np.ndarray, sympy.Basic)) else v!r}"
                for k, v in self._state.items()
            )
            + ">"
        )

    def __getattr__(self, name):
        state = self.__dict__.get("_state")
        if state is not None and name in state:
            return state[name]
        raise AttributeError(f"{type(self).__name__} has no attribute {name!r}")

    def _html(self, cls):
        import ipywidgets as W

        w = W.HTML("")
        w.add_class(cls)
        return w

    def _layout(self):
        import ipywidgets as W

        rows = [
            W.HBox(row, layout=W.Layout(flex_flow="row wrap", align_items="center"))
            for row in self._control_rows()
        ]
        body = W.HBox(
            [self.canvas, self.readout],
            layout=W.Layout(flex_flow="row wrap", align_items="flex-start"),
        )
        title = W.HTML(f"<b>{esc(self.title)}</b>")
        return W.VBox([title, *rows, self.legend, body, self.message])

    # -- state --------------------------------------------------------------------------------

    def state(self):
        """A copy of the state, plus the derived values a reader sees (e.g. the current point)."""
        out = copy_state(self._state)
        out.update(self._public(self._derived))
        return out

    def update(self, **changes):
        """Change state entries, recompute with course_lib, redraw the figure in place.

        Raises TypeError for an unknown entry or a value of the wrong kind and ValueError for a bad
        value; the state is unchanged then.
        """
        unknown = sorted(set(changes) - set(self._state))
        if unknown:
            raise TypeError(
                f"{type(self).__name__}.update() got unknown "
                f"state entries {unknown}; known: {sorted(self._state)}."
            )
        new = dict(self._state)
        for k, v in changes.items():
            new[k] = self._normalize(k, v, {**new, **changes})
        new = self._adjust(new, set(changes))
        moved = {k for k in new if not same_value(new[k], self._state[k])}
        if not moved and (self._drag is not None or self._stepping):
            # a mouse move that leaves the dragged handle where it was (on the same grid point
            # while snapping), or a Play step that shows the value already shown: the frame
            # would be the one already shown
            return self
        changed = moved | set(changes)
        derived = self._compute(new, changed)
        self._state = new
        self._derived = derived
        self._after_change(changed)
        self._draw(changed)
        self._sync_throttled()
        self.message.value = self._note()
        self._redraw()
        return self

    def _sync_throttled(self):
        """Set the controls from the state; while an animation or a drag runs, at most every
        ``READOUT_S`` (a slider whose readout changes makes the browser lay the explorer out again,
        which costs more than the frame), and always at the end."""
        now = time.perf_counter()
        if self._animating and now - self._last_sync < READOUT_S:
            self._sync_pending = True
            return
        self._last_sync = now
        self._sync_pending = False
        self._sync()

    def reset(self):
        """Restore the initial state."""
        self._drag = None
        self._state = copy_state(self._initial)
        self._derived = self._compute(self._state, set(self._state))
        self._after_change(set(self._state))
        self._fit_views()
        self._draw(set(self._state))
        self._sync()
        self.message.value = self._note()
        self.canvas.draw_idle()
        return self

    def close(self):
        """Close the widgets and forget the explorer."""
        _live.pop(self._uid, None)
        self._playing = False
        for timer in (self._play_timer, self._pending_frame):
            if timer is not None:
                timer.stop()
        self._play_timer = self._pending_frame = None

        def close(w):
            for child in getattr(w, "children", ()):
                close(child)
            w.close()

        close(self.widget)
        toolbar = getattr(self.canvas, "toolbar", None)
        if toolbar is not None and hasattr(toolbar, "close"):
            toolbar.close()
        self.canvas.close()

    # hooks -------------------------------------------------------------------------------------

    def _normalize(self, name, value, state):  # pragma: no cover - overridden
        return value

    def _adjust(self, state, changed):
        return state

    def _compute(self, state, changed):  # pragma: no cover - overridden
        return {}

    def _public(self, derived):
        return {}

    def _after_change(self, changed):
        pass

    def _note(self):
        return ""

    def _build(self):  # pragma: no cover - overridden
        pass

    def _draw(self, changed):  # pragma: no cover - overridden
        pass

    def _sync_controls(self):
        pass

    def _control_rows(self):
        return [[self.reset_button]]

    def _views(self):
        """[(axes, [arrays to show])] for fitting the views."""
        return []

    def _handles(self):
        """[(name, axes, (k, 2) float array, horizontal_only)] of draggable markers."""
        return []

    def _drag_to(self, name, index, x, y):  # pragma: no cover - overridden
        pass

    # -- controls -----------------------------------------------------------------------------

    def _sync(self):
        self._quiet += 1
        try:
            self._sync_controls()
        finally:
            self._quiet -= 1

    def _from_control(self, _resync=True, **changes):
        """Apply a change coming from a control; errors become a message in the widget."""
        if self._quiet:
            return
        try:
            self.update(**changes)
        except (TypeError, ValueError) as err:
            self._show_error(err)
            if _resync:
                self._sync()

    def _show_error(self, err):
        self.message.value = (
            '<div class="explorer-error" style="color:#D55E00;font-family:sans-serif">'
            f"&#9888; {esc(err)}</div>"
        )

    def _slider(self, name, lo, hi, step, description, cls=None, **kw):
        import ipywidgets as W

        s = W.FloatSlider(
            value=lo,
            min=lo,
            max=hi,
            step=step,
            description=description,
            continuous_update=True,
            readout_format=f".{slider_digits(step)}f",
            layout=W.Layout(width="360px"),
            **kw,
        )
        if cls:
            s.add_class(cls)
        s.observe(lambda ch: self._slider_moved(name, ch["new"], s.step), "value")
        self.controls[name] = s
        return s

    def _slider_moved(self, name, value, step):
        if self._quiet or self._playing:
            # while Play runs the sliders follow the animation; what comes back from them is the
            # front end echoing (and snapping) an earlier frame's value, not a user's move
            return
        current = self._state.get(name)
        if within_half_step(current, value, step):
            # the front end snapping a value that is not on the slider's grid, not a user's move
            return
        self._from_control(**{name: slider_decimal(value, step)})

    def _int_slider(self, name, lo, hi, description, cls=None):
        import ipywidgets as W

        s = W.IntSlider(
            value=lo,
            min=lo,
            max=max(hi, lo),
            step=1,
            description=description,
            continuous_update=True,
            layout=W.Layout(width="300px"),
        )
        if cls:
            s.add_class(cls)
        s.observe(lambda ch: self._from_control(**{name: int(ch["new"])}), "value")
        self.controls[name] = s
        return s

    def _checkbox(self, name, description):
        import ipywidgets as W

        c = W.Checkbox(
            value=bool(self._state[name]),
            description=description,
            indent=False,
            layout=W.Layout(width="auto"),
        )
        c.observe(lambda ch: self._from_control(**{name: bool(ch["new"])}), "value")
        self.controls[name] = c
        return c

    def _play(self, steps=None, interval=None):
        """The Play control. Its buttons start and stop the animation, but the frames are timed
        here, in the kernel: a Play widget stepping itself waits for the kernel to acknowledge each
        step before it sends the next, which caps the animation at the round-trip rate, and each
        of those messages makes the kernel busy and idle again, which the page shows (see
        :func:`~course_lib.widgets.canvas.defer_move`). The kernel draws a frame every
        ``PLAY_FRAME_MS`` (the next one is due that long after the previous one began, none is
        skipped when one takes longer), and each frame shows where Play is by then, one step per
        ``interval`` milliseconds (:func:`~course_lib.widgets.values.play_position`), so that a
        sweep lasts as long whatever the frame rate."""
        import ipywidgets as W

        self._frame_interval = interval or self.play_interval
        p = W.Play(
            value=0,
            min=0,
            max=steps or self.play_steps,
            step=1,
            interval=_NEVER_MS,
            description="play",
            repeat=True,
            show_repeat=False,
        )
        p.add_class("explorer-play")
        p.observe(lambda ch: self._played(ch["new"]), "value")
        p.observe(lambda ch: self._set_playing(bool(ch["new"])), "playing")
        self.controls["play"] = p
        return p

    def _set_playing(self, playing):
        if playing == self._playing:
            return
        self._playing = playing
        if playing:
            p = self.controls["play"]
            self._play_clock = (time.perf_counter(), float(p.value))
            self._animating = True
            self._play_frame()
        else:
            self._play_clock = None
            if self._play_timer is not None:
                self._play_timer.stop()
            self._animating = self._drag is not None
            self._finish_frame()

    def _play_frame(self):
        """Draw the Play frame due now and set the timer for the next one."""
        if not self._playing:
            return
        began = time.perf_counter()
        self._tick()
        if not self._playing:
            return
        spent_ms = 1000 * (time.perf_counter() - began)
        if self._play_timer is None:
            self._play_timer = self.canvas.new_timer(interval=PLAY_FRAME_MS)
            self._play_timer.single_shot = True
            self._play_timer.add_callback(self._play_frame)
        self._play_timer.interval = max(1, int(PLAY_FRAME_MS - spent_ms))
        self._play_timer.start()

    def _tick(self):
        """One Play frame: the played value where Play is by now."""
        p = self.controls.get("play")
        if p is None or not self._playing or self._play_clock is None:
            return
        start, k0 = self._play_clock
        pos, finished = play_position(
            k0, time.perf_counter() - start, self._frame_interval, p.min, p.max, p.repeat
        )
        self._stepping = True
        try:
            self._play_to(min(pos / p.max, 1.0))
        finally:
            self._stepping = False
        if finished:
            p.playing = False

    def _play_grid(self, step):
        """The grid of the values Play shows for a slider of ``step`` (see
        :func:`~course_lib.widgets.values.play_grid`)."""
        p = self.controls.get("play")
        lo, hi, _ = self._played_range()
        if p is None or not hi > lo:
            return step
        return play_grid(step, hi - lo, int(p.max))

    def _redraw(self):
        """Show the new state: while an animation or a drag runs, draw at once (at most one frame
        per ``MIN_FRAME_S``, the last state always drawn); otherwise let the browser ask for the
        frame."""
        if not self._animating:
            self.canvas.draw_idle()
            return
        now = time.perf_counter()
        wait = self._last_frame + MIN_FRAME_S - now
        if wait <= 0:
            self._last_frame = now
            self._push_frame()
        elif self._pending_frame is None:
            timer = self.canvas.new_timer(interval=max(1, int(wait * 1000)))
            timer.single_shot = True
            timer.add_callback(self._deferred_frame)
            self._pending_frame = timer
            timer.start()

    def _deferred_frame(self):
        self._pending_frame = None
        self._last_frame = time.perf_counter()
        self._flush_readout(force=False)
        self._push_frame()

    def _push_frame(self):
        """Record and send the scene now (each scene is the whole figure: the page may skip one
        and show the newest)."""
        self.canvas._force_full = True
        self.canvas.draw()

    def _show_readout(self, html):
        """Set the readout; while an animation or a drag runs, at most every ``READOUT_S`` (the
        text is the part of a frame that costs the browser most), the last one shown at the end."""
        self._readout_pending = html
        self._flush_readout(force=not self._animating)

    def _flush_readout(self, force=True):
        if self._readout_pending is None:
            return
        now = time.perf_counter()
        if force or now - self._last_readout >= READOUT_S:
            self._last_readout = now
            html, self._readout_pending = self._readout_pending, None
            self.readout.value = html

    def _finish_frame(self):
        """After an animation or a drag: the last controls (always: a slider may still show a value
        it echoed during the animation), readout and frame."""
        self._sync_pending = False
        self._sync()
        self._flush_readout()
        self._redraw()

    def _played(self, k):
        if self._quiet:
            return
        p = self.controls["play"]
        self._play_to(k / p.max)

    def _played_range(self):
        """``(lo, hi, step)``: Play sweeps the state entry ``played`` from lo to hi, its values
        rounded to the slider's step (read as the decimals they show)."""
        return 0.0, 1.0, self.played_step

    def _play_to(self, fraction):
        """Set the played entry to the fraction ``fraction`` of its range (a step of Play)."""
        if self.played is None:  # pragma: no cover - explorers without one override this
            return
        lo, hi, step = self._played_range()
        value = lo + fraction * (hi - lo)
        if self._playing:
            step = self._play_grid(step)
            value = round(value / step) * step
        self._from_control(**{self.played: slider_decimal(value, step)})

    def _play_fraction(self):
        """Where the played entry lies in its range, 0 to 1 (shown by the Play control)."""
        if self.played is None:
            return 0.0
        lo, hi, _step = self._played_range()
        return (float(self._state[self.played]) - lo) / ((hi - lo) or 1.0)

    def _sync_play(self):
        p = self.controls.get("play")
        if p is not None:
            f = min(max(float(self._play_fraction()), 0.0), 1.0)
            p.value = round(f * p.max)

    @staticmethod
    def _set_range(slider, lo, hi):
        if lo > slider.max:
            slider.max = hi
            slider.min = lo
        else:
            slider.min = lo
            slider.max = hi

    # -- views --------------------------------------------------------------------------------

    def _add_grid(self, ax, label=""):
        from matplotlib.collections import LineCollection

        grid = LineCollection([], **plotting.style("grid"))
        ax.add_collection(grid)
        self._grids[ax] = [grid, None, label]

    def _set_legend(self, items):
        self._legend_items = items
        self._update_legend()

    def _update_legend(self):
        steps = [
            f"{g[1]:g}" + (f" ({g[2]})" if g[2] else "")
            for g in self._grids.values()
            if g[1] is not None
        ]
        grid = (
            f" &nbsp; <span style='color:#999'>grid step {', '.join(steps)}</span>"
            if steps
            else ""
        )
        self.legend.value = html_legend(getattr(self, "_legend_items", [])).replace(
            "</div>", grid + "</div>"
        )

    def _set_view(self, ax, xlim, ylim):
        """Set limits with equal scales on both axes (spans proportional to the box) and the
        grid."""
        pos = ax.get_position()
        w_in, h_in = self.fig.get_size_inches()
        ratio = (pos.width * w_in) / (pos.height * h_in)
        (x0, x1), (y0, y1) = xlim, ylim
        cx, cy, sx, sy = (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0
        if sx / sy < ratio:
            sx = sy * ratio
        else:
            sy = sx / ratio
        xlim, ylim = (cx - sx / 2, cx + sx / 2), (cy - sy / 2, cy + sy / 2)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        if ax in self._grids:
            step = plotting.nice_step(max(sx, sy))
            self._grids[ax][0].set_segments(plotting.grid_segments(xlim, ylim, step))
            if self._grids[ax][1] != step:
                self._grids[ax][1] = step
                self._update_legend()

    def _fit_views(self):
        for ax, arrays in self._views():
            arrays = [a for a in arrays if a is not None and np.size(a)]
            if arrays:
                xlim, ylim = plotting.view_limits(*arrays)
                self._set_view(ax, xlim, ylim)

    def _ensure_visible(self):
        """Grow a view (never shrink it) when something left it, e.g. while dragging."""
        for ax, arrays in self._views():
            pts = np.vstack(
                [
                    np.asarray(a, dtype=float).reshape(-1, 2)
                    for a in arrays
                    if a is not None and np.size(a)
                ]
            )
            pts = pts[np.all(np.isfinite(pts), axis=1)]
            (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
            if len(pts) and (
                pts[:, 0].min() < x0
                or pts[:, 0].max() > x1
                or pts[:, 1].min() < y0
                or pts[:, 1].max() > y1
            ):
                xlim, ylim = plotting.view_limits(pts, [[x0, y0], [x1, y1]], margin=0.05)
                self._set_view(ax, xlim, ylim)

    def _refit(self, changed, keys=("points",)):
        if self._drag is None and any(k in changed for k in keys):
            self._fit_views()
        else:
            self._ensure_visible()

    # -- dragging -----------------------------------------------------------------------------

    def _ratio(self):
        return float(getattr(self.canvas, "device_pixel_ratio", 1.0) or 1.0)

    def _pick(self, event):
        best = None
        radius = PICK_RADIUS * self._ratio()
        for name, ax, pts, horizontal in self._handles():
            if event.inaxes is not ax or pts is None or not len(pts):
                continue
            disp = ax.transData.transform(np.asarray(pts, dtype=float))
            if horizontal:
                dist = np.hypot(disp[:, 0] - event.x, (disp[:, 1] - event.y) * 0.5)
            else:
                dist = np.hypot(disp[:, 0] - event.x, disp[:, 1] - event.y)
            i = int(np.nanargmin(dist))
            if dist[i] <= radius and (best is None or dist[i] < best[0]):
                best = (float(dist[i]), name, i, ax)
        return best

    def _on_press(self, event):
        if getattr(event, "button", None) != 1:
            return
        mode = getattr(getattr(self.canvas, "toolbar", None), "mode", "")
        if getattr(mode, "value", mode):
            return  # zoom or pan is active
        hit = self._pick(event)
        if hit is not None:
            _, name, index, ax = hit
            self._drag = (name, index, ax)
            self._animating = True

    def _on_motion(self, event):
        if self._drag is None or event.x is None or event.y is None:
            return
        name, index, ax = self._drag
        x, y = ax.transData.inverted().transform((event.x, event.y))
        try:
            self._drag_to(name, index, float(x), float(y))
        except (TypeError, ValueError) as err:
            self._show_error(err)

    def _on_release(self, event):
        if self._drag is not None:
            self._drag = None
            self._animating = self._playing
            self._fit_views()
            self._finish_frame()

    def _on_key(self, name, index, dx, dy, big=False):
        """An arrow key on the handle ``(name, index)`` chosen with Tab in the page: move it one
        step in the direction ``(dx, dy)`` (each -1, 0 or 1; y up), a grid step while snapping and
        4 pixels otherwise, four times as far with Shift. The view stays where it is, as in a
        drag."""
        found = None
        for hname, ax, pts, horizontal in self._handles():
            if hname == name and pts is not None and 0 <= index < len(pts):
                found = (ax, np.asarray(pts, dtype=float)[index], horizontal)
        if found is None:
            return
        ax, (x, y), horizontal = found
        if self._state.get("snap") and getattr(self, "_snap", None) is not None:
            sx = sy = float(self._snap)
        else:
            inv = ax.transData.inverted()
            (x0, y0), (x1, y1) = inv.transform([(0.0, 0.0), (4.0 * self._ratio(),) * 2])
            sx, sy = abs(x1 - x0), abs(y1 - y0)
        k = 4 if big else 1
        if horizontal:
            dy = 0
        self._drag = (name, index, ax)
        try:
            self._drag_to(name, index, x + k * dx * sx, y + k * dy * sy)
        except (TypeError, ValueError) as err:
            self._show_error(err)
        finally:
            self._drag = None
        self._finish_frame()

    def _coordinate(self, value):
        """A dragged coordinate: exact on the snap grid when snapping, a float otherwise."""
        if self._state.get("snap"):
            step = self._snap
            return sympy.Integer(round(value / float(step))) * step
        return float(value)

    def _moved_points(self, P, index, x, y):
        """``P`` with point ``index`` moved to (x, y), exact when snapping exact points."""
        cx, cy = self._coordinate(x), self._coordinate(y)
        if is_exact_array(P) and isinstance(cx, sympy.Basic):
            new = P.copy()
        else:
            new = to_float(P).copy()
            cx, cy = float(cx), float(cy)
        new[index, 0], new[index, 1] = cx, cy
        return new

    def control_positions(self):
        """Draggable handles in CSS pixels from the canvas's top-left corner (for UI tests).

        Returns a list of dicts ``{"name", "index", "x", "y", "horizontal", "data"}`` (``data``:
        the handle's coordinates in the axes).
        """
        for ax in self.fig.axes:
            ax.apply_aspect()
        ratio = self._ratio()
        height = self.fig.bbox.height
        out = []
        for name, ax, pts, horizontal in self._handles():
            if pts is None:
                continue
            data = np.asarray(pts, dtype=float)
            disp = ax.transData.transform(data)
            for i, (x, y) in enumerate(disp):
                out.append(
                    {
                        "name": name,
                        "index": i,
                        "x": float(x / ratio),
                        "y": float((height - y) / ratio),
                        "horizontal": bool(horizontal),
                        "data": [float(v) for v in data[i]],
                    }
                )
        return out

    def _css_id(self):
        # unique in the page even when several kernels (notebooks) show explorers
        return f"course-explorer-id-{os.getpid()}-{self._uid}"

    def describe(self):
        """Summary used by the browser test: id, kind, CSS class, handles and readout text."""
        return {
            "uid": self._uid,
            "kind": self.kind,
            "css_class": self._css_id(),
            "handles": self.control_positions(),
            "readout": self.readout.value,
        }


class PointsExplorer(Explorer):
    """An explorer of control points: their validation, snapping and polygon, and their dragging
    (the points are the handles, in the axes ``self.ax``)."""

    min_points = 1

    def _normalize_common(self, name, value, state):
        if name == "points":
            return as_planar(value, "points", self.min_points)
        if name == "snap":
            return as_bool(value, "snap")
        raise KeyError(name)

    def _snap_for(self, P):
        F = to_float(P)
        span = float(np.ptp(F, axis=0).max()) if len(F) > 1 else 1.0
        return snap_step(span)

    def _polygon_artist(self, ax):
        (line,) = ax.plot([], [], **plotting.style("polygon"))
        self.artists["polygon"] = line
        return line

    def _points_readout(self, P, name="b"):
        exact = is_exact_array(P)
        return ", ".join(
            f"{name}<sub>{i}</sub> = {esc(value_text(p, exact))}" for i, p in enumerate(P)
        )

    def _handles(self):
        return [("points", self.ax, to_float(self._state["points"]), False)]

    def _drag_to(self, name, index, x, y):
        self.update(points=self._moved_points(self._state["points"], index, x, y))
