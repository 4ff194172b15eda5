"""4. The derivative explorer: tangent vector, hodograph, curvature comb."""

from __future__ import annotations

import numpy as np
import sympy

from .. import bezier, plotting, rational
from .._validate import as_scalar, is_exact_array, to_float
from .base import CURVE_SAMPLES, PointsExplorer
from .canvas import geometry_axes
from .data import BENSID_2_3
from .markup import approx_text, esc, is_exact_value, value_text
from .values import as_bool, as_param, as_planar, explorer_weights, within_half_step


class DerivativeExplorer(PointsExplorer):
    """Tangent vector, hodograph and curvature comb (see :func:`derivative_explorer`)."""

    kind = "derivative"
    title = "Derivatives: tangent, hodograph, curvature"
    played = "t"
    figsize = (7.6, 3.6)
    min_points = 2
    comb_teeth = 60

    def __init__(self, points=None, weights=None, t=0.3):
        P = as_planar(BENSID_2_3 if points is None else points, min_points=2)
        self._snap = self._snap_for(P)
        super().__init__(
            {
                "points": P,
                "weights": weights,
                "t": t,
                "comb": True,
                "comb_scale": 1.0,
                "snap": is_exact_array(P),
            }
        )

    def _normalize(self, name, value, state):
        if name == "weights":
            if value is None:
                return None
            return explorer_weights(value, len(as_planar(state["points"], min_points=2)))
        if name == "t":
            v = as_param(value, "t")
            if not 0 <= v <= 1:
                raise ValueError(f"t must lie in [0, 1]; got {value_text(v)}.")
            return v
        if name == "comb":
            return as_bool(value, "comb")
        if name == "comb_scale":
            v = float(as_scalar(value, "comb_scale"))
            if not v > 0:
                raise ValueError(f"comb_scale must be positive; got {v}.")
            return v
        return self._normalize_common(name, value, state)

    def _adjust(self, state, changed):
        if state["weights"] is not None and len(state["weights"]) != len(state["points"]):
            raise ValueError(
                "weights must have one weight per control "
                f"point: expected {len(state['points'])}, got {len(state['weights'])}."
            )
        return state

    def _compute(self, state, changed):
        P, w, t = state["points"], state["weights"], state["t"]
        n = len(P) - 1
        d = {}
        if {"points", "weights"} & changed or not self._derived:
            ts = np.linspace(0, 1, CURVE_SAMPLES)
            if w is None:
                d["samples"] = bezier.evaluate(to_float(P), ts)
                H = bezier.hodograph(P)
                d["hodograph_points"] = H
                d["hodograph"] = bezier.evaluate(to_float(H), ts)
            else:
                Pf, wf = to_float(P), to_float(w)
                d["samples"] = rational.rational_evaluate(Pf, wf, ts)
                d["hodograph_points"] = None
                d["hodograph"] = rational.rational_derivatives_at(Pf, wf, ts, 1)[1]
            cts = np.linspace(0, 1, self.comb_teeth)
            feet, tips, kappa = d["comb_unit"] = plotting.curvature_comb(P, cts, 1.0, w)
            finite = np.abs(kappa[np.isfinite(kappa)])
            F = to_float(P)
            size = float(np.ptp(F, axis=0).max()) or 1.0
            top = float(finite.max()) if finite.size else 0.0
            d["comb_base"] = size / 5 / top if top > 0 else 1.0
            d["comb_ts"] = cts
        else:
            for k in (
                "samples",
                "hodograph_points",
                "hodograph",
                "comb_base",
                "comb_ts",
                "comb_unit",
            ):
                d[k] = self._derived[k]
        if {"points", "weights", "comb_scale"} & changed or "comb" not in self._derived:
            # a tooth is C - s kappa N, linear in s: scale the teeth of s = 1 rather than compute
            # again
            feet, tips, kappa = d["comb_unit"]
            s = d["comb_base"] * float(state["comb_scale"])
            d["comb"] = (feet, feet + s * (tips - feet), kappa)
        else:
            d["comb"] = self._derived["comb"]
        # the curvature is printed as a decimal: its exact value (a square root) is slow to
        # simplify
        if w is None:
            d["point"] = bezier.de_casteljau(P, t)
            d["velocity"] = bezier.derivative(P, t, 1)
            try:
                d["curvature"] = bezier.curvature(to_float(P), float(t))
            except ValueError:
                d["curvature"] = None
        else:
            der = rational.rational_derivatives(P, w, t, 1)
            d["point"], d["velocity"] = der[0], der[1]
            try:
                d["curvature"] = rational.rational_curvature(to_float(P), to_float(w), float(t))
            except ValueError:
                d["curvature"] = None
        d["degree"] = n
        return d

    def _public(self, d):
        return {
            "point": d["point"],
            "velocity": d["velocity"],
            "curvature": d["curvature"],
            "hodograph_points": d["hodograph_points"],
        }

    def _build(self):
        from matplotlib.collections import LineCollection
        from matplotlib.patches import FancyArrowPatch

        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.93, wspace=0.04)
        ax, hx = self.ax, self.hax = self.fig.subplots(1, 2)
        for a, label in ((ax, "curve"), (hx, "hodograph")):
            geometry_axes(a)
            self._add_grid(a, label)
        A, pal = self.artists, plotting.PALETTE
        A["comb"] = ax.add_collection(LineCollection([], **plotting.style("comb")))
        (A["comb_envelope"],) = ax.plot([], [], **plotting.style("comb_envelope"))
        (A["curve"],) = ax.plot([], [], **plotting.style("curve"))
        self._polygon_artist(ax)
        (A["point"],) = ax.plot([], [], **plotting.style("point"))
        # arrows as bare arrow patches: an annotation's arrow is also clipped against the box of
        # its (empty) text at every draw, twice the cost
        arrow = {
            "arrowstyle": "-|>",
            "mutation_scale": 10,
            "color": pal["vermillion"],
            "lw": 2,
            "shrinkA": 0,
            "shrinkB": 0,
            "zorder": 7,
        }
        A["tangent"] = ax.add_patch(FancyArrowPatch((0, 0), (0, 0), **arrow))
        (A["hodograph"],) = hx.plot([], [], **plotting.style("curve"))
        (A["hodograph_polygon"],) = hx.plot([], [], **plotting.style("polygon"))
        (A["origin"],) = hx.plot([0], [0], marker="+", ms=14, color="black", ls="")
        (A["hodograph_point"],) = hx.plot([], [], **plotting.style("point"))
        A["velocity"] = hx.add_patch(FancyArrowPatch((0, 0), (0, 0), **arrow))
        self._set_legend(
            [
                ("curve / hodograph", pal["blue"], False),
                ("control polygons (drag left)", pal["grey"], True),
                ("tangent C'(t)/n and C'(t)", pal["vermillion"], False),
                ("curvature comb", pal["purple"], False),
            ]
        )
        self._slider("t", 0.0, 1.0, 0.01, "t", cls="explorer-main-slider")
        self._play()
        self._checkbox("comb", "curvature comb")
        import ipywidgets as W

        cs = W.FloatLogSlider(
            value=1.0,
            base=10,
            min=-1,
            max=1,
            step=0.05,
            description="comb size",
            layout=W.Layout(width="300px"),
        )
        cs.observe(
            lambda ch: (
                None
                if within_half_step(self._state["comb_scale"], ch["new"], cs.step, log=True)
                else self._from_control(comb_scale=float(ch["new"]))
            ),
            "value",
        )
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
        exact = is_exact_value(d["point"]) and is_exact_value(d["velocity"])
        k = d["curvature"]
        if k is None:
            ktext = "undefined (C'(t) = 0)"
        elif is_exact_value(k):
            ktext = (
                f"{value_text(k, True)} ≈ {float(k):.4g}"
                if not isinstance(k, sympy.Rational)
                else value_text(k, True)
            )
        else:
            ktext = f"{float(k):.4g}"
        kind = "rational" if s["weights"] is not None else "polynomial"
        self._show_readout(
            f"<div style='font-family:sans-serif;font-size:13px'>{kind} "
            f"curve of degree {d['degree']}, "
            f"t = {esc(value_text(s['t']))}<br>C(t) "
            f"= <b class='explorer-point'>{esc(value_text(d['point'], exact))}</b>"
            f"{esc(approx_text(d['point'], exact))}"
            f"<br>C'(t) = <b>{esc(value_text(d['velocity'], exact))}</b> "
            f"(drawn as C'(t)/{n} on the curve)"
            f"<br>κ(t) = {esc(ktext)}</div>"
        )

    def _sync_controls(self):
        c, s = self.controls, self._state
        c["t"].value = float(s["t"])
        c["comb"].value = s["comb"]
        c["comb_scale"].value = s["comb_scale"]
        c["snap"].value = s["snap"]
        self._sync_play()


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
    (:func:`course_lib.bezier.curvature`, :func:`course_lib.rational.rational_curvature` on the
    float points: the exact value is a square root that is slow to simplify at every frame; call
    those functions with exact input to get it).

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
    >>> from course_lib import Q, fmt
    >>> e = derivative_explorer(t=Q("1/2"))
    >>> fmt(e.state()["velocity"])
    '(21/2, 3)'
    """
    return DerivativeExplorer(points, weights, t)
