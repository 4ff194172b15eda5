r"""Interactive explorers: sliders, play buttons and draggable control points on live figures.

Nine explorers, one per construction of the course; each function returns an explorer object that
displays as a widget when it is the last expression of a notebook cell:

========================================  ====================================================
:func:`casteljau_explorer`                de Casteljau construction at t (also outside [0, 1])
:func:`subdivision_explorer`              splitting at τ, repeated subdivision
:func:`elevation_explorer`                repeated degree elevation
:func:`derivative_explorer`               tangent vector, hodograph, curvature comb
:func:`weights_explorer`                  weights of a rational Bézier curve, conic type
:func:`basis_explorer`                    B-spline basis functions of an editable knot vector
:func:`deboor_explorer`                   de Boor triangle and its table of alphas
:func:`knot_insertion_explorer`           Boehm knot insertion, old and new polygons
:func:`nurbs_explorer`                    weights of the NURBS circle
========================================  ====================================================

How they are built. Every explorer draws on one matplotlib figure shown by the ipympl canvas widget
(the figure is created once, outside pyplot, so the explorers work whatever ``%matplotlib`` backend
is active, also when a notebook runs without a browser). A change of a control calls the explorer's
:meth:`Explorer.update`, which validates the change, recomputes with the pure functions of
:mod:`course_lib` (the explorers contain no mathematics of their own) and updates the existing
artists in place (``set_data``, ``set_offsets``, ``set_segments``, ``set_text``) before asking the
canvas to redraw. Control points (and knots) can be dragged with the mouse; a *snap* box, on by
default for exact input, rounds dragged coordinates to a dyadic grid so that the results stay exact.
Values are printed exactly (``course_lib.fmt``) when the input is exact and as decimals otherwise.
Parameters (t, τ, a knot to insert) given as floats are read as the decimals they show, like slider
values (0.3 is 3/10), so exact control points give exact readouts; float control points give floats.

Every explorer has a Reset button and exposes its state: ``explorer.state()`` (a dict), the state
entries as attributes (``explorer.points``, ``explorer.t``, ...), ``explorer.fig``,
``explorer.artists`` and ``explorer.controls``.
"""

from __future__ import annotations

import html
import itertools
import math
import os
import time
import warnings
import weakref

import numpy as np
import sympy

from . import bezier as _bezier
from . import bspline as _bspline
from . import nurbs as _nurbs
from . import plotting as _plotting
from . import rational as _rational
from ._validate import Q, as_count, as_points, as_scalar, as_weights, is_exact_array, to_float
from .display import fmt

__all__ = [
    "Explorer",
    "casteljau_explorer",
    "subdivision_explorer",
    "elevation_explorer",
    "derivative_explorer",
    "weights_explorer",
    "basis_explorer",
    "deboor_explorer",
    "knot_insertion_explorer",
    "nurbs_explorer",
    "live_explorers",
    "parse_knots",
]

PICK_RADIUS = 12  # CSS pixels around a handle that start a drag
MIN_FRAME_S = 0.033  # while playing or dragging, at most one frame per 33 ms is drawn (ipympl passes mouse moves at that rate)
READOUT_S = 0.2  # ... and the readout and the controls are refreshed at most every 0.2 s (always at the end)
_NEVER_MS = 10**9  # the Play widget's own step interval: never (the kernel times the frames)
CURVE_SAMPLES = 200

# Default data, all from the source texts.
BENSID_2_2 = [[1, -2], [2, 1], [3, 1], [4, -1]]  # Bensid exemple 2.2 (de Casteljau at t = 1/2)
BENSID_2_3 = [[1, 1], [3, 5], [7, 9], [11, 1]]  # Bensid exemple 2.3 (derivatives)
BENITEZ_CUBIC = [[1, 0], [0, 2], [3, 3], [2, 0]]  # Benítez §4, the Octave example
BENSID_3_2 = ([[1, 0], [1, 1], [0, 1]], [1, 1, 2])  # Bensid exemple 3.2 (quarter circle)
BENSID_4_1_KNOTS = [1, 2, 4, 5, 7, 9, 11]  # Bensid exemple 4.1 / 5.1
BENSID_5_1 = ([[-4, -1], [-2, 1], [1, 3], [3, 1]], BENSID_4_1_KNOTS, 2, sympy.Rational(17, 4))  # + ex. 5.3
BENSID_5_4 = ([[0, 0], [6, 12], [12, 12], [16, 4]], [0, 0, 0, 1, 3, 3, 3], 2, 2)  # Bensid exemple 5.4
BENSID_6_2 = (  # Bensid exemple 6.2 without its weights: a cubic B-spline, t = 2.7
    [[2, 1], [4, 8], [5, -1], [3, -2], [2, -4]],
    ["1.2", "1.4", "1.5", "2.0", "2.4", "3.1", "5.0", "6.4", "7.3"],
    3,
    sympy.Rational(27, 10),
)

_ids = itertools.count(1)
_live: "weakref.WeakValueDictionary[int, Explorer]" = weakref.WeakValueDictionary()


def live_explorers():
    """The explorers that still exist in this kernel, oldest first (used by the browser test)."""
    return [_live[k] for k in sorted(list(_live.keys())) if k in _live]


# ----------------------------------------------------------------------------------------------
# small helpers (formatting and conversions, no mathematics)
# ----------------------------------------------------------------------------------------------


def _is_exact_value(x) -> bool:
    if isinstance(x, np.ndarray):
        return is_exact_array(x)
    if isinstance(x, (list, tuple)):
        return all(_is_exact_value(v) for v in x)
    return isinstance(x, (int, sympy.Basic)) and not isinstance(x, (bool, sympy.Float))


def _text(x, exact=None) -> str:
    """Exact text for exact values, 4 significant digits otherwise."""
    if exact is None:
        exact = _is_exact_value(x)
    return fmt(x) if exact else fmt(x, digits=4)


def _approx(x, exact) -> str:
    """" ≈ decimals" after a long exact value (empty otherwise)."""
    if not exact:
        return ""
    text = fmt(x)
    if len(text) <= 20:
        return ""
    try:
        return " ≈ " + fmt(x, digits=4)
    except TypeError:  # pragma: no cover - symbolic values
        return ""


def _esc(x) -> str:
    return html.escape(str(x))


def _digits(step: float) -> int:
    return max(0, -math.floor(math.log10(step) + 1e-9)) + 1


def _decimal(value, step):
    """A slider's float value as the exact decimal it stands for (0.37 -> 37/100)."""
    return Q(round(float(value), _digits(step)))


def _within_half_step(current, value, step, log=False):
    """True when a slider's new value is the state's value rounded to the slider grid."""
    if current is None or isinstance(current, np.ndarray):
        return False
    try:
        c, v = float(current), float(value)
    except TypeError:  # pragma: no cover - symbolic state
        return False
    if log:
        if c <= 0 or v <= 0:
            return False
        c, v = math.log10(c), math.log10(v)
    return abs(c - v) <= step / 2 + 1e-12


def _param(value, name):
    """A parameter of an explorer: a float is read as the decimal it shows (0.3 -> 3/10), like a slider."""
    v = as_scalar(value, name)
    return Q(v) if isinstance(v, float) else v


def _copy_state(state):
    return {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in state.items()}


def _same(a, b) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.shape == b.shape and bool(np.all(a == b))
    return a == b


def _bool(value, name):
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False; got {value!r}.")
    return bool(value)


def _planar(points, name="points", min_points=1):
    P = as_points(points, name, min_points=min_points)
    if P.ndim != 2 or P.shape[1] != 2:
        raise ValueError(f"{name} must be points of the plane (2 coordinates each) to be explored; got shape {P.shape}.")
    return P


def _snap_step(span: float):
    """Dyadic grid step of about 1/32 of the data's extent (exact)."""
    k = round(math.log2(max(span, 1e-9) / 32))
    return sympy.Integer(2) ** k


def parse_knots(text):
    r"""Read a knot vector typed as text: numbers separated by commas or spaces, brackets optional.

    Each entry is read exactly by :func:`course_lib.Q` (``2.7`` is 27/10, ``1/3`` a fraction); the
    order and the count are checked by :func:`course_lib.bspline.validate_knots` (Bensid §4.1).

    Parameters
    ----------
    text : str

    Returns
    -------
    numpy.ndarray
        The exact knots, ``dtype=object``.

    Raises
    ------
    TypeError
        ``text`` is not a string.
    ValueError
        An entry that is not a number, fewer than two knots, or decreasing knots.

    Examples
    --------
    >>> parse_knots("0, 0, 1/2, 1.5 2")
    array([0, 0, 1/2, 3/2, 2], dtype=object)
    >>> parse_knots("0, 2, 1")
    Traceback (most recent call last):
    ...
    ValueError: Knots must be non-decreasing; knot 2 (=1) is smaller than knot 1 (=2).
    """
    if not isinstance(text, str):
        raise TypeError(f"knot text must be a string; got {type(text).__name__}.")
    cleaned = text.replace("[", " ").replace("]", " ").replace("(", " ").replace(")", " ").replace(";", ",")
    entries = [e for chunk in cleaned.split(",") for e in chunk.split()]
    if not entries:
        raise ValueError("A knot vector needs at least two numbers separated by commas or spaces; got an empty text.")
    values = []
    for i, e in enumerate(entries):
        try:
            values.append(Q(e))
        except ValueError:
            raise ValueError(f"Knot {i} must be a number such as 2, 1/3 or 2.5; got {e!r}.") from None
    return _bspline.validate_knots(values)


def _table(rows, header=None, caption=None):
    """Small HTML table (cells are already-escaped HTML)."""
    out = ['<table class="explorer-table" style="border-collapse:collapse;font-size:12px;font-family:monospace">']
    if caption:
        out.append(f'<caption style="text-align:left;font-family:sans-serif">{caption}</caption>')
    if header:
        cells = "".join(f'<th style="padding:2px 6px;border-bottom:1px solid #999">{h}</th>' for h in header)
        out.append(f"<tr>{cells}</tr>")
    for row in rows:
        out.append("<tr>" + "".join(f'<td style="padding:2px 6px;vertical-align:top">{c}</td>' for c in row) + "</tr>")
    out.append("</table>")
    return "".join(out)


def _legend(items):
    spans = []
    for label, color, dash in items:
        line = "┅┅" if dash else "━━"
        spans.append(f'<span style="color:{color};font-weight:bold">{line}</span>&nbsp;{_esc(label)}')
    return '<div style="font-size:12px;font-family:sans-serif">' + " &nbsp; ".join(spans) + "</div>"


_CANVAS_CLASS = None


def _canvas_class():
    """The ipympl canvas, with frame images compressed quickly and no pointer coordinates sent to a
    hidden footer (made once, on first use)."""
    global _CANVAS_CLASS
    if _CANVAS_CLASS is not None:
        return _CANVAS_CLASS
    from ipympl.backend_nbagg import Canvas

    class ExplorerCanvas(Canvas):
        """ipympl's canvas widget with a cheaper PNG for each frame (see :func:`_png`).

        The protocol is ipympl's: after a redraw the front end receives either the full image or,
        when nothing is transparent, a "diff" image in which unchanged pixels are 0. Pillow's PNG
        encoder chooses a row filter by trying all five, which for a 560 x 380 frame costs more than
        drawing the figure (7 ms against 4.5, at zlib level 1); unfiltered rows compress as well on
        these flat images, in about 2 ms with zlib and 0.4 ms with ISA-L (see :func:`_deflate`).
        Falls back to the inherited method if the canvas lacks the expected attributes. While the
        footer is hidden, the toolbar's messages (the pointer's coordinates after each mouse move)
        are not sent.
        """

        def send_json(self, content):
            # matplotlib's toolbar puts the pointer's coordinates in the canvas's footer after every
            # mouse move; the explorers hide the footer, so that message (one more widget update for
            # the browser per move, during a drag as often as the frames) would go nowhere.
            if content.get("type") == "message" and not self.footer_visible:
                return
            super().send_json(content)

        def get_diff_image(self):
            try:
                stale, last, force = self._png_is_old, self._last_buff, self._force_full
            except AttributeError:  # pragma: no cover - other matplotlib versions
                return super().get_diff_image()
            if not stale:
                return None
            rgba = np.asarray(self.get_renderer().buffer_rgba())
            words = rgba.view(np.uint32)[..., 0]
            full = bool(force) or words.shape != np.shape(last) or bool((rgba[..., 3] != 255).any())
            self.set_image_mode("full" if full else "diff")
            frame = words if full else np.where(words != last, words, 0)
            self._last_buff = words.copy()
            self._force_full = False
            self._png_is_old = False
            return _png(frame.view(np.uint8).reshape(*frame.shape, 4))

    _CANVAS_CLASS = ExplorerCanvas
    return ExplorerCanvas


def _deflate():
    """The function that compresses a frame's rows into a zlib stream (RFC 1950): ISA-L's
    (package ``isal``, a course dependency) when it imports, else the standard library's. At level 1
    ISA-L takes about a sixth of zlib's time on an explorer's frame (0.5 against 3.2 ms for
    760 x 360 pixels) for a stream a tenth smaller; any zlib decoder reads either."""
    global _DEFLATE
    if _DEFLATE is None:
        try:
            from isal.isal_zlib import compress
        except ImportError:  # pragma: no cover - isal is a dependency; a platform without it still works
            from zlib import compress
        _DEFLATE = compress
    return _DEFLATE


_DEFLATE = None


def _png(pixels, level=1):
    """PNG bytes of an 8-bit RGB or RGBA image, every row unfiltered, deflated at ``level``.

    PNG layout (ISO/IEC 15948): the signature, an IHDR chunk (width, height, bit depth 8, colour
    type 2 for RGB or 6 for RGBA, no interlace), one IDAT chunk holding the zlib stream of the
    rows, each preceded by its filter type 0, and IEND; each chunk is its length, type, data and
    the CRC-32 of type and data. The stream comes from :func:`_deflate`.

    Parameters
    ----------
    pixels : ndarray of uint8, shape (height, width, 3) or (height, width, 4)
    level : int, compression level 0..3 (the levels that both ISA-L and zlib have)

    >>> data = _png(np.zeros((1, 2, 3), dtype=np.uint8))
    >>> data[:8], data[12:16], data[-8:-4]
    (b'\\x89PNG\\r\\n\\x1a\\n', b'IHDR', b'IEND')
    """
    import struct
    import zlib

    pixels = np.asarray(pixels)
    if pixels.dtype != np.uint8 or pixels.ndim != 3 or pixels.shape[2] not in (3, 4) or 0 in pixels.shape[:2]:
        raise ValueError("A PNG frame must be a non-empty uint8 array of shape (height, width, 3 or 4); "
                         f"got dtype {pixels.dtype} and shape {pixels.shape}.")
    if isinstance(level, bool) or not isinstance(level, (int, np.integer)) or not 0 <= level <= 3:
        raise ValueError(f"The compression level must be an integer from 0 to 3; got {level!r}.")
    height, width, channels = pixels.shape
    rows = np.zeros((height, 1 + width * channels), dtype=np.uint8)
    rows[:, 1:] = pixels.reshape(height, width * channels)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, 8, 2 if channels == 3 else 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", _deflate()(rows, int(level)))
            + chunk(b"IEND", b""))


