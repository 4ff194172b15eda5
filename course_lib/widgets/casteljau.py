"""1. The de Casteljau explorer."""

from __future__ import annotations

import numpy as np

from .. import bezier, plotting
from .._validate import as_count, is_exact_array, to_float
from .base import CURVE_SAMPLES, PointsExplorer
from .canvas import geometry_axes
from .data import BENSID_2_2
from .markup import approx_text, esc, html_table, is_exact_value, value_text
from .values import as_bool, as_param, as_planar


class CasteljauExplorer(PointsExplorer):
    """The de Casteljau construction at t (see :func:`casteljau_explorer`)."""

    kind = "casteljau"
    title = "de Casteljau construction"
    played = "t"
    t_range = (-0.5, 1.5)

    def __init__(self, points=None, t=0.5):
        P = as_planar(BENSID_2_2 if points is None else points)
        self._snap = self._snap_for(P)
        super().__init__(
            {
                "points": P,
                "t": t,
                "level": len(P) - 1,
                "trace": False,
                "construction": True,
                "hull": False,
                "snap": is_exact_array(P),
            }
        )

    def _normalize(self, name, value, state):
        if name == "t":
            return as_param(value, "t")
        if name == "level":
            return as_count(value, "level")
        if name in ("trace", "construction", "hull"):
            return as_bool(value, name)
        return self._normalize_common(name, value, state)

    def _adjust(self, state, changed):
        n = len(state["points"]) - 1
        if "points" in changed and "level" not in changed:
            state["level"] = (
                n if state["level"] >= len(self._state["points"]) - 1 else min(state["level"], n)
            )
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
            d["samples"] = bezier.evaluate(to_float(P), ts)
            d["hull"] = plotting.hull_polygon(P) if len(P) >= 1 else None
            d["float_points"] = to_float(P)
        else:
            d.update({k: self._derived[k] for k in ("ts", "samples", "hull", "float_points")})
        levels = bezier.de_casteljau_levels(P, t)
        d["levels"] = levels
        d["point"] = levels[-1][0]
        d["exact"] = is_exact_array(levels[-1])
        d["float_levels"] = (
            bezier.de_casteljau_levels(d["float_points"], float(t)) if d["exact"] else levels
        )
        return d

    def _public(self, d):
        return {"point": d["point"], "levels": d["levels"]}

    def _build(self):
        from matplotlib.collections import LineCollection
        from matplotlib.patches import Polygon

        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        geometry_axes(ax)
        self._add_grid(ax)
        A = self.artists
        A["hull"] = ax.add_patch(Polygon(np.zeros((3, 2)), closed=True, **plotting.style("hull")))
        (A["extension"],) = ax.plot([], [], **plotting.style("curve_extension"))
        (A["curve"],) = ax.plot([], [], **plotting.style("curve"))
        (A["trace"],) = ax.plot([], [], **plotting.style("trace"))
        self._polygon_artist(ax)
        A["levels"] = ax.add_collection(LineCollection([], lw=1.4, zorder=6))
        A["level_points"] = ax.scatter(
            np.zeros(0), np.zeros(0), s=28, zorder=7, edgecolors="black", linewidths=0.5
        )
        (A["point"],) = ax.plot([], [], **plotting.style("point"))
        pal = plotting.PALETTE
        self._set_legend(
            [
                ("curve on [0, 1]", pal["blue"], False),
                ("extension", pal["blue"], True),
                ("control polygon (drag the points)", pal["grey"], True),
                ("construction levels", pal["sky"], False),
                ("C(t)", pal["vermillion"], False),
            ]
        )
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
        return [
            [c["t"], c["play"], self.reset_button],
            [c["level"], c["construction"], c["trace"], c["hull"], c["snap"]],
        ]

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
        polys = plotting.level_polylines(d["float_levels"], level) if s["construction"] else []
        segs = [p for p in polys if len(p) > 1]
        A["levels"].set_segments(segs)
        A["levels"].set_color(
            [plotting.level_color(r) for r, p in enumerate(polys, start=1) if len(p) > 1]
        )
        inner = [(r, p) for r, p in enumerate(polys, start=1) if r < n]
        offs = np.vstack([p for _, p in inner]) if inner else np.zeros((0, 2))
        A["level_points"].set_offsets(offs)
        A["level_points"].set_facecolors(
            [plotting.level_color(r) for r, p in inner for _ in range(len(p))]
        )
        pt = d["float_levels"][-1][0]
        if level == n:
            A["point"].set_data([pt[0]], [pt[1]])
        else:
            A["point"].set_data([], [])
        exact = d["exact"]
        rows = []
        for r, lv in enumerate(d["levels"][: level + 1]):
            rows.append([f"r={r}", " ".join(esc(value_text(p, exact)) for p in lv)])
        head = (
            "<div style='font-family:sans-serif'>t = "
            f"{esc(value_text(s['t'], is_exact_value(s['t'])))}<br>"
            "<b>C(t) = <span class='explorer-point'>"
            f"{esc(value_text(d['point'], exact))}</span></b>"
            f"{esc(approx_text(d['point'], exact))}"
            f"{'' if level == n else ' (shown at level ' + str(n) + ')'}</div>"
        )
        self._show_readout(head + html_table(rows, caption="levels b<sub>i</sub><sup>r</sup>(t)"))

    def _sync_controls(self):
        c, s = self.controls, self._state
        c["t"].value = min(max(float(s["t"]), c["t"].min), c["t"].max)
        c["level"].max = len(s["points"]) - 1
        c["level"].value = s["level"]
        for k in ("construction", "trace", "hull", "snap"):
            c[k].value = s[k]
        self._sync_play()


def casteljau_explorer(points=None, t=0.5):
    r"""Explore the de Casteljau algorithm :math:`b_i^r(t) = (1-t)b_i^{r-1}(t) +
    t\,b_{i+1}^{r-1}(t)`.

    A t slider (from -0.5 to 1.5, so that the extrapolation outside [0, 1] of Notes §2.2 can be
    seen) with a play button, a *level* slider that reveals the levels :math:`r = 1, \dots, n` one
    at a time, toggles for the construction lines, the trace of the curve from 0 to t and the
    convex hull, and draggable control points. The triangle of points is printed beside the figure,
    exactly for exact input. The values come from :func:`course_lib.bezier.de_casteljau_levels` and
    :func:`course_lib.bezier.evaluate`. Bensid §2.4, exemple 2.2 (the default cubic); Benítez §3.

    Parameters
    ----------
    points : sequence of planar points, optional
        Default: the cubic of Bensid exemple 2.2.
    t : number, default 0.5

    Returns
    -------
    CasteljauExplorer
        State entries: ``points``, ``t``, ``level``, ``trace``, ``construction``, ``hull``,
        ``snap``;
        ``state()`` adds ``point`` (:math:`C(t)`) and ``levels``.

    Raises
    ------
    TypeError, ValueError
        Bad points or t.

    Examples
    --------
    >>> from course_lib import Q, fmt
    >>> e = casteljau_explorer()
    >>> fmt(e.state()["point"])
    '(5/2, 3/8)'
    >>> fmt(e.update(t=Q("1/4")).state()["point"])
    '(7/4, -19/64)'
    """
    return CasteljauExplorer(points, t)
