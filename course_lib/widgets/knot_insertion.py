"""8. The knot insertion explorer (Boehm)."""

from __future__ import annotations

import numpy as np

from .. import bspline, plotting
from .._validate import as_count, is_exact_array, to_float
from .base import CURVE_SAMPLES
from .canvas import geometry_axes
from .data import BENSID_5_4, BENSID_6_2
from .markup import approx_text, esc, value_text
from .splines import SplineExplorer, default_spline
from .values import as_param, as_planar


class KnotInsertionExplorer(SplineExplorer):
    """Boehm knot insertion (see :func:`knot_insertion_explorer`)."""

    kind = "insertion"
    title = "Knot insertion (Boehm)"
    played = "value"

    def __init__(self, points=None, knots=None, degree=3, t=None):
        t = None if t is None else as_param(t, "t")  # the knot to insert, as the argument is named
        P, U, d, t = default_spline(points, knots, degree, t, BENSID_5_4, BENSID_6_2)
        P = as_planar(P)
        if t is None:
            a, b = bspline.domain(U, d)
            t = a + (b - a) / 2
        self._snap = self._snap_for(P)
        super().__init__(
            {
                "points": P,
                "knots": U,
                "degree": d,
                "value": t,
                "times": 1,
                "snap": is_exact_array(P),
            }
        )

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
            d["samples"] = plotting.bspline_samples(P, U, dg, CURVE_SAMPLES)[1]
        else:
            d["samples"] = self._derived["samples"]
        p = bspline.multiplicity(U, u)
        allowed = dg + 1 - p
        times = min(state["times"], allowed)
        d["multiplicity_before"] = p
        d["times_used"] = times
        newP, newU = bspline.insert_knot(P, U, dg, u, times)
        d["new_points"], d["new_knots"] = newP, newU
        d["new_samples"] = (
            plotting.bspline_samples(newP, newU, dg, CURVE_SAMPLES)[1] if times else d["samples"]
        )
        d["on_curve"] = plotting.point_on_curve_index(newU, dg, u)
        d["point"] = bspline.de_boor(P, U, dg, u)
        return d

    def _public(self, d):
        return {
            "new_points": d["new_points"],
            "new_knots": d["new_knots"],
            "on_curve": d["on_curve"],
            "times_used": d["times_used"],
            "point": d["point"],
        }

    def insert(self):
        """Make the previewed insertion permanent (the new polygon becomes the current one)."""
        d = self._derived
        return self.update(points=d["new_points"], knots=d["new_knots"])

    def _build(self):
        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, plotting.PALETTE
        (A["curve"],) = ax.plot([], [], **plotting.style("curve"))
        (A["new_curve"],) = ax.plot([], [], color=pal["green"], lw=1.2, ls="--", zorder=4)
        self._polygon_artist(ax)
        (A["new_polygon"],) = ax.plot([], [], **plotting.style("new_polygon"))
        (A["point"],) = ax.plot([], [], **plotting.style("point", ms=7, color=pal["black"]))
        (A["on_curve"],) = ax.plot([], [], **plotting.style("highlight"))
        self._set_legend(
            [
                ("curve (before and after)", pal["blue"], False),
                ("control polygon (drag)", pal["grey"], True),
                ("polygon after insertion", pal["green"], False),
                ("B(u)", pal["black"], False),
                ("control point on the curve (star)", pal["vermillion"], False),
            ]
        )
        import ipywidgets as W

        a, b = (float(v) for v in bspline.domain(self._state["knots"], self._state["degree"]))
        self._slider(
            "value", a, b, self._domain_slider_step(), "knot u", cls="explorer-main-slider"
        )
        self._play()
        times = W.BoundedIntText(
            value=1,
            min=1,
            max=self._state["degree"] + 1,
            description="times",
            layout=W.Layout(width="140px"),
        )
        times.observe(lambda ch: self._from_control(times=int(ch["new"])), "value")
        self.controls["times"] = times
        btn = W.Button(
            description="insert",
            icon="plus",
            tooltip="make the insertion permanent",
            layout=W.Layout(width="auto"),
        )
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
        return [
            [c["value"], c["play"], self.reset_button],
            [c["times"], self.insert_button, c["snap"]],
        ]

    def _views(self):
        return [
            (
                self.ax,
                [
                    to_float(self._state["points"]),
                    to_float(self._derived["new_points"]),
                    self._derived["samples"],
                ],
            )
        ]

    def _after_change(self, changed):
        self._refit(changed, ("points", "knots", "degree"))

    def _note(self):
        d = self._derived
        if d["times_used"] < self._state["times"]:
            return (
                f"<div style='color:#D55E00;font-family:sans-serif'>u already has multiplicity "
                f"{d['multiplicity_before']}: it can be "
                f"inserted at most {d['times_used']} more time(s) "
                f"(multiplicity ≤ degree + 1).</div>"
            )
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
            txt = esc(value_text(p, exact))
            if tuple(np.asarray(p).tolist()) not in old_rows:
                txt = f"<b>{txt}</b>"
            if i == k:
                txt = f"<span style='color:#D55E00'>{txt} ★</span>"
            items.append(f"b̂<sub>{i}</sub> = {txt}")
        U = d["new_knots"]
        p_after = d["multiplicity_before"] + d["times_used"]
        note = ""
        if k is not None:
            note = (
                "<br><span class='explorer-on-curve' style='color:#D55E00'>u "
                f"has multiplicity {p_after} ≥ d = "
                f"{s['degree']}: b̂<sub>{k}</sub> = B(u) lies on the curve.</span>"
            )
        self._show_readout(
            "<div style='font-family:sans-serif;font-size:13px'>insert "
            f"u = {esc(value_text(s['value']))}, "
            f"{d['times_used']} time(s); B(u) = <b class='explorer-point'>"
            f"{esc(value_text(d['point'], exact))}</b>"
            f"{esc(approx_text(d['point'], exact))}{note}<br>"
            f"new knots ({esc(', '.join(value_text(v) for v in U))})</div>"
            "<div style='font-family:monospace;font-size:12px;max-height:260px;overflow:auto'>"
            + "<br>".join(items)
            + "</div>"
        )

    def _sync_controls(self):
        c, s = self.controls, self._state
        a, b = (float(v) for v in bspline.domain(s["knots"], s["degree"]))
        self._set_range(c["value"], a, b)
        c["value"].step = self._domain_slider_step()
        c["value"].value = float(s["value"])
        c["times"].max = s["degree"] + 1
        c["times"].value = s["times"]
        c["snap"].value = s["snap"]
        self._sync_play()


def knot_insertion_explorer(points=None, knots=None, degree=3, t=None):
    r"""Explore knot insertion (Boehm): a new knot, one more control point, the same curve.

    The *knot u* slider (and play button) previews the insertion of u, ``times`` times
    (:func:`course_lib.bspline.insert_knot`): the old control polygon (dashed), the new one (green)
    and the curve before and after (drawn twice: they coincide). New control points are printed in
    bold. When u reaches multiplicity :math:`d` a control point lands on the curve
    (:func:`course_lib.plotting.point_on_curve_index`); it is starred. The *insert* button makes
    the insertion permanent so that knots can be inserted one after another; the multiplicity never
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
    >>> from course_lib import fmt
    >>> e = knot_insertion_explorer(degree=2)
    >>> print(fmt(e.state()["new_points"]))
    [(0, 0), (6, 12), (10, 12), (14, 8), (16, 4)]
    >>> e.update(times=2).state()["on_curve"]
    3
    """
    return KnotInsertionExplorer(points, knots, degree, t)
