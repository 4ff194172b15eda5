"""7. The de Boor explorer."""

from __future__ import annotations

import numpy as np

from .. import bspline, plotting
from .._validate import as_count, is_exact_array, to_float
from .base import CURVE_SAMPLES
from .canvas import geometry_axes
from .data import BENSID_5_1, BENSID_6_2
from .markup import approx_text, esc, html_table, value_text
from .splines import SplineExplorer, default_spline
from .values import as_planar


class DeBoorExplorer(SplineExplorer):
    """The de Boor algorithm (see :func:`deboor_explorer`)."""

    kind = "deboor"
    title = "de Boor algorithm"
    played = "t"

    def __init__(self, points=None, knots=None, degree=3, t=None):
        P, U, d, t = default_spline(points, knots, degree, t, BENSID_5_1, BENSID_6_2)
        P = as_planar(P)
        if t is None:
            a, b = bspline.domain(U, d)
            t = a + (b - a) / 2
        self._snap = self._snap_for(P)
        super().__init__(
            {"points": P, "knots": U, "degree": d, "t": t, "level": d, "snap": is_exact_array(P)}
        )

    def _normalize(self, name, value, state):
        if name == "level":
            return as_count(value, "level")
        return self._normalize_spline(name, value, state)

    def _adjust(self, state, changed):
        self._check_counts(state)
        if state["level"] > state["degree"]:
            if "level" in changed:
                raise ValueError(
                    "level must be between 0 and the degree "
                    f"{state['degree']}; got {state['level']}."
                )
            state["level"] = state["degree"]
        return state

    def _compute(self, state, changed):
        P, U, dg, t = state["points"], state["knots"], state["degree"], state["t"]
        d = {}
        if {"points", "knots", "degree"} & changed or not self._derived:
            d["ts"], d["samples"] = plotting.bspline_samples(P, U, dg, CURVE_SAMPLES)
            a, b = bspline.domain(U, dg)
            inner = sorted({float(k) for k in to_float(U) if float(a) <= float(k) <= float(b)})
            d["knot_points"] = bspline.evaluate(to_float(P), to_float(U), dg, inner)
            d["float_data"] = (to_float(P), to_float(U))
        else:
            for k in ("ts", "samples", "knot_points", "float_data"):
                d[k] = self._derived[k]
        d["table"] = bspline.de_boor_levels(P, U, dg, t)
        if is_exact_array(d["table"].point):
            d["float_table"] = bspline.de_boor_levels(*d["float_data"], dg, float(t))
        else:
            d["float_table"] = d["table"]
        return d

    def _public(self, d):
        return {"point": d["table"].point, "table": d["table"], "span": d["table"].span}

    def _build(self):
        from matplotlib.collections import LineCollection

        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, plotting.PALETTE
        (A["curve"],) = ax.plot([], [], **plotting.style("curve"))
        (A["knot_points"],) = ax.plot([], [], ls="", marker="D", ms=5, color=pal["blue"], zorder=4)
        self._polygon_artist(ax)
        (A["active"],) = ax.plot([], [], color=pal["orange"], lw=3, alpha=0.6, zorder=4)
        A["levels"] = ax.add_collection(LineCollection([], lw=1.4, zorder=6))
        A["level_points"] = ax.scatter(
            np.zeros(0), np.zeros(0), s=28, zorder=7, edgecolors="black", linewidths=0.5
        )
        (A["point"],) = ax.plot([], [], **plotting.style("point"))
        self._set_legend(
            [
                ("B-spline curve", pal["blue"], False),
                ("control polygon (drag)", pal["grey"], True),
                ("active points b_r-d..b_r", pal["orange"], False),
                ("levels", pal["sky"], False),
                ("B(t)", pal["vermillion"], False),
            ]
        )
        a, b = (float(v) for v in bspline.domain(self._state["knots"], self._state["degree"]))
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
        polys = plotting.de_boor_polylines(tab, s["level"])
        A["active"].set_data(polys[0][:, 0], polys[0][:, 1])
        shown = polys[1:]
        A["levels"].set_segments([p for p in shown if len(p) > 1])
        A["levels"].set_color(
            [plotting.level_color(j) for j, p in enumerate(shown, start=1) if len(p) > 1]
        )
        inner = [(j, p) for j, p in enumerate(shown, start=1) if j < s["degree"]]
        A["level_points"].set_offsets(
            np.vstack([p for _, p in inner]) if inner else np.zeros((0, 2))
        )
        A["level_points"].set_facecolors(
            [plotting.level_color(j) for j, p in inner for _ in range(len(p))]
        )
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
                    alpha = "" if a is None else f"α={esc(value_text(a, exact))}<br>"
                    cells.append(f"{alpha}{esc(value_text(tab.points[j][i], exact))}")
            rows.append(cells)
        head = (
            "<div style='font-family:sans-serif;font-size:13px'>t "
            f"= {esc(value_text(s['t']))} ∈ [t<sub>{r}</sub>, "
            f"t<sub>{r + 1}</sub>) = [{esc(value_text(U[r]))}, "
            f"{esc(value_text(U[r + 1]))}), r = {r}<br>"
            f"B(t) = b<sub>{r}</sub><sup>{dg}</sup> = "
            f"<b class='explorer-point'>{esc(value_text(tab.point, exact))}</b>"
            f"{esc(approx_text(tab.point, exact))}</div>"
        )
        return head + html_table(
            rows,
            header=[""] + [f"i={i}" for i in cols],
            caption="α<sub>i</sub><sup>j</sup> and b<sub>i</sub><sup>j</sup>",
        )

    def _sync_controls(self):
        c, s = self.controls, self._state
        a, b = (float(v) for v in bspline.domain(s["knots"], s["degree"]))
        self._set_range(c["t"], a, b)
        c["t"].step = self._domain_slider_step()
        c["t"].value = float(s["t"])
        c["level"].max = s["degree"]
        c["level"].value = s["level"]
        c["snap"].value = s["snap"]
        self._sync_play()


def deboor_explorer(points=None, knots=None, degree=3, t=None):
    r"""Explore the de Boor algorithm :math:`b_i^j = (1 - \alpha_i^j) b_{i-1}^{j-1} + \alpha_i^j
    b_i^j`.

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
        State entries ``points``, ``knots``, ``degree``, ``t``, ``level``, ``snap``; ``state()``
        adds ``point``, ``span`` and ``table`` (a :class:`course_lib.bspline.DeBoorTable`).

    Raises
    ------
    TypeError, ValueError
        Bad points, knots (count m + 1 = n + d + 2), degree, or t outside the domain.

    Examples
    --------
    >>> from course_lib import fmt
    >>> e = deboor_explorer(degree=2)
    >>> e.state()["span"], fmt(e.state()["point"])
    (2, '(-37/16, 2/3)')
    """
    return DeBoorExplorer(points, knots, degree, t)
