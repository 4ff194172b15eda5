"""9. The NURBS circle explorer."""

from __future__ import annotations

import numpy as np
import sympy

from .. import bspline, nurbs, plotting
from .._validate import as_count, is_exact_array, to_float
from .base import CURVE_SAMPLES, PointsExplorer
from .canvas import geometry_axes
from .markup import approx_text, esc, html_table, value_text
from .values import as_param, as_planar, explorer_weights, slider_decimal, within_half_step


class NurbsExplorer(PointsExplorer):
    """Weights of the NURBS circle (see :func:`nurbs_explorer`)."""

    kind = "nurbs"
    title = "NURBS circle"
    played = "t"
    played_step = 0.005

    def __init__(self, kind="seven"):
        P, w, U, d = nurbs.circle(kind=kind)
        self._snap = self._snap_for(P)
        super().__init__(
            {
                "kind": kind,
                "points": P,
                "weights": w,
                "knots": U,
                "degree": d,
                "t": sympy.Rational(1, 8),
                "snap": True,
            }
        )

    def _normalize(self, name, value, state):
        if name == "kind":
            if value not in ("seven", "nine"):
                raise ValueError(f"kind must be 'seven' or 'nine'; got {value!r}.")
            return value
        if name == "weights":
            return explorer_weights(value, len(as_planar(state["points"])))
        if name == "knots":
            return bspline.validate_knots(value)
        if name == "degree":
            return as_count(value, "degree")
        if name == "t":
            return as_param(value, "t")
        return self._normalize_common(name, value, state)

    def _adjust(self, state, changed):
        if "kind" in changed and not {"points", "weights", "knots"} & changed:
            P, w, U, d = nurbs.circle(kind=state["kind"])
            state.update(points=P, weights=w, knots=U, degree=d)
        if len(state["weights"]) != len(state["points"]):
            raise ValueError(
                "weights must have one weight per control "
                f"point: expected {len(state['points'])}, got {len(state['weights'])}."
            )
        bspline.validate_knots(state["knots"], state["degree"], len(state["points"]))
        return state

    def _compute(self, state, changed):
        P, w, U, dg, t = (
            state["points"],
            state["weights"],
            state["knots"],
            state["degree"],
            state["t"],
        )
        d = {"samples": plotting.nurbs_samples(P, w, U, dg, CURVE_SAMPLES)[1]}
        d["point"] = nurbs.de_boor(P, w, U, dg, t)
        return d

    def _public(self, d):
        return {"point": d["point"]}

    def _build(self):
        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, plotting.PALETTE
        phi = np.linspace(0, 2 * np.pi, 241)
        (A["unit_circle"],) = ax.plot(
            np.cos(phi), np.sin(phi), **plotting.style("reference", lw=1.6)
        )
        (A["curve"],) = ax.plot([], [], **plotting.style("curve"))
        self._polygon_artist(ax)
        (A["point"],) = ax.plot([], [], **plotting.style("point"))
        self._set_legend(
            [
                ("NURBS curve", pal["blue"], False),
                ("control polygon (drag)", pal["grey"], True),
                ("unit circle", pal["grey"], True),
                ("B(t)", pal["vermillion"], False),
            ]
        )
        import ipywidgets as W

        self.weight_box = W.VBox([])
        self._weight_sliders = []
        self._rebuild_weight_sliders()
        self._slider("t", 0.0, 1.0, 0.005, "t", cls="explorer-main-slider")
        self._play(steps=200)
        kind = W.Dropdown(
            options=[("7 points", "seven"), ("9 points", "nine")],
            value=self._state["kind"],
            description="circle",
            layout=W.Layout(width="200px"),
        )
        kind.observe(lambda ch: self._from_control(kind=ch["new"]), "value")
        self.controls["kind"] = kind
        self._checkbox("snap", "snap to grid")

    def _rebuild_weight_sliders(self):
        import ipywidgets as W

        sliders = []
        for i in range(len(self._state["weights"])):
            s = W.FloatSlider(
                value=1.0,
                min=0.05,
                max=3.0,
                step=0.01,
                description=f"w{i}",
                readout_format=".3f",
                layout=W.Layout(width="300px"),
            )
            s.observe(lambda ch, i=i: self._weight_moved(i, ch["new"]), "value")
            sliders.append(s)
        self._weight_sliders = sliders
        self.controls["weights"] = sliders
        self.weight_box.children = sliders

    def _weight_moved(self, i, value):
        if self._quiet:
            return
        w = self._state["weights"]
        if within_half_step(w[i], value, self._weight_sliders[i].step):
            return  # the front end rounding the weight to the slider grid
        if is_exact_array(w):
            new = w.copy()
            new[i] = slider_decimal(value, 0.01)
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
        rows = [
            [
                f"w<sub>{i}</sub>",
                esc(value_text(v, wexact)),
                esc(value_text(p, is_exact_array(s["points"]))),
            ]
            for i, (v, p) in enumerate(zip(s["weights"], s["points"]))
        ]
        self._show_readout(
            "<div style='font-family:sans-serif;font-size:13px'>t "
            f"= {esc(value_text(s['t']))}: "
            f"B(t) = <b class='explorer-point'>{esc(value_text(pt, exact))}</b>"
            f"{esc(approx_text(pt, exact))}, "
            f"x² + y² = {esc(value_text(radius2, exact))}<br>"
            f"knots ({esc(', '.join(value_text(v) for v in s['knots']))}), "
            f"degree {s['degree']}</div>" + html_table(rows, header=["", "weight", "point"])
        )

    def _sync_controls(self):
        c, s = self.controls, self._state
        for slider, v in zip(self._weight_sliders, s["weights"]):
            slider.value = min(max(float(v), slider.min), slider.max)
        c["t"].value = float(s["t"])
        c["kind"].value = s["kind"]
        c["snap"].value = s["snap"]
        self._sync_play()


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
    >>> from course_lib import fmt
    >>> e = nurbs_explorer()
    >>> fmt(e.state()["point"])
    '(4/5, 3/5)'
    """
    return NurbsExplorer(kind)