def _new_canvas(figsize, num):
    """A matplotlib figure on an ipympl canvas widget, outside pyplot's registry."""
    from ipympl.backend_nbagg import FigureManager
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, dpi=100)
    canvas = _canvas_class()(fig)
    with warnings.catch_warnings():
        # ipympl's toolbar passes its canvas on to traitlets, which warns about it
        warnings.filterwarnings("ignore", message="Passing unrecognized arguments", category=DeprecationWarning)
        FigureManager(canvas, num)
    canvas.header_visible = False
    canvas.footer_visible = False
    canvas.resizable = False
    canvas.toolbar_visible = "fade-in-fade-out"
    canvas.toolbar_position = "left"
    canvas.capture_scroll = False
    return fig, canvas


def _geometry_axes(ax):
    # No axis, ticks or text on the canvas: they cost more to render than the curves themselves.
    # Equal scaling comes from limits proportional to the axes' box (see Explorer._set_view).
    ax.set_axis_off()


# ----------------------------------------------------------------------------------------------
# the base class
# ----------------------------------------------------------------------------------------------


class Explorer:
    """Base class of the explorers: state, controls, in-place redraw, dragging, reset.

    Subclasses define ``_normalize`` (validate one state entry), ``_compute`` (call the pure
    functions, return the derived values), ``_build`` (axes, artists, controls), ``_draw`` (update the
    artists), ``_sync_controls``, ``_handles`` (what can be dragged) and ``_drag_to``.
    """

    kind = "explorer"
    title = ""
    figsize = (5.6, 3.8)
    play_steps = 100
    play_interval = 33

    def __init__(self, state):
        self._uid = next(_ids)
        self._quiet = 0
        self._drag = None
        self._animating = False  # a drag or Play is running: frames are drawn at once
        self._playing = False
        self._play_timer = None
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
        self._initial = _copy_state(normalized)
        self.fig, self.canvas = _new_canvas(self.figsize, self._uid)
        self.artists = {}
        self.controls = {}
        self._grids = {}
        self.readout = self._html("explorer-readout")
        self.message = self._html("explorer-message")
        self.legend = self._html("explorer-legend")
        import ipywidgets as W

        self.reset_button = W.Button(description="Reset", icon="undo", tooltip="restore the initial state",
                                     layout=W.Layout(width="90px"))
        self.reset_button.add_class("explorer-reset")
        self.reset_button.on_click(lambda _b: self.reset())
        self._build()
        self._fit_views()
        self._draw(set(self._state))
        self._sync()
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
        return f"<{type(self).__name__} #{self._uid}: " + ", ".join(
            f"{k}={_text(v) if isinstance(v, (np.ndarray, sympy.Basic)) else v!r}" for k, v in self._state.items()
        ) + ">"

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

        rows = [W.HBox(row, layout=W.Layout(flex_flow="row wrap", align_items="center")) for row in self._control_rows()]
        body = W.HBox([self.canvas, self.readout], layout=W.Layout(flex_flow="row wrap", align_items="flex-start"))
        title = W.HTML(f"<b>{_esc(self.title)}</b>")
        return W.VBox([title, *rows, self.legend, body, self.message])

    # -- state --------------------------------------------------------------------------------

    def state(self):
        """A copy of the state, plus the derived values a reader sees (e.g. the current point)."""
        out = _copy_state(self._state)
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
                f"{type(self).__name__}.update() got unknown state entries {unknown}; known: {sorted(self._state)}."
            )
        new = dict(self._state)
        for k, v in changes.items():
            new[k] = self._normalize(k, v, {**new, **changes})
        new = self._adjust(new, set(changes))
        moved = {k for k in new if not _same(new[k], self._state[k])}
        if not moved and self._drag is not None:
            # a mouse move that leaves the dragged handle where it was (on the same grid point
            # while snapping): the frame would be the one already shown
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
        self._state = _copy_state(self._initial)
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
            f"&#9888; {_esc(err)}</div>"
        )

    def _slider(self, name, lo, hi, step, description, cls=None, **kw):
        import ipywidgets as W

        s = W.FloatSlider(value=lo, min=lo, max=hi, step=step, description=description, continuous_update=True,
                          readout_format=f".{_digits(step)}f", layout=W.Layout(width="360px"), **kw)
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
        if _within_half_step(current, value, step):
            # the front end snapping a value that is not on the slider's grid, not a user's move
            return
        self._from_control(**{name: _decimal(value, step)})

    def _int_slider(self, name, lo, hi, description, cls=None):
        import ipywidgets as W

        s = W.IntSlider(value=lo, min=lo, max=max(hi, lo), step=1, description=description, continuous_update=True,
                        layout=W.Layout(width="300px"))
        if cls:
            s.add_class(cls)
        s.observe(lambda ch: self._from_control(**{name: int(ch["new"])}), "value")
        self.controls[name] = s
        return s

    def _checkbox(self, name, description):
        import ipywidgets as W

        c = W.Checkbox(value=bool(self._state[name]), description=description, indent=False,
                       layout=W.Layout(width="auto"))
        c.observe(lambda ch: self._from_control(**{name: bool(ch["new"])}), "value")
        self.controls[name] = c
        return c

    def _play(self, steps=None, interval=None):
        """The Play control. Its buttons start and stop the animation, but the frames are timed here, in
        the kernel: a Play widget stepping itself waits for the kernel to acknowledge each step before
        it sends the next, which caps the animation at the round-trip rate (about 15 steps per second
        in JupyterLab on a small machine)."""
        import ipywidgets as W

        self._frame_interval = interval or self.play_interval
        p = W.Play(value=0, min=0, max=steps or self.play_steps, step=1, interval=_NEVER_MS,
                   description="play", repeat=True, show_repeat=False)
        p.add_class("explorer-play")
        p.observe(lambda ch: self._played(ch["new"]), "value")
        p.observe(lambda ch: self._set_playing(bool(ch["new"])), "playing")
        self.controls["play"] = p
        return p

    def _set_playing(self, playing):
        self._playing = playing
        if playing:
            if self._play_timer is None:
                self._play_timer = self.canvas.new_timer(interval=self._frame_interval)
                self._play_timer.add_callback(self._tick)
            self._animating = True
            self._play_timer.start()
        else:
            if self._play_timer is not None:
                self._play_timer.stop()
            self._animating = self._drag is not None
            self._finish_frame()

    def _tick(self):
        """One animation step (called by the kernel-side timer while Play runs)."""
        p = self.controls["play"]
        if not p.playing:
            self._set_playing(False)
            return
        k = p.value + p.step
        if k > p.max:
            if not p.repeat:
                p.playing = False
                return
            k = p.min
        p.value = k

    def _redraw(self):
        """Show the new state: while an animation or a drag runs, draw at once (at most one frame per
        ``MIN_FRAME_S``, the last state always drawn); otherwise let the browser ask for the frame."""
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
        """Draw and send the frame now, as a full image: frames sent without waiting for the browser
        to ask may be skipped by it (it shows the newest image), so none may depend on the previous
        one, as ipympl's "diff" images do."""
        self.canvas._force_full = True
        self.canvas.draw()

    def _show_readout(self, html):
        """Set the readout; while an animation or a drag runs, at most every ``READOUT_S`` (the text
        is the part of a frame that costs the browser most), the last one shown at the end."""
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

    def _play_to(self, fraction):  # pragma: no cover - overridden when there is a play button
        pass

    def _play_fraction(self):
        return 0.0

    def _sync_play(self):
        p = self.controls.get("play")
        if p is not None:
            f = min(max(float(self._play_fraction()), 0.0), 1.0)
            p.value = int(round(f * p.max))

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

        grid = LineCollection([], **_plotting.style("grid"))
        ax.add_collection(grid)
        self._grids[ax] = [grid, None, label]

    def _set_legend(self, items):
        self._legend_items = items
        self._update_legend()

    def _update_legend(self):
        steps = [f"{g[1]:g}" + (f" ({g[2]})" if g[2] else "") for g in self._grids.values() if g[1] is not None]
        grid = f" &nbsp; <span style='color:#999'>grid step {', '.join(steps)}</span>" if steps else ""
        self.legend.value = _legend(getattr(self, "_legend_items", [])).replace("</div>", grid + "</div>")

    def _set_view(self, ax, xlim, ylim):
        """Set limits with equal scales on both axes (spans proportional to the box) and the grid."""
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
            step = _plotting.nice_step(max(sx, sy))
            self._grids[ax][0].set_segments(_plotting.grid_segments(xlim, ylim, step))
            if self._grids[ax][1] != step:
                self._grids[ax][1] = step
                self._update_legend()

    def _fit_views(self):
        for ax, arrays in self._views():
            arrays = [a for a in arrays if a is not None and np.size(a)]
            if arrays:
                xlim, ylim = _plotting.view_limits(*arrays)
                self._set_view(ax, xlim, ylim)

    def _ensure_visible(self):
        """Grow a view (never shrink it) when something left it, e.g. while dragging."""
        for ax, arrays in self._views():
            pts = np.vstack([np.asarray(a, dtype=float).reshape(-1, 2) for a in arrays if a is not None and np.size(a)])
            pts = pts[np.all(np.isfinite(pts), axis=1)]
            (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
            if len(pts) and (pts[:, 0].min() < x0 or pts[:, 0].max() > x1 or pts[:, 1].min() < y0 or pts[:, 1].max() > y1):
                xlim, ylim = _plotting.view_limits(pts, [[x0, y0], [x1, y1]], margin=0.05)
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

        Returns a list of dicts ``{"name", "index", "x", "y", "horizontal", "data"}`` (``data``: the
        handle's coordinates in the axes).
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
                out.append({"name": name, "index": i, "x": float(x / ratio), "y": float((height - y) / ratio),
                            "horizontal": bool(horizontal), "data": [float(v) for v in data[i]]})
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


# ----------------------------------------------------------------------------------------------
# shared pieces
# ----------------------------------------------------------------------------------------------


class _PointsMixin:
    """Normalizers shared by the explorers with control points."""

    min_points = 1

    def _normalize_common(self, name, value, state):
        if name == "points":
            return _planar(value, "points", self.min_points)
        if name == "snap":
            return _bool(value, "snap")
        raise KeyError(name)

    def _snap_for(self, P):
        F = to_float(P)
        span = float(np.ptp(F, axis=0).max()) if len(F) > 1 else 1.0
        return _snap_step(span)

    def _polygon_artist(self, ax):
        line, = ax.plot([], [], **_plotting.style("polygon"))
        self.artists["polygon"] = line
        return line

    def _points_readout(self, P, name="b"):
        exact = is_exact_array(P)
        return ", ".join(f"{name}<sub>{i}</sub> = {_esc(_text(p, exact))}" for i, p in enumerate(P))


# ----------------------------------------------------------------------------------------------
# 1. de Casteljau
# ----------------------------------------------------------------------------------------------


class CasteljauExplorer(_PointsMixin, Explorer):
    """The de Casteljau construction at t (see :func:`casteljau_explorer`)."""

    kind = "casteljau"
    title = "de Casteljau construction"
    t_range = (-0.5, 1.5)

    def __init__(self, points=None, t=0.5):
        P = _planar(BENSID_2_2 if points is None else points)
        self._snap = self._snap_for(P)
        super().__init__(dict(points=P, t=t, level=len(P) - 1, trace=False, construction=True, hull=False,
                              snap=is_exact_array(P)))

    def _normalize(self, name, value, state):
        if name == "t":
            return _param(value, "t")
        if name == "level":
            return as_count(value, "level")
        if name in ("trace", "construction", "hull"):
            return _bool(value, name)
        return self._normalize_common(name, value, state)

    def _adjust(self, state, changed):
        n = len(state["points"]) - 1
        if "points" in changed and "level" not in changed:
            state["level"] = n if state["level"] >= len(self._state["points"]) - 1 else min(state["level"], n)
        if state["level"] > n:
            raise ValueError(f"level must be between 0 and the degree {n}; got {state['level']}.")
        return state

    def _compute(self, state, changed):
        P, t = state["points"], state["t"]
        d = {}
        if "points" in changed or not self._derived:
            lo, hi = self.t_range
            ts = np.linspace(lo, hi, 2 * CURVE_SAMPLES + 1)
            d["ts"] = ts
            d["samples"] = _bezier.evaluate(to_float(P), ts)
            d["hull"] = _plotting.hull_polygon(P) if len(P) >= 1 else None
            d["float_points"] = to_float(P)
        else:
            d.update({k: self._derived[k] for k in ("ts", "samples", "hull", "float_points")})
        levels = _bezier.de_casteljau_levels(P, t)
        d["levels"] = levels
        d["point"] = levels[-1][0]
        d["exact"] = is_exact_array(levels[-1])
        d["float_levels"] = _bezier.de_casteljau_levels(d["float_points"], float(t)) if d["exact"] else levels
        return d

    def _public(self, d):
        return {"point": d["point"], "levels": d["levels"]}

    def _build(self):
        from matplotlib.collections import LineCollection
        from matplotlib.patches import Polygon

        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        _geometry_axes(ax)
        self._add_grid(ax)
        A = self.artists
        A["hull"] = ax.add_patch(Polygon(np.zeros((3, 2)), closed=True, **_plotting.style("hull")))
        A["extension"], = ax.plot([], [], **_plotting.style("curve_extension"))
        A["curve"], = ax.plot([], [], **_plotting.style("curve"))
        A["trace"], = ax.plot([], [], **_plotting.style("trace"))
        self._polygon_artist(ax)
        A["levels"] = ax.add_collection(LineCollection([], lw=1.4, zorder=6))
        A["level_points"] = ax.scatter(np.zeros(0), np.zeros(0), s=28, zorder=7, edgecolors="black", linewidths=0.5)
        A["point"], = ax.plot([], [], **_plotting.style("point"))
        pal = _plotting.PALETTE
        self._set_legend([("curve on [0, 1]", pal["blue"], False), ("extension", pal["blue"], True),
                          ("control polygon (drag the points)", pal["grey"], True),
                          ("construction levels", pal["sky"], False), ("C(t)", pal["vermillion"], False)])
        lo, hi = self.t_range
        self._slider("t", lo, hi, 0.01, "t", cls="explorer-main-slider")
        self._play()
        n = len(self._state["points"]) - 1
        self._int_slider("level", 0, n, "level")
        self._checkbox("construction", "construction")
        self._checkbox("trace", "trace")
        self._checkbox("hull", "convex hull")
        self._checkbox("snap", "snap to grid")

    def _control_rows(self):
        c = self.controls
        return [[c["t"], c["play"], self.reset_button], [c["level"], c["construction"], c["trace"], c["hull"], c["snap"]]]

    def _views(self):
        d = self._derived
        inside = (d["ts"] >= 0) & (d["ts"] <= 1)
        return [(self.ax, [d["float_points"], d["samples"][inside], d["float_levels"][-1]])]

    def _after_change(self, changed):
        self._refit(changed)

    def _draw(self, changed):
        s, d, A = self._state, self._derived, self.artists
        P = to_float(s["points"])
        t = float(s["t"])
        ts, xy = d["ts"], d["samples"]
        if "points" in changed:
            inside = (ts >= 0) & (ts <= 1)
            A["curve"].set_data(xy[inside, 0], xy[inside, 1])
            ext = np.where(inside[:, None], np.nan, xy)
            A["extension"].set_data(ext[:, 0], ext[:, 1])
            A["polygon"].set_data(P[:, 0], P[:, 1])
            if d["hull"] is not None and len(d["hull"]) >= 3:
                A["hull"].set_xy(d["hull"])
        A["hull"].set_visible(bool(s["hull"]))
        lo, hi = sorted((0.0, t))
        mask = (ts >= lo) & (ts <= hi)
        A["trace"].set_data(xy[mask, 0], xy[mask, 1])
        A["trace"].set_visible(bool(s["trace"]))
        n = len(P) - 1
        level = s["level"]
        polys = _plotting.level_polylines(d["float_levels"], level) if s["construction"] else []
        segs = [p for p in polys if len(p) > 1]
        A["levels"].set_segments(segs)
        A["levels"].set_color([_plotting.level_color(r) for r, p in enumerate(polys, start=1) if len(p) > 1])
        inner = [(r, p) for r, p in enumerate(polys, start=1) if r < n]
        offs = np.vstack([p for _, p in inner]) if inner else np.zeros((0, 2))
        A["level_points"].set_offsets(offs)
        A["level_points"].set_facecolors([_plotting.level_color(r) for r, p in inner for _ in range(len(p))])
        pt = d["float_levels"][-1][0]
        if level == n:
            A["point"].set_data([pt[0]], [pt[1]])
        else:
            A["point"].set_data([], [])
        exact = d["exact"]
        rows = []
        for r, lv in enumerate(d["levels"][: level + 1]):
            rows.append([f"r={r}", " ".join(_esc(_text(p, exact)) for p in lv)])
        head = (f"<div style='font-family:sans-serif'>t = {_esc(_text(s['t'], _is_exact_value(s['t'])))}<br>"
                f"<b>C(t) = <span class='explorer-point'>{_esc(_text(d['point'], exact))}</span></b>"
                f"{_esc(_approx(d['point'], exact))}"
                f"{'' if level == n else ' (shown at level ' + str(n) + ')'}</div>")
        self._show_readout(head + _table(rows, caption="levels b<sub>i</sub><sup>r</sup>(t)"))

    def _sync_controls(self):
        c, s = self.controls, self._state
        c["t"].value = min(max(float(s["t"]), c["t"].min), c["t"].max)
        c["level"].max = len(s["points"]) - 1
        c["level"].value = s["level"]
        for k in ("construction", "trace", "hull", "snap"):
            c[k].value = s[k]
        self._sync_play()

    def _play_to(self, f):
        self._from_control(t=_decimal(f, 0.01))

    def _play_fraction(self):
        return float(self._state["t"])

    def _handles(self):
        return [("points", self.ax, to_float(self._state["points"]), False)]

    def _drag_to(self, name, index, x, y):
        self.update(points=self._moved_points(self._state["points"], index, x, y))


def casteljau_explorer(points=None, t=0.5):
    r"""Explore the de Casteljau algorithm :math:`b_i^r(t) = (1-t)b_i^{r-1}(t) + t\,b_{i+1}^{r-1}(t)`.

    A t slider (from -0.5 to 1.5, so that the extrapolation outside [0, 1] of Notes §2.2 can be
    seen) with a play button, a *level* slider that reveals the levels :math:`r = 1, \dots, n` one
    at a time, toggles for the construction lines, the trace of the curve from 0 to t and the convex
    hull, and draggable control points. The triangle of points is printed beside the figure, exactly
    for exact input. The values come from :func:`course_lib.bezier.de_casteljau_levels` and
    :func:`course_lib.bezier.evaluate`. Bensid §2.4, exemple 2.2 (the default cubic); Benítez §3.

    Parameters
    ----------
    points : sequence of planar points, optional
        Default: the cubic of Bensid exemple 2.2.
    t : number, default 0.5

    Returns
    -------
    CasteljauExplorer
        State entries: ``points``, ``t``, ``level``, ``trace``, ``construction``, ``hull``, ``snap``;
        ``state()`` adds ``point`` (:math:`C(t)`) and ``levels``.

    Raises
    ------
    TypeError, ValueError
        Bad points or t.

    Examples
    --------
    >>> e = casteljau_explorer()
    >>> fmt(e.state()["point"])
    '(5/2, 3/8)'
    >>> fmt(e.update(t=Q("1/4")).state()["point"])
    '(7/4, -19/64)'
    """
    return CasteljauExplorer(points, t)


# ----------------------------------------------------------------------------------------------
# 2. subdivision
# ----------------------------------------------------------------------------------------------


class SubdivisionExplorer(_PointsMixin, Explorer):
    """Subdivision at τ, repeated (see :func:`subdivision_explorer`)."""

    kind = "subdivision"
    title = "Subdivision"
    max_depth = 6

    def __init__(self, points=None, tau=0.5, depth=0):
        P = _planar(BENSID_2_2 if points is None else points)
        self._snap = self._snap_for(P)
        super().__init__(dict(points=P, tau=tau, depth=depth, snap=is_exact_array(P)))

    def _normalize(self, name, value, state):
        if name == "tau":
            v = _param(value, "tau")
            if not 0 <= v <= 1:
                raise ValueError(f"tau must lie in [0, 1] to split the curve into two pieces; got {_text(v)}.")
            return v
        if name == "depth":
            k = as_count(value, "depth")
            if k > self.max_depth:
                raise ValueError(f"depth must be at most {self.max_depth} (2^(depth+1) polygons); got {k}.")
            return k
        return self._normalize_common(name, value, state)

    def _compute(self, state, changed):
        P, tau, depth = state["points"], state["tau"], state["depth"]
        d = {}
        if "points" in changed or not self._derived:
            d["samples"] = _plotting.bezier_samples(P, CURVE_SAMPLES)[1]
        else:
            d["samples"] = self._derived["samples"]
        left, right = _bezier.subdivide(P, tau)
        d["left"], d["right"] = left, right
        d["left_pieces"] = _bezier.subdivide_repeatedly(to_float(left), depth)
        d["right_pieces"] = _bezier.subdivide_repeatedly(to_float(right), depth)
        return d

    def _public(self, d):
        return {"left": d["left"], "right": d["right"], "polygons": len(d["left_pieces"]) + len(d["right_pieces"])}

    def _build(self):
        from matplotlib.collections import LineCollection

        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        _geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, _plotting.PALETTE
        A["curve"], = ax.plot([], [], **_plotting.style("curve"))
        self._polygon_artist(ax)
        A["left"] = ax.add_collection(LineCollection([], color=pal["orange"], lw=1.6, zorder=6))
        A["right"] = ax.add_collection(LineCollection([], color=pal["sky"], lw=1.6, zorder=6))
        # points of one colour as a line's markers, not a scatter: before it draws, a scatter of
        # one marker measures the marker's outline (Path.get_extents through every Bezier segment of
        # a circle), 1.7 ms a frame; a line stamps its marker without that
        A["left_points"], = ax.plot([], [], ls="", marker="o", ms=np.sqrt(22), mfc=pal["orange"], mec="black",
                                    mew=0.5, zorder=7)
        A["right_points"], = ax.plot([], [], ls="", marker="s", ms=np.sqrt(22), mfc=pal["sky"], mec="black",
                                     mew=0.5, zorder=7)
        A["split"], = ax.plot([], [], **_plotting.style("point"))
        self._set_legend([("curve", pal["blue"], False), ("control polygon (drag)", pal["grey"], True),
                          ("left part [0, τ]", pal["orange"], False), ("right part [τ, 1]", pal["sky"], False)])
        self._slider("tau", 0.0, 1.0, 0.01, "τ", cls="explorer-main-slider")
        self._play()
        self._int_slider("depth", 0, self.max_depth, "depth")
        self._checkbox("snap", "snap to grid")

    def _control_rows(self):
        c = self.controls
        return [[c["tau"], c["play"], self.reset_button], [c["depth"], c["snap"]]]

    def _views(self):
        return [(self.ax, [to_float(self._state["points"]), self._derived["samples"]])]

    def _after_change(self, changed):
        self._refit(changed)

    def _draw(self, changed):
        s, d, A = self._state, self._derived, self.artists
        P = to_float(s["points"])
        if "points" in changed:
            xy = d["samples"]
            A["curve"].set_data(xy[:, 0], xy[:, 1])
            A["polygon"].set_data(P[:, 0], P[:, 1])
        for side in ("left", "right"):
            pieces = d[f"{side}_pieces"]
            A[side].set_segments(pieces)
            ends = np.vstack(pieces)
            A[f"{side}_points"].set_data(ends[:, 0], ends[:, 1])
        split = to_float(d["right"][0])
        A["split"].set_data([split[0]], [split[1]])
        exact = is_exact_array(d["left"])
        count = len(d["left_pieces"]) + len(d["right_pieces"])
        self._show_readout((
            f"<div style='font-family:sans-serif'>τ = {_esc(_text(s['tau']))}, depth {s['depth']}: "
            f"{count} polygons<br>split point C(τ) = <b class='explorer-point'>{_esc(_text(d['right'][0], exact))}</b>"
            f"{_esc(_approx(d['right'][0], exact))}</div>"
            + _table([["left", _esc(_text(d["left"], exact))], ["right", _esc(_text(d["right"], exact))]],
                     caption="control points of the two halves")
        ))

    def _sync_controls(self):
        c, s = self.controls, self._state
        c["tau"].value = float(s["tau"])
        c["depth"].value = s["depth"]
        c["snap"].value = s["snap"]
        self._sync_play()

    def _play_to(self, f):
        self._from_control(tau=_decimal(f, 0.01))

    def _play_fraction(self):
        return float(self._state["tau"])

    def _handles(self):
        return [("points", self.ax, to_float(self._state["points"]), False)]

    def _drag_to(self, name, index, x, y):
        self.update(points=self._moved_points(self._state["points"], index, x, y))


def subdivision_explorer(points=None, tau=0.5, depth=0):
    r"""Explore subdivision: the de Casteljau points at τ are the control points of both halves.

    The left polygon :math:`b_0^0, b_0^1, \dots, b_0^n` (orange) and the right one
    :math:`b_0^n, \dots, b_n^0` (blue) describe the curve on :math:`[0, \tau]` and
    :math:`[\tau, 1]` (:func:`course_lib.bezier.subdivide`); the *depth* slider subdivides both
    halves again and again at 1/2 (:func:`course_lib.bezier.subdivide_repeatedly`) and the
    :math:`2^{depth+1}` polygons converge to the curve. Notes §2.2 (figure 2.8), Bensid §2.8,
    théorème 2.3.

    Parameters
    ----------
    points : sequence of planar points, optional
        Default: the cubic of Bensid exemple 2.2.
    tau : number in [0, 1], default 0.5
    depth : int in 0..6, default 0

    Returns
    -------
    SubdivisionExplorer
        State entries ``points``, ``tau``, ``depth``, ``snap``; ``state()`` adds ``left``, ``right``
        and ``polygons``.

    Raises
    ------
    TypeError, ValueError
        Bad points, τ outside [0, 1], depth outside 0..6.

    Examples
    --------
    >>> e = subdivision_explorer(tau=Q("1/2"))
    >>> print(fmt(e.state()["left"]))
    [(1, -2), (3/2, -1/2), (2, 1/4), (5/2, 3/8)]
    >>> e.update(depth=2).state()["polygons"]
    8
    """
    return SubdivisionExplorer(points, tau, depth)


# ----------------------------------------------------------------------------------------------
# 3. degree elevation
# ----------------------------------------------------------------------------------------------


class ElevationExplorer(_PointsMixin, Explorer):
    """Repeated degree elevation (see :func:`elevation_explorer`)."""

    kind = "elevation"
    title = "Degree elevation"
    max_times = 12
    play_interval = 500

    def __init__(self, points=None, times=0):
        P = _planar(BENITEZ_CUBIC if points is None else points)
        self._snap = self._snap_for(P)
        super().__init__(dict(points=P, times=times, snap=is_exact_array(P)))

    def _normalize(self, name, value, state):
        if name == "times":
            k = as_count(value, "times")
            if k > self.max_times:
                raise ValueError(f"times must be at most {self.max_times}; got {k}.")
            return k
        return self._normalize_common(name, value, state)

    def _compute(self, state, changed):
        P = state["points"]
        d = {}
        if "points" in changed or not self._derived:
            d["samples"] = _plotting.bezier_samples(P, CURVE_SAMPLES)[1]
        else:
            d["samples"] = self._derived["samples"]
        d["elevated"] = _bezier.elevate(P, state["times"])
        return d

    def _public(self, d):
        return {"elevated": d["elevated"]}

    def _build(self):
        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        _geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, _plotting.PALETTE
        A["curve"], = ax.plot([], [], **_plotting.style("curve"))
        self._polygon_artist(ax)
        A["elevated"], = ax.plot([], [], **_plotting.style("new_polygon"))
        self._set_legend([("curve", pal["blue"], False), ("control polygon (drag)", pal["grey"], True),
                          ("elevated polygon", pal["green"], False)])
        self._int_slider("times", 0, self.max_times, "elevations", cls="explorer-main-slider")
        self._play(steps=self.max_times)
        self._checkbox("snap", "snap to grid")

    def _control_rows(self):
        c = self.controls
        return [[c["times"], c["play"], self.reset_button], [c["snap"]]]

    def _views(self):
        return [(self.ax, [to_float(self._state["points"]), self._derived["samples"]])]

    def _after_change(self, changed):
        self._refit(changed)

    def _draw(self, changed):
        s, d, A = self._state, self._derived, self.artists
        P = to_float(s["points"])
        if "points" in changed:
            xy = d["samples"]
            A["curve"].set_data(xy[:, 0], xy[:, 1])
            A["polygon"].set_data(P[:, 0], P[:, 1])
        E = to_float(d["elevated"])
        A["elevated"].set_data(E[:, 0], E[:, 1])
        n = len(P) - 1
        self._show_readout((
            f"<div style='font-family:sans-serif'>degree {n} elevated {s['times']} time(s) to degree "
            f"<b class='explorer-point'>{n + s['times']}</b></div>"
            "<div style='max-height:300px;overflow:auto;font-family:monospace;font-size:12px'>"
            + self._points_readout(d["elevated"], "P*").replace(", P*", "<br>P*") + "</div>"
        ))

    def _sync_controls(self):
        c, s = self.controls, self._state
        c["times"].value = s["times"]
        c["snap"].value = s["snap"]
        self._sync_play()

    def _play_to(self, f):
        self._from_control(times=int(round(f * self.max_times)))

    def _play_fraction(self):
        return self._state["times"] / self.max_times

    def _handles(self):
        return [("points", self.ax, to_float(self._state["points"]), False)]

    def _drag_to(self, name, index, x, y):
        self.update(points=self._moved_points(self._state["points"], index, x, y))


def elevation_explorer(points=None, times=0):
    r"""Explore degree elevation :math:`P_i^* = \frac{i}{n+1}P_{i-1} + \left(1 - \frac{i}{n+1}\right)P_i`.

    The slider elevates the degree 0 to 12 times (:func:`course_lib.bezier.elevate`); the play
    button steps through the elevations and shows the polygon converging to the curve (Notes §2.3,
    figure 2.11). The elevated control points are listed exactly for exact input.

    Parameters
    ----------
    points : sequence of planar points, optional
        Default: the cubic of Benítez's Octave example, (1, 0), (0, 2), (3, 3), (2, 0).
    times : int in 0..12, default 0

    Returns
    -------
    ElevationExplorer
        State entries ``points``, ``times``, ``snap``; ``state()`` adds ``elevated``.

    Raises
    ------
    TypeError, ValueError
        Bad points or times.

    Examples
    --------
    >>> e = elevation_explorer(times=1)
    >>> print(fmt(e.state()["elevated"]))
    [(1, 0), (1/4, 3/2), (3/2, 5/2), (11/4, 9/4), (2, 0)]
    """
    return ElevationExplorer(points, times)


# ----------------------------------------------------------------------------------------------
# 4. derivatives, hodograph, curvature comb
# ----------------------------------------------------------------------------------------------


class DerivativeExplorer(_PointsMixin, Explorer):
    """Tangent vector, hodograph and curvature comb (see :func:`derivative_explorer`)."""

    kind = "derivative"
    title = "Derivatives: tangent, hodograph, curvature"
    figsize = (7.6, 3.6)
    min_points = 2
    comb_teeth = 60

    def __init__(self, points=None, weights=None, t=0.3):
        P = _planar(BENSID_2_3 if points is None else points, min_points=2)
        self._snap = self._snap_for(P)
        super().__init__(dict(points=P, weights=weights, t=t, comb=True, comb_scale=1.0, snap=is_exact_array(P)))

    def _normalize(self, name, value, state):
        if name == "weights":
            if value is None:
                return None
            return as_weights(value, len(_planar(state["points"], min_points=2)), rule="positive")
        if name == "t":
            v = _param(value, "t")
            if not 0 <= v <= 1:
                raise ValueError(f"t must lie in [0, 1]; got {_text(v)}.")
            return v
        if name == "comb":
            return _bool(value, "comb")
        if name == "comb_scale":
            v = float(as_scalar(value, "comb_scale"))
            if not v > 0:
                raise ValueError(f"comb_scale must be positive; got {v}.")
            return v
        return self._normalize_common(name, value, state)

    def _adjust(self, state, changed):
        if state["weights"] is not None and len(state["weights"]) != len(state["points"]):
            raise ValueError(
                f"weights must have one weight per control point: expected {len(state['points'])}, got {len(state['weights'])}."
            )
        return state

    def _compute(self, state, changed):
        P, w, t = state["points"], state["weights"], state["t"]
        n = len(P) - 1
        d = {}
        if {"points", "weights"} & changed or not self._derived:
            ts = np.linspace(0, 1, CURVE_SAMPLES)
            if w is None:
                d["samples"] = _bezier.evaluate(to_float(P), ts)
                H = _bezier.hodograph(P)
                d["hodograph_points"] = H
                d["hodograph"] = _bezier.evaluate(to_float(H), ts)
            else:
                Pf, wf = to_float(P), to_float(w)
                d["samples"] = _rational.rational_evaluate(Pf, wf, ts)
                d["hodograph_points"] = None
                d["hodograph"] = _rational.rational_derivatives_at(Pf, wf, ts, 1)[1]
            cts = np.linspace(0, 1, self.comb_teeth)
            feet, tips, kappa = d["comb_unit"] = _plotting.curvature_comb(P, cts, 1.0, w)
            finite = np.abs(kappa[np.isfinite(kappa)])
            F = to_float(P)
            size = float(np.ptp(F, axis=0).max()) or 1.0
            top = float(finite.max()) if finite.size else 0.0
            d["comb_base"] = size / 5 / top if top > 0 else 1.0
            d["comb_ts"] = cts
        else:
            for k in ("samples", "hodograph_points", "hodograph", "comb_base", "comb_ts", "comb_unit"):
                d[k] = self._derived[k]
        if {"points", "weights", "comb_scale"} & changed or "comb" not in self._derived:
            # a tooth is C - s kappa N, linear in s: scale the teeth of s = 1 rather than compute again
            feet, tips, kappa = d["comb_unit"]
            s = d["comb_base"] * float(state["comb_scale"])
            d["comb"] = (feet, feet + s * (tips - feet), kappa)
        else:
            d["comb"] = self._derived["comb"]
        # the curvature is printed as a decimal: its exact value (a square root) is slow to simplify
        if w is None:
            d["point"] = _bezier.de_casteljau(P, t)
            d["velocity"] = _bezier.derivative(P, t, 1)
            try:
                d["curvature"] = _bezier.curvature(to_float(P), float(t))
            except ValueError:
                d["curvature"] = None
        else:
            der = _rational.rational_derivatives(P, w, t, 1)
            d["point"], d["velocity"] = der[0], der[1]
            try:
                d["curvature"] = _rational.rational_curvature(to_float(P), to_float(w), float(t))
            except ValueError:
                d["curvature"] = None
        d["degree"] = n
        return d

    def _public(self, d):
        return {"point": d["point"], "velocity": d["velocity"], "curvature": d["curvature"],
                "hodograph_points": d["hodograph_points"]}

    def _build(self):
        from matplotlib.collections import LineCollection
        from matplotlib.patches import FancyArrowPatch

        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.93, wspace=0.04)
        ax, hx = self.ax, self.hax = self.fig.subplots(1, 2)
        for a, label in ((ax, "curve"), (hx, "hodograph")):
            _geometry_axes(a)
            self._add_grid(a, label)
        A, pal = self.artists, _plotting.PALETTE
        A["comb"] = ax.add_collection(LineCollection([], **_plotting.style("comb")))
        A["comb_envelope"], = ax.plot([], [], **_plotting.style("comb_envelope"))
        A["curve"], = ax.plot([], [], **_plotting.style("curve"))
        self._polygon_artist(ax)
        A["point"], = ax.plot([], [], **_plotting.style("point"))
        # arrows as bare arrow patches: an annotation's arrow is also clipped against the box of
        # its (empty) text at every draw, twice the cost
        arrow = dict(arrowstyle="-|>", mutation_scale=10, color=pal["vermillion"], lw=2, shrinkA=0, shrinkB=0, zorder=7)
        A["tangent"] = ax.add_patch(FancyArrowPatch((0, 0), (0, 0), **arrow))
        A["hodograph"], = hx.plot([], [], **_plotting.style("curve"))
        A["hodograph_polygon"], = hx.plot([], [], **_plotting.style("polygon"))
        A["origin"], = hx.plot([0], [0], marker="+", ms=14, color="black", ls="")
        A["hodograph_point"], = hx.plot([], [], **_plotting.style("point"))
        A["velocity"] = hx.add_patch(FancyArrowPatch((0, 0), (0, 0), **arrow))
        self._set_legend([("curve / hodograph", pal["blue"], False), ("control polygons (drag left)", pal["grey"], True),
                          ("tangent C'(t)/n and C'(t)", pal["vermillion"], False),
                          ("curvature comb", pal["purple"], False)])
        self._slider("t", 0.0, 1.0, 0.01, "t", cls="explorer-main-slider")
        self._play()
        self._checkbox("comb", "curvature comb")
        import ipywidgets as W

        cs = W.FloatLogSlider(value=1.0, base=10, min=-1, max=1, step=0.05, description="comb size",
                              layout=W.Layout(width="300px"))
        cs.observe(lambda ch: None if _within_half_step(self._state["comb_scale"], ch["new"], cs.step, log=True)
                   else self._from_control(comb_scale=float(ch["new"])), "value")
        self.controls["comb_scale"] = cs
        self._checkbox("snap", "snap to grid")

    def _control_rows(self):
        c = self.controls
        return [[c["t"], c["play"], self.reset_button], [c["comb"], c["comb_scale"], c["snap"]]]

    def _views(self):
        d = self._derived
        H = d["hodograph_points"]
        hodo = [d["hodograph"], np.zeros((1, 2))] + ([to_float(H)] if H is not None else [])
        return [(self.ax, [to_float(self._state["points"]), d["samples"]]), (self.hax, hodo)]

    def _after_change(self, changed):
        self._refit(changed, ("points", "weights"))

    def _draw(self, changed):
        s, d, A = self._state, self._derived, self.artists
        P = to_float(s["points"])
        if {"points", "weights"} & changed:
            xy = d["samples"]
            A["curve"].set_data(xy[:, 0], xy[:, 1])
            A["polygon"].set_data(P[:, 0], P[:, 1])
            hv = d["hodograph"]
            A["hodograph"].set_data(hv[:, 0], hv[:, 1])
            H = d["hodograph_points"]
            if H is None:
                A["hodograph_polygon"].set_data([], [])
            else:
                Hf = to_float(H)
                A["hodograph_polygon"].set_data(Hf[:, 0], Hf[:, 1])
        feet, tips, _ = d["comb"]
        A["comb"].set_segments(np.stack([feet, tips], axis=1))
        A["comb_envelope"].set_data(tips[:, 0], tips[:, 1])
        A["comb"].set_visible(bool(s["comb"]))
        A["comb_envelope"].set_visible(bool(s["comb"]))
        pt, v = to_float(np.asarray(d["point"])), to_float(np.asarray(d["velocity"]))
        n = max(d["degree"], 1)
        A["point"].set_data([pt[0]], [pt[1]])
        A["tangent"].set_positions((pt[0], pt[1]), (pt[0] + v[0] / n, pt[1] + v[1] / n))
        A["hodograph_point"].set_data([v[0]], [v[1]])
        A["velocity"].set_positions((0.0, 0.0), (v[0], v[1]))
        exact = _is_exact_value(d["point"]) and _is_exact_value(d["velocity"])
        k = d["curvature"]
        if k is None:
            ktext = "undefined (C'(t) = 0)"
        elif _is_exact_value(k):
            ktext = f"{_text(k, True)} ≈ {float(k):.4g}" if not isinstance(k, sympy.Rational) else _text(k, True)
        else:
            ktext = f"{float(k):.4g}"
        kind = "rational" if s["weights"] is not None else "polynomial"
        self._show_readout((
            f"<div style='font-family:sans-serif;font-size:13px'>{kind} curve of degree {d['degree']}, "
            f"t = {_esc(_text(s['t']))}<br>C(t) = <b class='explorer-point'>{_esc(_text(d['point'], exact))}</b>"
            f"{_esc(_approx(d['point'], exact))}"
            f"<br>C'(t) = <b>{_esc(_text(d['velocity'], exact))}</b> (drawn as C'(t)/{n} on the curve)"
            f"<br>κ(t) = {_esc(ktext)}</div>"
        ))

    def _sync_controls(self):
        c, s = self.controls, self._state
        c["t"].value = float(s["t"])
        c["comb"].value = s["comb"]
        c["comb_scale"].value = s["comb_scale"]
        c["snap"].value = s["snap"]
        self._sync_play()

    def _play_to(self, f):
        self._from_control(t=_decimal(f, 0.01))

    def _play_fraction(self):
        return float(self._state["t"])

    def _handles(self):
        return [("points", self.ax, to_float(self._state["points"]), False)]

    def _drag_to(self, name, index, x, y):
        self.update(points=self._moved_points(self._state["points"], index, x, y))


def derivative_explorer(points=None, weights=None, t=0.3):
    r"""Explore the first derivative: tangent vector :math:`C'(t)`, hodograph and curvature comb.

    Left: the curve, its draggable control polygon, the tangent vector at t (drawn as
    :math:`C'(t)/n`) and the curvature comb (:func:`course_lib.plotting.curvature_comb`, teeth of
    length proportional to :math:`|\kappa|`). Right: the hodograph, the curve of the derivative
    :math:`C'(t)`, with the vector from the origin to :math:`C'(t)`; for a polynomial curve its
    control points :math:`n(b_{i+1} - b_i)` (:func:`course_lib.bezier.hodograph`, Notes §2.5
    figure 2.13, Bensid théorème 2.1). With ``weights`` the curve is rational and the derivative
    comes from :func:`course_lib.rational.rational_derivatives` (Bensid théorème 3.1); its
    hodograph is not a Bézier curve of degree n - 1, so only its curve is drawn. The readout prints
    :math:`C(t)` and :math:`C'(t)`, exactly for exact input, and :math:`\kappa(t)` as a decimal
    (:func:`course_lib.bezier.curvature`, :func:`course_lib.rational.rational_curvature` on the float
    points: the exact value is a square root that is slow to simplify at every frame; call those
    functions with exact input to get it).

    Parameters
    ----------
    points : sequence of at least 2 planar points, optional
        Default: the cubic of Bensid exemple 2.3.
    weights : sequence of positive numbers, optional
    t : number in [0, 1], default 0.3 (the parameter of Notes figure 2.13)

    Returns
    -------
    DerivativeExplorer
        State entries ``points``, ``weights``, ``t``, ``comb``, ``comb_scale``, ``snap``;
        ``state()`` adds ``point``, ``velocity``, ``curvature`` and ``hodograph_points``.

    Raises
    ------
    TypeError, ValueError
        Bad points, weights or t.

    Examples
    --------
    >>> e = derivative_explorer(t=Q("1/2"))
    >>> fmt(e.state()["velocity"])
    '(21/2, 3)'
    """
    return DerivativeExplorer(points, weights, t)


# ----------------------------------------------------------------------------------------------
# 5. weights of a rational Bézier curve
# ----------------------------------------------------------------------------------------------


class WeightsExplorer(_PointsMixin, Explorer):
    """Weights of a rational Bézier curve (see :func:`weights_explorer`)."""

    kind = "weights"
    title = "Weights of a rational Bézier curve"
    min_points = 2

    def __init__(self, points=None, weights=None):
        if points is None and weights is None:
            points, weights = BENSID_3_2
        P = _planar(points, min_points=2)
        if weights is None:
            weights = [1] * len(P)
        self._snap = self._snap_for(P)
        super().__init__(dict(points=P, weights=weights, snap=is_exact_array(P)))

    def _normalize(self, name, value, state):
        if name == "weights":
            return as_weights(value, len(_planar(state["points"], min_points=2)), rule="positive")
        return self._normalize_common(name, value, state)

    def _adjust(self, state, changed):
        if len(state["weights"]) != len(state["points"]):
            raise ValueError(
                f"weights must have one weight per control point: expected {len(state['points'])}, got {len(state['weights'])}."
            )
        return state

    def _compute(self, state, changed):
        P, w = state["points"], state["weights"]
        d = {"samples": _plotting.rational_samples(P, w, CURVE_SAMPLES)[1]}
        d["shoulder"] = _rational.rational_de_casteljau(P, w, sympy.Rational(1, 2))
        if len(P) == 3:
            d["conic"] = _rational.conic_type(w)
            d["shape_factor"] = _rational.shape_factor(w)
        else:
            d["conic"] = None
            d["shape_factor"] = None
        return d

    def _public(self, d):
        return {"conic": d["conic"], "shoulder": d["shoulder"], "shape_factor": d["shape_factor"]}

    def _build(self):
        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        _geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, _plotting.PALETTE
        phi = np.linspace(0, 2 * np.pi, 241)
        A["unit_circle"], = ax.plot(np.cos(phi), np.sin(phi), **_plotting.style("reference"))
        A["curve"], = ax.plot([], [], **_plotting.style("curve"))
        self._polygon_artist(ax)
        A["shoulder"], = ax.plot([], [], **_plotting.style("point", ms=7))
        self._set_legend([("rational curve", pal["blue"], False), ("control polygon (drag)", pal["grey"], True),
                          ("unit circle", pal["grey"], True), ("C(1/2)", pal["vermillion"], False)])
        import ipywidgets as W

        self.weight_box = W.VBox([])
        self._weight_sliders = []
        self._rebuild_weight_sliders()
        self._play(steps=100, interval=33)
        self.presets = {}
        for label in ("circle", "Bensid 3.2", "parabola", "hyperbola"):
            b = W.Button(description=label, layout=W.Layout(width="auto"))
            b.add_class(f"explorer-preset-{label.split()[0].lower()}")
            b.on_click(lambda _b, label=label: self.preset(label))
            self.presets[label] = b
        self._checkbox("snap", "snap to grid")

    def _rebuild_weight_sliders(self):
        import ipywidgets as W

        sliders = []
        for i in range(len(self._state["weights"])):
            s = W.FloatLogSlider(value=1.0, base=10, min=-1, max=1, step=0.005, description=f"w{i}",
                                 readout_format=".3g", layout=W.Layout(width="340px"))
            s.observe(lambda ch, i=i: self._weight_moved(i, ch["new"]), "value")
            if i == min(1, len(self._state["weights"]) - 1):
                s.add_class("explorer-main-slider")
            sliders.append(s)
        self._weight_sliders = sliders
        self.controls["weights"] = sliders
        self.weight_box.children = sliders

    def _weight_moved(self, i, value):
        if self._quiet:
            return
        w = self._state["weights"]
        if _within_half_step(w[i], value, self._weight_sliders[i].step, log=True):
            return  # the front end rounding the weight to the slider grid
        new = to_float(w).copy()
        new[i] = float(value)
        self._from_control(weights=new)

    def preset(self, name):
        """Load a preset: "circle" (weights 1, √2/2, 1), "Bensid 3.2" (1, 1, 2), "parabola", "hyperbola"."""
        pts = [[1, 0], [1, 1], [0, 1]]
        weights = {
            "circle": [1, sympy.sqrt(2) / 2, 1],
            "Bensid 3.2": [1, 1, 2],
            "parabola": [1, 1, 1],
            "hyperbola": [1, 2, 1],
        }
        if name not in weights:
            raise ValueError(f"preset must be one of {sorted(weights)}; got {name!r}.")
        self.update(points=Q(pts), weights=weights[name])
        return self

    def _control_rows(self):
        c = self.controls
        return [[self.weight_box, _vbox(c["play"], self.reset_button)], list(self.presets.values()) + [c["snap"]]]

    def _views(self):
        return [(self.ax, [to_float(self._state["points"]), self._derived["samples"]])]

    def _after_change(self, changed):
        if "weights" in changed and hasattr(self, "weight_box") and len(self._weight_sliders) != len(self._state["weights"]):
            self._rebuild_weight_sliders()
        self._refit(changed)

    def _draw(self, changed):
        s, d, A = self._state, self._derived, self.artists
        P = to_float(s["points"])
        xy = d["samples"]
        A["curve"].set_data(xy[:, 0], xy[:, 1])
        A["polygon"].set_data(P[:, 0], P[:, 1])
        sh = to_float(d["shoulder"])
        A["shoulder"].set_data([sh[0]], [sh[1]])
        w = s["weights"]
        exact = is_exact_array(w)
        rows = [[f"w<sub>{i}</sub>", _esc(_text(v, exact))] for i, v in enumerate(w)]
        conic = "" if d["conic"] is None else (
            f"<br>conic: <b class='explorer-conic'>{_esc(d['conic'])}</b> "
            f"(w<sub>0</sub>w<sub>2</sub>/w<sub>1</sub><sup>2</sup> = {_esc(_text(d['shape_factor']))})"
        )
        self._show_readout((
            f"<div style='font-family:sans-serif'>C(1/2) = <b class='explorer-point'>"
            f"{_esc(_text(d['shoulder'], _is_exact_value(d['shoulder'])))}</b>{conic}<br>"
            f"{self._points_readout(s['points'])}</div>" + _table(rows, caption="weights")
        ))

    def _sync_controls(self):
        for slider, v in zip(self._weight_sliders, self._state["weights"]):
            slider.value = min(max(float(v), 0.1), 10.0)
        self.controls["snap"].value = self._state["snap"]
        self._sync_play()

    def _play_index(self):
        return min(1, len(self._state["weights"]) - 1)

    def _play_to(self, f):
        w = to_float(self._state["weights"]).copy()
        w[self._play_index()] = round(10 ** (-1 + 2 * f), 4)
        self._from_control(weights=w)

    def _play_fraction(self):
        v = float(self._state["weights"][self._play_index()])
        return (math.log10(v) + 1) / 2

    def _handles(self):
        return [("points", self.ax, to_float(self._state["points"]), False)]

    def _drag_to(self, name, index, x, y):
        self.update(points=self._moved_points(self._state["points"], index, x, y))


def _vbox(*children):
    import ipywidgets as W

    return W.VBox(list(children))


def weights_explorer(points=None, weights=None):
    r"""Explore the weights of a rational Bézier curve :math:`\sum w_i b_i B_i^n / \sum w_i B_i^n`.

    One slider per weight (logarithmic, 0.1 to 10), draggable control points, the point
    :math:`C(1/2)` and, for a quadratic, the type of the conic (:func:`course_lib.rational.conic_type`
    with the shape factor :math:`w_0 w_2 / w_1^2`, Notes §2.8 and §2.11). Presets: the quarter
    circle with weights :math:`1, \sqrt2/2, 1` (exact), the quarter circle of Bensid exemple 3.2
    (weights 1, 1, 2), a parabola and a hyperbola. The play button sweeps the weight :math:`w_1`.

    Parameters
    ----------
    points : sequence of at least 2 planar points, optional
        Default: Bensid exemple 3.2, (1, 0), (1, 1), (0, 1) with weights 1, 1, 2.
    weights : sequence of positive numbers, optional
        Default: all 1 (when points are given).

    Returns
    -------
    WeightsExplorer
        State entries ``points``, ``weights``, ``snap``; ``state()`` adds ``conic``,
        ``shape_factor`` and ``shoulder`` (:math:`C(1/2)`); ``preset(name)`` loads a preset.

    Raises
    ------
    TypeError, ValueError
        Bad points or weights (one positive weight per point).

    Examples
    --------
    >>> e = weights_explorer()
    >>> e.state()["conic"], fmt(e.state()["shoulder"])
    ('ellipse', '(3/5, 4/5)')
    >>> fmt(e.preset("circle").state()["shoulder"])
    '(sqrt(2)/2, sqrt(2)/2)'
    """
    return WeightsExplorer(points, weights)


# ----------------------------------------------------------------------------------------------
# 6. B-spline basis functions
# ----------------------------------------------------------------------------------------------


SUPPORT_ALPHA = _plotting.style("support")["alpha"]  # the support band: the palette's yellow at this opacity
DOMAIN_ALPHA = 0.08  # the domain band: sky blue at this opacity


def _shading_bands(support, domain):
    """The bands of the basis explorer's shading: the support ``(a, b)`` of the selected function
    and the domain ``(c, d)`` (or None) cut where they overlap, as ``(x0, x1, what)`` sorted by
    ``x0``, ``what`` in {"support", "domain", "both"}; empty bands are left out.

    >>> _shading_bands((2, 7), (4, 9))
    [(2, 4, 'support'), (4, 7, 'both'), (7, 9, 'domain')]
    >>> _shading_bands((1, 2), None)
    [(1, 2, 'support')]
    """
    spans = {"support": support} if domain is None else {"support": support, "domain": domain}
    for name, (lo, hi) in spans.items():
        if not lo <= hi:
            raise ValueError(f"A band must satisfy x0 <= x1; got the {name} ({lo}, {hi}).")
    cuts = sorted({x for span in spans.values() for x in span})
    out = []
    for x0, x1 in zip(cuts, cuts[1:]):
        mid = (x0 + x1) / 2
        inside = {name for name, (lo, hi) in spans.items() if lo <= mid <= hi}
        if inside:
            out.append((x0, x1, "both" if len(inside) == 2 else inside.pop()))
    return out


def _shading_colours(background):
    """Opaque RGB colours of the three kinds of band: what the support (yellow, ``SUPPORT_ALPHA``)
    and the domain (sky, ``DOMAIN_ALPHA``) give composited over ``background`` with the "over"
    operator, c = alpha * colour + (1 - alpha) * under, the domain above the support where both are."""
    from matplotlib.colors import to_rgb

    pal = _plotting.PALETTE
    under = np.array(to_rgb(background))
    sky, yellow = np.array(to_rgb(pal["sky"])), np.array(to_rgb(pal["yellow"]))
    support = SUPPORT_ALPHA * yellow + (1 - SUPPORT_ALPHA) * under
    return {"domain": tuple(DOMAIN_ALPHA * sky + (1 - DOMAIN_ALPHA) * under), "support": tuple(support),
            "both": tuple(DOMAIN_ALPHA * sky + (1 - DOMAIN_ALPHA) * support)}


class BasisExplorer(Explorer):
    """B-spline basis functions of an editable knot vector (see :func:`basis_explorer`)."""

    kind = "basis"
    title = "B-spline basis functions"
    figsize = (6.0, 4.0)
    max_degree = 5

    def __init__(self, knots=None, degree=2, selected=0):
        U = _bspline.validate_knots(BENSID_4_1_KNOTS if knots is None else knots)
        F = to_float(U)
        self._snap = _snap_step(float(F[-1] - F[0]) or 1.0)
        super().__init__(dict(knots=U, degree=degree, selected=selected, t=U[0] + (U[-1] - U[0]) / 2,
                              knot=0, snap=is_exact_array(U)))

    def _normalize(self, name, value, state):
        if name == "knots":
            if isinstance(value, str):
                return parse_knots(value)
            return _bspline.validate_knots(value)
        if name == "degree":
            d = as_count(value, "degree")
            if d > self.max_degree:
                raise ValueError(f"degree must be at most {self.max_degree} in this explorer; got {d}.")
            return d
        if name in ("selected", "knot"):
            return as_count(value, name)
        if name == "t":
            return _param(value, "t")
        if name == "snap":
            return _bool(value, "snap")
        raise KeyError(name)

    def _adjust(self, state, changed):
        U, d = state["knots"], state["degree"]
        count = len(U) - d - 1
        if count < 1:
            raise ValueError(
                f"A knot vector for degree {d} needs at least degree + 2 = {d + 2} knots (one basis function); "
                f"got {len(U)} knots."
            )
        if state["selected"] > count - 1:
            if "selected" in changed:
                raise ValueError(f"selected must be the index of a basis function, 0..{count - 1}; got {state['selected']}.")
            state["selected"] = count - 1
        if state["knot"] > len(U) - 1:
            if "knot" in changed:
                raise ValueError(f"knot must be an index 0..{len(U) - 1}; got {state['knot']}.")
            state["knot"] = len(U) - 1
        lo, hi = U[0], U[-1]
        if state["t"] < lo or state["t"] > hi:
            if "t" in changed:
                raise ValueError(f"t must lie in [t_0, t_m] = [{_text(lo)}, {_text(hi)}]; got {_text(state['t'])}.")
            state["t"] = min(max(state["t"], lo), hi)
        return state

    def _compute(self, state, changed):
        U, dgr, t = state["knots"], state["degree"], state["t"]
        d = {}
        if {"knots", "degree"} & changed or not self._derived:
            d["ts"], d["values"] = _plotting.basis_samples(dgr, U, 300)
            d["marks"] = _plotting.knot_marker_positions(U)
            try:
                d["domain"] = _bspline.domain(U, dgr)
            except ValueError:
                d["domain"] = None
        else:
            for k in ("ts", "values", "marks", "domain"):
                d[k] = self._derived[k]
        d["at_t"] = _bspline.basis_all(dgr, U, t)
        return d

    def _public(self, d):
        return {"values_at_t": d["at_t"], "domain": d["domain"]}

    def _build(self):
        from matplotlib.collections import LineCollection, PolyCollection

        # Only the knot axis has labels (the knot values), drawn by _label_knots with their own ticks:
        # matplotlib's tick machinery (locator, formatter, label boxes of every axes sharing x)
        # tripled the time of a frame.
        self.fig.subplots_adjust(0.02, 0.08, 0.98, 0.99, hspace=0.02)
        gs = self.fig.add_gridspec(2, 1, height_ratios=(4, 1))
        ax = self.ax = self.fig.add_subplot(gs[0])
        kx = self.kax = self.fig.add_subplot(gs[1], sharex=ax)
        ax.set_axis_off()
        ax.set_ylim(-0.04, 1.1)
        kx.xaxis.set_visible(False)
        kx.yaxis.set_visible(False)
        for side in ("left", "right", "top"):
            kx.spines[side].set_visible(False)
        self.knot_labels = []  # (x, text) of each label under the knot axis
        self._label_paths = {}
        A, pal = self.artists, _plotting.PALETTE
        A["zero"] = ax.axhline(0, **_plotting.style("grid"))
        A["one"] = ax.axhline(1, **_plotting.style("grid"))
        # The support of the selected function and the domain, as opaque bands under everything
        # (see _shading_bands): translucent rectangles over the whole height cost 1.2 ms each a frame.
        A["shading"] = ax.add_collection(PolyCollection([], linewidths=0, zorder=-1,
                                                        transform=ax.get_xaxis_transform()))
        self.shading = []  # (x0, x1, what) of each band drawn, what in {"support", "domain", "both"}
        # the bands' colours over what shows under them: the figure's background (the axes have none)
        self._shading_colours = _shading_colours(ax.get_facecolor() if ax.axison else self.fig.get_facecolor())
        A["basis"] = ax.add_collection(LineCollection([], lw=1.6, zorder=3))
        A["selected"], = ax.plot([], [], color=pal["vermillion"], lw=3.2, zorder=4)
        A["sum"], = ax.plot([], [], **_plotting.style("sum"))
        A["cursor"] = ax.axvline(0, color=pal["grey"], lw=1, ls=":")
        A["cursor_points"], = ax.plot([], [], ls="", marker="o", ms=np.sqrt(26), mew=0, color=pal["black"],
                                      zorder=6)  # a line's markers: see SubdivisionExplorer._build
        A["knot_ticks"] = kx.add_collection(LineCollection([], colors=pal["black"], lw=0.8,
                                                           transform=kx.get_xaxis_transform()))
        # the labels as glyph outlines, one collection for all: a text artist is rasterized by
        # FreeType at every draw (0.7 ms each, a third of a dragged frame with seven knots)
        from matplotlib.collections import PathCollection
        from matplotlib.transforms import Affine2D

        A["knot_labels"] = kx.add_collection(PathCollection(
            [], facecolors=pal["black"], linewidths=0, transform=Affine2D().scale(self.fig.dpi / 72),
            offsets=np.zeros((0, 2)), offset_transform=kx.get_xaxis_transform(), clip_on=False))
        A["knots"], = kx.plot([], [], **_plotting.style("knot"))
        A["knot_selected"], = kx.plot([], [], marker="o", ms=14, mfc="none", mec=pal["vermillion"], mew=2, ls="")
        self._set_legend([("N_i,d", pal["blue"], False), ("selected N_i,d", pal["vermillion"], False),
                          ("sum", pal["black"], True), ("support of the selected one", pal["yellow"], False)])
        import ipywidgets as W

        U = self._state["knots"]
        self._slider("t", float(U[0]), float(U[-1]), self._t_step(), "t", cls="explorer-main-slider")
        self._play()
        self._int_slider("degree", 0, self.max_degree, "degree")
        self._int_slider("selected", 0, len(U) - 2, "N_i: i =")
        self._int_slider("knot", 0, len(U) - 1, "knot j =")
        self.knot_text = W.Text(value=self._knot_text(U), description="knots", continuous_update=False,
                                layout=W.Layout(width="420px"))
        self.knot_text.add_class("explorer-knot-text")
        self.knot_text.observe(lambda ch: self._from_control(_resync=False, knots=ch["new"]), "value")
        self.controls["knots"] = self.knot_text
        self.buttons = {}
        for label, action, tip in (("duplicate t_j", self.duplicate_knot, "raise the multiplicity of knot j"),
                                   ("remove t_j", self.remove_knot, "remove knot j"),
                                   ("insert t", self.add_knot, "add a knot at the cursor t")):
            b = W.Button(description=label, tooltip=tip, layout=W.Layout(width="auto"))
            b.on_click(lambda _b, action=action: self._button(action))
            self.buttons[label] = b
        self._checkbox("snap", "snap to grid")

    def _t_step(self):
        U = to_float(self._state["knots"])
        return _plotting.nice_step(float(U[-1] - U[0]) or 1.0, 200)

    @staticmethod
    def _knot_text(U):
        return ", ".join(_text(u) for u in U)

    def _button(self, action):
        try:
            action()
        except (TypeError, ValueError) as err:
            self._show_error(err)
            self._sync()

    def duplicate_knot(self, j=None):
        """Insert a copy of knot j (raises its multiplicity by one)."""
        U = list(self._state["knots"])
        j = self._state["knot"] if j is None else as_count(j, "j")
        if j >= len(U):
            raise ValueError(f"j must be a knot index 0..{len(U) - 1}; got {j}.")
        U.insert(j, U[j])
        return self.update(knots=U)

    def remove_knot(self, j=None):
        """Remove knot j."""
        U = list(self._state["knots"])
        j = self._state["knot"] if j is None else as_count(j, "j")
        if j >= len(U):
            raise ValueError(f"j must be a knot index 0..{len(U) - 1}; got {j}.")
        del U[j]
        return self.update(knots=U)

    def add_knot(self, value=None):
        """Add a knot at ``value`` (default: the cursor t), keeping the order."""
        v = self._state["t"] if value is None else as_scalar(value, "value")
        U = list(self._state["knots"])
        k = sum(1 for u in U if u <= v)
        U.insert(k, v)
        return self.update(knots=U, knot=k)

    def _control_rows(self):
        c = self.controls
        return [[c["t"], c["play"], self.reset_button], [c["degree"], c["selected"]],
                [c["knot"], *self.buttons.values(), c["snap"]], [self.knot_text]]

    def _after_change(self, changed):
        if "knots" in changed and self._drag is None:
            self._fit_views()

    def _fit_views(self):
        U = to_float(self._state["knots"])
        span = float(U[-1] - U[0]) or 1.0
        self.ax.set_xlim(U[0] - 0.03 * span, U[-1] + 0.03 * span)
        self.kax.set_ylim(-0.8, self.max_degree + 1.5)
        self._label_knots()

    def _label_knots(self):
        """Tick and label each distinct knot under the knot axis."""
        values = sorted(set(self._state["knots"]), key=float)
        xs = [float(v) for v in values]
        self.artists["knot_ticks"].set_segments([[(x, 0.0), (x, -0.06)] for x in xs])
        self.knot_labels = [(x, _text(v)) for x, v in zip(xs, values)]
        self.artists["knot_labels"].set_paths([self._label_path(text) for _x, text in self.knot_labels])
        self.artists["knot_labels"].set_offsets(np.array([(x, -0.1) for x in xs]).reshape(-1, 2))

    def _label_path(self, text, size=8):
        """The outline of ``text`` at ``size`` points, in points, centred on x = 0 with its top at y = -2
        (the tick ends just above)."""
        path = self._label_paths.get(text)
        if path is None:
            if len(self._label_paths) >= 256:  # a drag without snapping makes new labels all the time
                self._label_paths.clear()
            from matplotlib.font_manager import FontProperties
            from matplotlib.path import Path
            from matplotlib.textpath import TextPath

            outline = TextPath((0, 0), text, size=size, prop=FontProperties(size=size))
            v = outline.vertices
            if len(v):
                lo, hi = v.min(axis=0), v.max(axis=0)
                v = v - [(lo[0] + hi[0]) / 2, hi[1] + 2]
            path = self._label_paths[text] = Path(v, outline.codes)
        return path

    def _draw(self, changed):
        s, d, A = self._state, self._derived, self.artists
        U = s["knots"]
        Uf = to_float(U)
        dgr, i = s["degree"], s["selected"]
        ts, N = d["ts"], d["values"]
        if {"knots", "degree"} & changed:
            A["basis"].set_segments([np.column_stack([ts, N[:, k]]) for k in range(N.shape[1])])
            A["basis"].set_color([_plotting._BASIS_COLORS[k % len(_plotting._BASIS_COLORS)] for k in range(N.shape[1])])
            A["sum"].set_data(ts, N.sum(axis=1))
            marks = d["marks"]
            A["knots"].set_data(marks[:, 0], marks[:, 1])
        A["selected"].set_data(ts, N[:, i])
        domain = None if d["domain"] is None else tuple(float(v) for v in d["domain"])
        self.shading = _shading_bands((float(Uf[i]), float(Uf[i + dgr + 1])), domain)
        colours = self._shading_colours
        A["shading"].set_verts([[(x0, 0), (x1, 0), (x1, 1), (x0, 1)] for x0, x1, _w in self.shading])
        A["shading"].set_facecolors([colours[w] for _x0, _x1, w in self.shading])
        j = s["knot"]
        A["knot_selected"].set_data([d["marks"][j, 0]], [d["marks"][j, 1]])
        t = float(s["t"])
        A["cursor"].set_xdata([t, t])
        vals = to_float(d["at_t"])
        nz = np.nonzero(vals)[0]
        A["cursor_points"].set_data(np.full(len(nz), t), vals[nz])
        exact = is_exact_array(d["at_t"])
        rows = [[f"N<sub>{k},{dgr}</sub>(t)", _esc(_text(v, exact))] for k, v in enumerate(d["at_t"]) if v != 0]
        total = sum(d["at_t"]) if len(d["at_t"]) else 0
        dom = "none (too few knots)" if d["domain"] is None else f"[{_text(d['domain'][0])}, {_text(d['domain'][1])}]"
        self._show_readout((
            f"<div style='font-family:sans-serif;font-size:13px'>knots <span class='explorer-knots'>"
            f"({_esc(self._knot_text(U))})</span>, degree {dgr}, {N.shape[1]} basis functions<br>"
            f"domain [t<sub>{dgr}</sub>, t<sub>{len(U) - 1 - dgr}</sub>] = {_esc(dom)}<br>"
            f"support of N<sub>{i},{dgr}</sub>: [t<sub>{i}</sub>, t<sub>{i + dgr + 1}</sub>) = "
            f"[{_esc(_text(U[i]))}, {_esc(_text(U[i + dgr + 1]))})<br>"
            f"at t = {_esc(_text(s['t']))}: sum = <b class='explorer-point'>{_esc(_text(total, exact))}</b></div>"
            + _table(rows)
        ))

    def _sync_controls(self):
        c, s = self.controls, self._state
        U = s["knots"]
        self._set_range(c["t"], float(U[0]), float(U[-1]))
        c["t"].step = self._t_step()
        c["t"].value = float(s["t"])
        c["degree"].value = s["degree"]
        c["selected"].max = max(len(U) - s["degree"] - 2, 0)
        c["selected"].value = s["selected"]
        c["knot"].max = len(U) - 1
        c["knot"].value = s["knot"]
        self.knot_text.value = self._knot_text(U)
        c["snap"].value = s["snap"]
        self._sync_play()

    def _play_to(self, f):
        U = self._state["knots"]
        lo, hi = float(U[0]), float(U[-1])
        self._from_control(t=_decimal(lo + f * (hi - lo), self._t_step()))

    def _play_fraction(self):
        U = to_float(self._state["knots"])
        span = float(U[-1] - U[0]) or 1.0
        return (float(self._state["t"]) - U[0]) / span

    def _handles(self):
        return [("knots", self.kax, self._derived["marks"], True)]

    def _drag_to(self, name, index, x, y):
        U = list(self._state["knots"])
        v = self._coordinate(x)
        if not (is_exact_array(self._state["knots"]) and isinstance(v, sympy.Basic)):
            U = [float(u) for u in U]
            v = float(v)
        lo = U[index - 1] if index > 0 else None
        hi = U[index + 1] if index + 1 < len(U) else None
        if lo is not None and v < lo:
            v = lo
        if hi is not None and v > hi:
            v = hi
        U[index] = v
        self.update(knots=U, knot=index)


def basis_explorer(knots=None, degree=2, selected=0):
    r"""Explore the B-spline basis functions :math:`N_{i,d}` of an editable knot vector.

    All basis functions (Cox–de Boor recursion, :func:`course_lib.plotting.basis_samples`) and their
    sum (1 on the domain :math:`[t_d, t_{m-d}]`, lightly shaded; Bensid §4.3.4) are drawn; the
    support :math:`[t_i, t_{i+d+1})` of the selected :math:`N_{i,d}` is highlighted (Bensid
    §4.3.1). Knots are markers on the knot axis below, stacked when repeated: drag them, or change
    the multiplicity of knot j with *duplicate* / *remove*, insert a knot at the cursor t, or type a
    whole knot vector (exact entries such as ``1/3`` or ``2.5``). Invalid input shows a message in the
    widget. The cursor t (slider and play button) prints the values :math:`N_{i,d}(t)`
    (:func:`course_lib.bspline.basis_all`), exactly for exact knots. Bensid exemple 4.1 (default).

    Parameters
    ----------
    knots : sequence of numbers, optional
        Default: (1, 2, 4, 5, 7, 9, 11) of Bensid exemple 4.1.
    degree : int in 0..5, default 2
    selected : int, default 0
        Index i of the highlighted basis function.

    Returns
    -------
    BasisExplorer
        State entries ``knots``, ``degree``, ``selected``, ``t``, ``knot``, ``snap``; ``state()``
        adds ``values_at_t`` and ``domain``.

    Raises
    ------
    TypeError, ValueError
        Bad knots, degree or index.

    Examples
    --------
    >>> e = basis_explorer()
    >>> e.update(t=6).state()["values_at_t"]
    array([0, 1/6, 17/24, 1/8], dtype=object)
    """
    return BasisExplorer(knots, degree, selected)


# ----------------------------------------------------------------------------------------------
# 7. de Boor
# ----------------------------------------------------------------------------------------------


def _default_spline(points, knots, degree, t, two, three):
    """Points, knots, degree, t of an explorer: the texts' examples by default."""
    d = as_count(degree, "degree")
    if points is None and knots is None:
        if d == 2:
            P, U, _, t0 = two
        elif d == 3:
            P, U, _, t0 = three
        else:
            P = [[0, 0], [1, 2], [3, 3], [4, 1], [6, 0], [7, 2], [8, 3]][: max(d + 1, 5)]
            while len(P) < d + 1:
                P.append([P[-1][0] + 1, (-1) ** len(P)])
            U = _bspline.clamped_knots(len(P), d)
            t0 = None
        U = Q(list(U))
        return P, U, d, (t0 if t is None else t)
    if points is None:
        raise TypeError("Give the control points together with the knots (or neither, for the default example).")
    P = _planar(points, min_points=d + 1)
    U = _bspline.clamped_knots(len(P), d) if knots is None else knots
    return P, U, d, t


class _SplineMixin(_PointsMixin):
    def _normalize_spline(self, name, value, state):
        if name == "knots":
            return _bspline.validate_knots(value)
        if name == "degree":
            return as_count(value, "degree")
        if name == "t" or name == "value":
            return _param(value, name)
        return self._normalize_common(name, value, state)

    def _check_counts(self, state):
        P, U, d = state["points"], state["knots"], state["degree"]
        _bspline.validate_knots(U, d, len(P))

    def _domain_slider_step(self):
        a, b = (float(v) for v in _bspline.domain(self._state["knots"], self._state["degree"]))
        return _plotting.nice_step(b - a, 200)


class DeBoorExplorer(_SplineMixin, Explorer):
    """The de Boor algorithm (see :func:`deboor_explorer`)."""

    kind = "deboor"
    title = "de Boor algorithm"

    def __init__(self, points=None, knots=None, degree=3, t=None):
        P, U, d, t = _default_spline(points, knots, degree, t, BENSID_5_1, BENSID_6_2)
        P = _planar(P)
        if t is None:
            a, b = _bspline.domain(U, d)
            t = a + (b - a) / 2
        self._snap = self._snap_for(P)
        super().__init__(dict(points=P, knots=U, degree=d, t=t, level=d, snap=is_exact_array(P)))

    def _normalize(self, name, value, state):
        if name == "level":
            return as_count(value, "level")
        return self._normalize_spline(name, value, state)

    def _adjust(self, state, changed):
        self._check_counts(state)
        if state["level"] > state["degree"]:
            if "level" in changed:
                raise ValueError(f"level must be between 0 and the degree {state['degree']}; got {state['level']}.")
            state["level"] = state["degree"]
        return state

    def _compute(self, state, changed):
        P, U, dg, t = state["points"], state["knots"], state["degree"], state["t"]
        d = {}
        if {"points", "knots", "degree"} & changed or not self._derived:
            d["ts"], d["samples"] = _plotting.bspline_samples(P, U, dg, CURVE_SAMPLES)
            a, b = _bspline.domain(U, dg)
            inner = sorted({float(k) for k in to_float(U) if float(a) <= float(k) <= float(b)})
            d["knot_points"] = _bspline.evaluate(to_float(P), to_float(U), dg, inner)
            d["float_data"] = (to_float(P), to_float(U))
        else:
            for k in ("ts", "samples", "knot_points", "float_data"):
                d[k] = self._derived[k]
        d["table"] = _bspline.de_boor_levels(P, U, dg, t)
        if is_exact_array(d["table"].point):
            d["float_table"] = _bspline.de_boor_levels(*d["float_data"], dg, float(t))
        else:
            d["float_table"] = d["table"]
        return d

    def _public(self, d):
        return {"point": d["table"].point, "table": d["table"], "span": d["table"].span}

    def _build(self):
        from matplotlib.collections import LineCollection

        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        _geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, _plotting.PALETTE
        A["curve"], = ax.plot([], [], **_plotting.style("curve"))
        A["knot_points"], = ax.plot([], [], ls="", marker="D", ms=5, color=pal["blue"], zorder=4)
        self._polygon_artist(ax)
        A["active"], = ax.plot([], [], color=pal["orange"], lw=3, alpha=0.6, zorder=4)
        A["levels"] = ax.add_collection(LineCollection([], lw=1.4, zorder=6))
        A["level_points"] = ax.scatter(np.zeros(0), np.zeros(0), s=28, zorder=7, edgecolors="black", linewidths=0.5)
        A["point"], = ax.plot([], [], **_plotting.style("point"))
        self._set_legend([("B-spline curve", pal["blue"], False), ("control polygon (drag)", pal["grey"], True),
                          ("active points b_r-d..b_r", pal["orange"], False), ("levels", pal["sky"], False),
                          ("B(t)", pal["vermillion"], False)])
        a, b = (float(v) for v in _bspline.domain(self._state["knots"], self._state["degree"]))
        self._slider("t", a, b, self._domain_slider_step(), "t", cls="explorer-main-slider")
        self._play()
        self._int_slider("level", 0, self._state["degree"], "step")
        self._checkbox("snap", "snap to grid")

    def _control_rows(self):
        c = self.controls
        return [[c["t"], c["play"], self.reset_button], [c["level"], c["snap"]]]

    def _views(self):
        return [(self.ax, [to_float(self._state["points"]), self._derived["samples"]])]

    def _after_change(self, changed):
        self._refit(changed, ("points", "knots", "degree"))

    def _draw(self, changed):
        s, d, A = self._state, self._derived, self.artists
        P = to_float(s["points"])
        tab = d["float_table"]
        if {"points", "knots", "degree"} & changed:
            xy = d["samples"]
            A["curve"].set_data(xy[:, 0], xy[:, 1])
            A["polygon"].set_data(P[:, 0], P[:, 1])
            K = d["knot_points"]
            A["knot_points"].set_data(K[:, 0], K[:, 1])
        polys = _plotting.de_boor_polylines(tab, s["level"])
        A["active"].set_data(polys[0][:, 0], polys[0][:, 1])
        shown = polys[1:]
        A["levels"].set_segments([p for p in shown if len(p) > 1])
        A["levels"].set_color([_plotting.level_color(j) for j, p in enumerate(shown, start=1) if len(p) > 1])
        inner = [(j, p) for j, p in enumerate(shown, start=1) if j < s["degree"]]
        A["level_points"].set_offsets(np.vstack([p for _, p in inner]) if inner else np.zeros((0, 2)))
        A["level_points"].set_facecolors([_plotting.level_color(j) for j, p in inner for _ in range(len(p))])
        if s["level"] == s["degree"]:
            pt = to_float(tab.point)
            A["point"].set_data([pt[0]], [pt[1]])
        else:
            A["point"].set_data([], [])
        self._show_readout(self._table_html(d["table"]))

    def _table_html(self, tab):
        s = self._state
        r, dg, U = tab.span, s["degree"], s["knots"]
        exact = is_exact_array(tab.point)
        cols = list(range(r - dg, r + 1))
        rows = []
        for j in range(dg + 1):
            cells = [f"j={j}"]
            for i in cols:
                if i not in tab.points[j]:
                    cells.append("")
                elif j > s["level"]:
                    cells.append("<span style='color:#bbb'>·</span>")
                else:
                    a = tab.alphas[j].get(i)
                    alpha = "" if a is None else f"α={_esc(_text(a, exact))}<br>"
                    cells.append(f"{alpha}{_esc(_text(tab.points[j][i], exact))}")
            rows.append(cells)
        head = (
            f"<div style='font-family:sans-serif;font-size:13px'>t = {_esc(_text(s['t']))} ∈ [t<sub>{r}</sub>, "
            f"t<sub>{r + 1}</sub>) = [{_esc(_text(U[r]))}, {_esc(_text(U[r + 1]))}), r = {r}<br>"
            f"B(t) = b<sub>{r}</sub><sup>{dg}</sup> = <b class='explorer-point'>{_esc(_text(tab.point, exact))}</b>"
            f"{_esc(_approx(tab.point, exact))}</div>"
        )
        return head + _table(rows, header=[""] + [f"i={i}" for i in cols],
                             caption="α<sub>i</sub><sup>j</sup> and b<sub>i</sub><sup>j</sup>")

    def _sync_controls(self):
        c, s = self.controls, self._state
        a, b = (float(v) for v in _bspline.domain(s["knots"], s["degree"]))
        self._set_range(c["t"], a, b)
        c["t"].step = self._domain_slider_step()
        c["t"].value = float(s["t"])
        c["level"].max = s["degree"]
        c["level"].value = s["level"]
        c["snap"].value = s["snap"]
        self._sync_play()

    def _play_to(self, f):
        a, b = (float(v) for v in _bspline.domain(self._state["knots"], self._state["degree"]))
        self._from_control(t=_decimal(a + f * (b - a), self._domain_slider_step()))

    def _play_fraction(self):
        a, b = (float(v) for v in _bspline.domain(self._state["knots"], self._state["degree"]))
        return (float(self._state["t"]) - a) / (b - a)

    def _handles(self):
        return [("points", self.ax, to_float(self._state["points"]), False)]

    def _drag_to(self, name, index, x, y):
        self.update(points=self._moved_points(self._state["points"], index, x, y))


def deboor_explorer(points=None, knots=None, degree=3, t=None):
    r"""Explore the de Boor algorithm :math:`b_i^j = (1 - \alpha_i^j) b_{i-1}^{j-1} + \alpha_i^j b_i^j`.

    A t slider over the domain :math:`[t_d, t_{m-d}]` with a play button; the active control points
    :math:`b_{r-d}, \dots, b_r` of the span :math:`[t_r, t_{r+1})` of t, the levels of the
    construction and the point :math:`B(t) = b_r^d`; the *step* slider reveals the levels one at a
    time, in sync with the table of :math:`\alpha_i^j = (t - t_i)/(t_{i+d-j+1} - t_i)` and
    :math:`b_i^j` printed beside the figure (:func:`course_lib.bspline.de_boor_levels`, exact for
    exact input). Bensid §5.5, exemple 5.3.

    Parameters
    ----------
    points : sequence of planar points, optional
    knots : sequence of numbers, optional
        Default: clamped uniform knots for the given points.
    degree : int, default 3
    t : number in the domain, optional
        Default: the middle of the domain, or the parameter of the example.

    Without points the example of the texts for the degree is used: degree 2, Bensid exemple 5.1 at
    :math:`t = 17/4` (exemple 5.3); degree 3, the cubic B-spline of Bensid exemple 6.2 (its control
    points and knots, without the weights) at :math:`t = 27/10`.

    Returns
    -------
    DeBoorExplorer
        State entries ``points``, ``knots``, ``degree``, ``t``, ``level``, ``snap``; ``state()`` adds
        ``point``, ``span`` and ``table`` (a :class:`course_lib.bspline.DeBoorTable`).

    Raises
    ------
    TypeError, ValueError
        Bad points, knots (count m + 1 = n + d + 2), degree, or t outside the domain.

    Examples
    --------
    >>> e = deboor_explorer(degree=2)
    >>> e.state()["span"], fmt(e.state()["point"])
    (2, '(-37/16, 2/3)')
    """
    return DeBoorExplorer(points, knots, degree, t)


# ----------------------------------------------------------------------------------------------
# 8. knot insertion
# ----------------------------------------------------------------------------------------------


class KnotInsertionExplorer(_SplineMixin, Explorer):
    """Boehm knot insertion (see :func:`knot_insertion_explorer`)."""

    kind = "insertion"
    title = "Knot insertion (Boehm)"

    def __init__(self, points=None, knots=None, degree=3, t=None):
        P, U, d, t = _default_spline(points, knots, degree, t, BENSID_5_4, BENSID_6_2)
        P = _planar(P)
        if t is None:
            a, b = _bspline.domain(U, d)
            t = a + (b - a) / 2
        self._snap = self._snap_for(P)
        super().__init__(dict(points=P, knots=U, degree=d, value=t, times=1, snap=is_exact_array(P)))

    def _normalize(self, name, value, state):
        if name == "times":
            return as_count(value, "times", minimum=1)
        return self._normalize_spline(name, value, state)

    def _adjust(self, state, changed):
        self._check_counts(state)
        return state

    def _compute(self, state, changed):
        P, U, dg, u = state["points"], state["knots"], state["degree"], state["value"]
        d = {}
        if {"points", "knots", "degree"} & changed or not self._derived:
            d["samples"] = _plotting.bspline_samples(P, U, dg, CURVE_SAMPLES)[1]
        else:
            d["samples"] = self._derived["samples"]
        p = _bspline.multiplicity(U, u)
        allowed = dg + 1 - p
        times = min(state["times"], allowed)
        d["multiplicity_before"] = p
        d["times_used"] = times
        newP, newU = _bspline.insert_knot(P, U, dg, u, times)
        d["new_points"], d["new_knots"] = newP, newU
        d["new_samples"] = _plotting.bspline_samples(newP, newU, dg, CURVE_SAMPLES)[1] if times else d["samples"]
        d["on_curve"] = _plotting.point_on_curve_index(newU, dg, u)
        d["point"] = _bspline.de_boor(P, U, dg, u)
        return d

    def _public(self, d):
        return {"new_points": d["new_points"], "new_knots": d["new_knots"], "on_curve": d["on_curve"],
                "times_used": d["times_used"], "point": d["point"]}

    def insert(self):
        """Make the previewed insertion permanent (the new polygon becomes the current one)."""
        d = self._derived
        return self.update(points=d["new_points"], knots=d["new_knots"])

    def _build(self):
        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        _geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, _plotting.PALETTE
        A["curve"], = ax.plot([], [], **_plotting.style("curve"))
        A["new_curve"], = ax.plot([], [], color=pal["green"], lw=1.2, ls="--", zorder=4)
        self._polygon_artist(ax)
        A["new_polygon"], = ax.plot([], [], **_plotting.style("new_polygon"))
        A["point"], = ax.plot([], [], **_plotting.style("point", ms=7, color=pal["black"]))
        A["on_curve"], = ax.plot([], [], **_plotting.style("highlight"))
        self._set_legend([("curve (before and after)", pal["blue"], False),
                          ("control polygon (drag)", pal["grey"], True),
                          ("polygon after insertion", pal["green"], False),
                          ("B(u)", pal["black"], False),
                          ("control point on the curve (star)", pal["vermillion"], False)])
        import ipywidgets as W

        a, b = (float(v) for v in _bspline.domain(self._state["knots"], self._state["degree"]))
        self._slider("value", a, b, self._domain_slider_step(), "knot u", cls="explorer-main-slider")
        self._play()
        times = W.BoundedIntText(value=1, min=1, max=self._state["degree"] + 1, description="times",
                                 layout=W.Layout(width="140px"))
        times.observe(lambda ch: self._from_control(times=int(ch["new"])), "value")
        self.controls["times"] = times
        btn = W.Button(description="insert", icon="plus", tooltip="make the insertion permanent",
                       layout=W.Layout(width="auto"))
        btn.add_class("explorer-insert")
        btn.on_click(lambda _b: self._button_insert())
        self.insert_button = btn
        self._checkbox("snap", "snap to grid")

    def _button_insert(self):
        try:
            self.insert()
        except (TypeError, ValueError) as err:
            self._show_error(err)

    def _control_rows(self):
        c = self.controls
        return [[c["value"], c["play"], self.reset_button], [c["times"], self.insert_button, c["snap"]]]

    def _views(self):
        return [(self.ax, [to_float(self._state["points"]), to_float(self._derived["new_points"]), self._derived["samples"]])]

    def _after_change(self, changed):
        self._refit(changed, ("points", "knots", "degree"))

    def _note(self):
        d = self._derived
        if d["times_used"] < self._state["times"]:
            return (f"<div style='color:#D55E00;font-family:sans-serif'>u already has multiplicity "
                    f"{d['multiplicity_before']}: it can be inserted at most {d['times_used']} more time(s) "
                    f"(multiplicity ≤ degree + 1).</div>")
        return ""

    def _draw(self, changed):
        s, d, A = self._state, self._derived, self.artists
        P = to_float(s["points"])
        if {"points", "knots", "degree"} & changed:
            xy = d["samples"]
            A["curve"].set_data(xy[:, 0], xy[:, 1])
            A["polygon"].set_data(P[:, 0], P[:, 1])
        nxy = d["new_samples"]
        A["new_curve"].set_data(nxy[:, 0], nxy[:, 1])
        NP = to_float(d["new_points"])
        A["new_polygon"].set_data(NP[:, 0], NP[:, 1])
        pt = to_float(d["point"])
        A["point"].set_data([pt[0]], [pt[1]])
        k = d["on_curve"]
        if k is not None:
            A["on_curve"].set_data([NP[k, 0]], [NP[k, 1]])
        else:
            A["on_curve"].set_data([], [])
        exact = is_exact_array(d["new_points"])
        old_rows = {tuple(row) for row in np.asarray(s["points"]).tolist()}
        items = []
        for i, p in enumerate(d["new_points"]):
            txt = _esc(_text(p, exact))
            if tuple(np.asarray(p).tolist()) not in old_rows:
                txt = f"<b>{txt}</b>"
            if i == k:
                txt = f"<span style='color:#D55E00'>{txt} ★</span>"
            items.append(f"b̂<sub>{i}</sub> = {txt}")
        U = d["new_knots"]
        p_after = d["multiplicity_before"] + d["times_used"]
        note = ""
        if k is not None:
            note = (f"<br><span class='explorer-on-curve' style='color:#D55E00'>u has multiplicity {p_after} ≥ d = "
                    f"{s['degree']}: b̂<sub>{k}</sub> = B(u) lies on the curve.</span>")
        self._show_readout((
            f"<div style='font-family:sans-serif;font-size:13px'>insert u = {_esc(_text(s['value']))}, "
            f"{d['times_used']} time(s); B(u) = <b class='explorer-point'>{_esc(_text(d['point'], exact))}</b>"
            f"{_esc(_approx(d['point'], exact))}{note}<br>"
            f"new knots ({_esc(', '.join(_text(v) for v in U))})</div>"
            "<div style='font-family:monospace;font-size:12px;max-height:260px;overflow:auto'>" + "<br>".join(items) + "</div>"
        ))

    def _sync_controls(self):
        c, s = self.controls, self._state
        a, b = (float(v) for v in _bspline.domain(s["knots"], s["degree"]))
        self._set_range(c["value"], a, b)
        c["value"].step = self._domain_slider_step()
        c["value"].value = float(s["value"])
        c["times"].max = s["degree"] + 1
        c["times"].value = s["times"]
        c["snap"].value = s["snap"]
        self._sync_play()

    def _play_to(self, f):
        a, b = (float(v) for v in _bspline.domain(self._state["knots"], self._state["degree"]))
        self._from_control(value=_decimal(a + f * (b - a), self._domain_slider_step()))

    def _play_fraction(self):
        a, b = (float(v) for v in _bspline.domain(self._state["knots"], self._state["degree"]))
        return (float(self._state["value"]) - a) / (b - a)

    def _handles(self):
        return [("points", self.ax, to_float(self._state["points"]), False)]

    def _drag_to(self, name, index, x, y):
        self.update(points=self._moved_points(self._state["points"], index, x, y))


def knot_insertion_explorer(points=None, knots=None, degree=3, t=None):
    r"""Explore knot insertion (Boehm): a new knot, one more control point, the same curve.

    The *knot u* slider (and play button) previews the insertion of u, ``times`` times
    (:func:`course_lib.bspline.insert_knot`): the old control polygon (dashed), the new one (green)
    and the curve before and after (drawn twice: they coincide). New control points are printed in
    bold. When u reaches multiplicity :math:`d` a control point lands on the curve
    (:func:`course_lib.plotting.point_on_curve_index`); it is starred. The *insert* button makes the
    insertion permanent so that knots can be inserted one after another; the multiplicity never
    exceeds :math:`d + 1`. Bensid théorème 5.1, exemple 5.4.

    Parameters
    ----------
    points : sequence of planar points, optional
    knots : sequence of numbers, optional
        Default: clamped uniform knots.
    degree : int, default 3
    t : number in the domain, optional
        The knot to insert (default: the middle of the domain, or the example's knot).

    Without points: degree 2 is Bensid exemple 5.4 (insert 2 into (0, 0, 0, 1, 3, 3, 3)); degree 3
    the cubic B-spline of Bensid exemple 6.2 (without its weights), inserting 27/10.

    Returns
    -------
    KnotInsertionExplorer
        State entries ``points``, ``knots``, ``degree``, ``value``, ``times``, ``snap``;
        ``state()`` adds ``new_points``, ``new_knots``, ``on_curve``, ``times_used``, ``point``;
        ``insert()`` commits the insertion.

    Raises
    ------
    TypeError, ValueError
        Bad points, knots, degree, or u outside the domain.

    Examples
    --------
    >>> e = knot_insertion_explorer(degree=2)
    >>> print(fmt(e.state()["new_points"]))
    [(0, 0), (6, 12), (10, 12), (14, 8), (16, 4)]
    >>> e.update(times=2).state()["on_curve"]
    3
    """
    return KnotInsertionExplorer(points, knots, degree, t)


# ----------------------------------------------------------------------------------------------
# 9. NURBS circle
# ----------------------------------------------------------------------------------------------


class NurbsExplorer(_PointsMixin, Explorer):
    """Weights of the NURBS circle (see :func:`nurbs_explorer`)."""

    kind = "nurbs"
    title = "NURBS circle"

    def __init__(self, kind="seven"):
        P, w, U, d = _nurbs.circle(kind=kind)
        self._snap = self._snap_for(P)
        super().__init__(dict(kind=kind, points=P, weights=w, knots=U, degree=d, t=sympy.Rational(1, 8),
                              snap=True))

    def _normalize(self, name, value, state):
        if name == "kind":
            if value not in ("seven", "nine"):
                raise ValueError(f"kind must be 'seven' or 'nine'; got {value!r}.")
            return value
        if name == "weights":
            return as_weights(value, len(_planar(state["points"])), rule="positive")
        if name == "knots":
            return _bspline.validate_knots(value)
        if name == "degree":
            return as_count(value, "degree")
        if name == "t":
            return _param(value, "t")
        return self._normalize_common(name, value, state)

    def _adjust(self, state, changed):
        if "kind" in changed and not {"points", "weights", "knots"} & changed:
            P, w, U, d = _nurbs.circle(kind=state["kind"])
            state.update(points=P, weights=w, knots=U, degree=d)
        if len(state["weights"]) != len(state["points"]):
            raise ValueError(
                f"weights must have one weight per control point: expected {len(state['points'])}, got {len(state['weights'])}."
            )
        _bspline.validate_knots(state["knots"], state["degree"], len(state["points"]))
        return state

    def _compute(self, state, changed):
        P, w, U, dg, t = state["points"], state["weights"], state["knots"], state["degree"], state["t"]
        d = {"samples": _plotting.nurbs_samples(P, w, U, dg, CURVE_SAMPLES)[1]}
        d["point"] = _nurbs.de_boor(P, w, U, dg, t)
        return d

    def _public(self, d):
        return {"point": d["point"]}

    def _build(self):
        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        _geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, _plotting.PALETTE
        phi = np.linspace(0, 2 * np.pi, 241)
        A["unit_circle"], = ax.plot(np.cos(phi), np.sin(phi), **_plotting.style("reference", lw=1.6))
        A["curve"], = ax.plot([], [], **_plotting.style("curve"))
        self._polygon_artist(ax)
        A["point"], = ax.plot([], [], **_plotting.style("point"))
        self._set_legend([("NURBS curve", pal["blue"], False), ("control polygon (drag)", pal["grey"], True),
                          ("unit circle", pal["grey"], True), ("B(t)", pal["vermillion"], False)])
        import ipywidgets as W

        self.weight_box = W.VBox([])
        self._weight_sliders = []
        self._rebuild_weight_sliders()
        self._slider("t", 0.0, 1.0, 0.005, "t", cls="explorer-main-slider")
        self._play(steps=200)
        kind = W.Dropdown(options=[("7 points", "seven"), ("9 points", "nine")], value=self._state["kind"],
                          description="circle", layout=W.Layout(width="200px"))
        kind.observe(lambda ch: self._from_control(kind=ch["new"]), "value")
        self.controls["kind"] = kind
        self._checkbox("snap", "snap to grid")

    def _rebuild_weight_sliders(self):
        import ipywidgets as W

        sliders = []
        for i in range(len(self._state["weights"])):
            s = W.FloatSlider(value=1.0, min=0.05, max=3.0, step=0.01, description=f"w{i}", readout_format=".3f",
                              layout=W.Layout(width="300px"))
            s.observe(lambda ch, i=i: self._weight_moved(i, ch["new"]), "value")
            sliders.append(s)
        self._weight_sliders = sliders
        self.controls["weights"] = sliders
        self.weight_box.children = sliders

    def _weight_moved(self, i, value):
        if self._quiet:
            return
        w = self._state["weights"]
        if _within_half_step(w[i], value, self._weight_sliders[i].step):
            return  # the front end rounding the weight to the slider grid
        if is_exact_array(w):
            new = w.copy()
            new[i] = _decimal(value, 0.01)
        else:
            new = to_float(w).copy()
            new[i] = float(value)
        self._from_control(weights=new)

    def _control_rows(self):
        c = self.controls
        return [[c["t"], c["play"], self.reset_button], [c["kind"], c["snap"]], [self.weight_box]]

    def _views(self):
        return [(self.ax, [to_float(self._state["points"]), self._derived["samples"]])]

    def _after_change(self, changed):
        if len(self._weight_sliders) != len(self._state["weights"]):
            self._rebuild_weight_sliders()
        self._refit(changed, ("points", "kind"))

    def _draw(self, changed):
        s, d, A = self._state, self._derived, self.artists
        P = to_float(s["points"])
        xy = d["samples"]
        A["curve"].set_data(xy[:, 0], xy[:, 1])
        A["polygon"].set_data(P[:, 0], P[:, 1])
        pt = d["point"]
        ptf = to_float(pt)
        A["point"].set_data([ptf[0]], [ptf[1]])
        exact = is_exact_array(pt)
        if exact:
            radius2 = pt[0] ** 2 + pt[1] ** 2
            if not radius2.is_Rational:
                radius2 = sympy.radsimp(sympy.expand(radius2))
        else:
            radius2 = float(ptf @ ptf)
        wexact = is_exact_array(s["weights"])
        rows = [[f"w<sub>{i}</sub>", _esc(_text(v, wexact)), _esc(_text(p, is_exact_array(s['points'])))]
                for i, (v, p) in enumerate(zip(s["weights"], s["points"]))]
        self._show_readout((
            f"<div style='font-family:sans-serif;font-size:13px'>t = {_esc(_text(s['t']))}: "
            f"B(t) = <b class='explorer-point'>{_esc(_text(pt, exact))}</b>{_esc(_approx(pt, exact))}, "
            f"x² + y² = {_esc(_text(radius2, exact))}<br>"
            f"knots ({_esc(', '.join(_text(v) for v in s['knots']))}), degree {s['degree']}</div>"
            + _table(rows, header=["", "weight", "point"])
        ))

    def _sync_controls(self):
        c, s = self.controls, self._state
        for slider, v in zip(self._weight_sliders, s["weights"]):
            slider.value = min(max(float(v), slider.min), slider.max)
        c["t"].value = float(s["t"])
        c["kind"].value = s["kind"]
        c["snap"].value = s["snap"]
        self._sync_play()

    def _play_to(self, f):
        self._from_control(t=_decimal(f, 0.005))

    def _play_fraction(self):
        return float(self._state["t"])

    def _handles(self):
        return [("points", self.ax, to_float(self._state["points"]), False)]

    def _drag_to(self, name, index, x, y):
        self.update(points=self._moved_points(self._state["points"], index, x, y))


def nurbs_explorer(kind="seven"):
    r"""Explore the weights of the NURBS circle :math:`\sum w_i b_i N_{i,2} / \sum w_i N_{i,2}`.

    The exact circles of :func:`course_lib.nurbs.circle` (7 control points with weights
    :math:`1, \tfrac12, \tfrac12, 1, \dots`, or 9 with :math:`1, \tfrac{\sqrt2}{2}, 1, \dots`), one
    slider per weight, draggable control points and the unit circle for reference. The t slider and
    its play button move a point :math:`B(t)` (:func:`course_lib.nurbs.de_boor`) whose coordinates
    and :math:`x^2 + y^2` are printed, exactly for exact weights: 1 on the circle. Bensid
    définition 6.2, exemple 6.1.

    Parameters
    ----------
    kind : {"seven", "nine"}

    Returns
    -------
    NurbsExplorer
        State entries ``kind``, ``points``, ``weights``, ``knots``, ``degree``, ``t``, ``snap``;
        ``state()`` adds ``point``.

    Raises
    ------
    ValueError
        Unknown kind.

    Examples
    --------
    >>> e = nurbs_explorer()
    >>> fmt(e.state()["point"])
    '(4/5, 3/5)'
    """
    return NurbsExplorer(kind)
