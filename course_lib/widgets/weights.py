"""5. The weights explorer of a rational Bézier curve."""

from __future__ import annotations

import math

import numpy as np
import sympy

from .. import plotting, rational
from .._validate import Q, is_exact_array, to_float
from .base import CURVE_SAMPLES, PointsExplorer
from .canvas import geometry_axes
from .data import BENSID_3_2
from .markup import esc, html_table, is_exact_value, value_text
from .values import as_planar, explorer_weights, within_half_step


class WeightsExplorer(PointsExplorer):
    """Weights of a rational Bézier curve (see :func:`weights_explorer`)."""

    kind = "weights"
    title = "Weights of a rational Bézier curve"
    min_points = 2

    def __init__(self, points=None, weights=None):
        if points is None and weights is None:
            points, weights = BENSID_3_2
        elif points is None:
            raise TypeError(
                "weights need their control points: give the points too (or neither, for the "
                "quarter circle of Bensid exemple 3.2)."
            )
        P = as_planar(points, min_points=2)
        if weights is None:
            weights = [1] * len(P)
        self._snap = self._snap_for(P)
        super().__init__({"points": P, "weights": weights, "snap": is_exact_array(P)})

    def _normalize(self, name, value, state):
        if name == "weights":
            return explorer_weights(value, len(as_planar(state["points"], min_points=2)))
        return self._normalize_common(name, value, state)

    def _adjust(self, state, changed):
        if len(state["weights"]) != len(state["points"]):
            raise ValueError(
                "weights must have one weight per control "
                f"point: expected {len(state['points'])}, got {len(state['weights'])}."
            )
        return state

    def _compute(self, state, changed):
        P, w = state["points"], state["weights"]
        d = {"samples": plotting.rational_samples(P, w, CURVE_SAMPLES)[1]}
        d["shoulder"] = rational.rational_de_casteljau(P, w, sympy.Rational(1, 2))
        if len(P) == 3:
            d["conic"] = rational.conic_type(w)
            d["shape_factor"] = rational.shape_factor(w)
        else:
            d["conic"] = None
            d["shape_factor"] = None
        return d

    def _public(self, d):
        return {"conic": d["conic"], "shoulder": d["shoulder"], "shape_factor": d["shape_factor"]}

    def _build(self):
        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, plotting.PALETTE
        phi = np.linspace(0, 2 * np.pi, 241)
        (A["unit_circle"],) = ax.plot(np.cos(phi), np.sin(phi), **plotting.style("reference"))
        (A["curve"],) = ax.plot([], [], **plotting.style("curve"))
        self._polygon_artist(ax)
        (A["shoulder"],) = ax.plot([], [], **plotting.style("point", ms=7))
        self._set_legend(
            [
                ("rational curve", pal["blue"], False),
                ("control polygon (drag)", pal["grey"], True),
                ("unit circle", pal["grey"], True),
                ("C(1/2)", pal["vermillion"], False),
            ]
        )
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
            s = W.FloatLogSlider(
                value=1.0,
                base=10,
                min=-1,
                max=1,
                step=0.005,
                description=f"w{i}",
                readout_format=".3g",
                layout=W.Layout(width="340px"),
            )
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
        if within_half_step(w[i], value, self._weight_sliders[i].step, log=True):
            return  # the front end rounding the weight to the slider grid
        new = to_float(w).copy()
        new[i] = float(value)
        self._from_control(weights=new)

    def preset(self, name):
        """Load a preset: "circle" (weights 1, √2/2, 1), "Bensid 3.2" (1, 1, 2), "parabola",
        "hyperbola"."""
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
        return [
            [self.weight_box, _vbox(c["play"], self.reset_button)],
            list(self.presets.values()) + [c["snap"]],
        ]

    def _views(self):
        return [(self.ax, [to_float(self._state["points"]), self._derived["samples"]])]

    def _after_change(self, changed):
        if (
            "weights" in changed
            and hasattr(self, "weight_box")
            and len(self._weight_sliders) != len(self._state["weights"])
        ):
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
        rows = [[f"w<sub>{i}</sub>", esc(value_text(v, exact))] for i, v in enumerate(w)]
        conic = (
            ""
            if d["conic"] is None
            else (
                f"<br>conic: <b class='explorer-conic'>{esc(d['conic'])}</b> "
                "(w<sub>0</sub>w<sub>2</sub>/w<sub>1</sub><sup>2</sup> "
                f"= {esc(value_text(d['shape_factor']))})"
            )
        )
        self._show_readout(
            f"<div style='font-family:sans-serif'>C(1/2) = <b class='explorer-point'>"
            f"{esc(value_text(d['shoulder'], is_exact_value(d['shoulder'])))}</b>{conic}<br>"
            f"{self._points_readout(s['points'])}</div>" + html_table(rows, caption="weights")
        )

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


def _vbox(*children):
    import ipywidgets as W

    return W.VBox(list(children))


def weights_explorer(points=None, weights=None):
    r"""Explore the weights of a rational Bézier curve :math:`\sum w_i b_i B_i^n / \sum w_i B_i^n`.

    One slider per weight (logarithmic, 0.1 to 10), draggable control points, the point
    :math:`C(1/2)` and, for a quadratic, the type of the conic
    (:func:`course_lib.rational.conic_type`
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
    >>> from course_lib import fmt
    >>> e = weights_explorer()
    >>> e.state()["conic"], fmt(e.state()["shoulder"])
    ('ellipse', '(3/5, 4/5)')
    >>> fmt(e.preset("circle").state()["shoulder"])
    '(sqrt(2)/2, sqrt(2)/2)'
    """
    return WeightsExplorer(points, weights)
