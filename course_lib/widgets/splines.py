"""What the de Boor and knot insertion explorers share: the default spline of the texts for a
degree,
and :class:`SplineExplorer`.
"""

from __future__ import annotations

from .. import bspline, plotting
from .._validate import Q, as_count
from .base import PointsExplorer
from .values import as_param, as_planar


def default_spline(points, knots, degree, t, two, three):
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
            U = bspline.clamped_knots(len(P), d)
            t0 = None
        U = Q(list(U))
        return P, U, d, (t0 if t is None else t)
    if points is None:
        raise TypeError(
            "Give the control points together with the "
            "knots (or neither, for the default example)."
        )
    P = as_planar(points)
    if len(P) < d + 1:
        raise ValueError(
            f"A B-spline of degree {d} needs at least degree + 1 = {d + 1} control points; "
            f"got {len(P)} points."
        )
    U = bspline.clamped_knots(len(P), d) if knots is None else knots
    return P, U, d, t


class SplineExplorer(PointsExplorer):
    """What the de Boor and knot insertion explorers share: points, knots and a degree, and a
    parameter on the domain that Play sweeps."""

    def _normalize_spline(self, name, value, state):
        if name == "knots":
            return bspline.validate_knots(value)
        if name == "degree":
            return as_count(value, "degree")
        if name == "t" or name == "value":
            return as_param(value, name)
        return self._normalize_common(name, value, state)

    def _check_counts(self, state):
        P, U, d = state["points"], state["knots"], state["degree"]
        bspline.validate_knots(U, d, len(P))

    def _domain_slider_step(self):
        a, b = (float(v) for v in bspline.domain(self._state["knots"], self._state["degree"]))
        return plotting.nice_step(b - a, 200)

    def _played_range(self):
        a, b = (float(v) for v in bspline.domain(self._state["knots"], self._state["degree"]))
        return a, b, self._domain_slider_step()
