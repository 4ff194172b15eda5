"""3. The degree elevation explorer."""

from __future__ import annotations

from .. import bezier, plotting
from .._validate import as_count, is_exact_array, to_float
from .base import CURVE_SAMPLES, PointsExplorer
from .canvas import geometry_axes
from .data import BENITEZ_CUBIC
from .values import as_planar


class ElevationExplorer(PointsExplorer):
    """Repeated degree elevation (see :func:`elevation_explorer`)."""

    kind = "elevation"
    title = "Degree elevation"
    max_times = 12
    play_interval = 500

    def __init__(self, points=None, times=0):
        P = as_planar(BENITEZ_CUBIC if points is None else points)
        self._snap = self._snap_for(P)
        super().__init__({"points": P, "times": times, "snap": is_exact_array(P)})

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
            d["samples"] = plotting.bezier_samples(P, CURVE_SAMPLES)[1]
        else:
            d["samples"] = self._derived["samples"]
        d["elevated"] = bezier.elevate(P, state["times"])
        return d

    def _public(self, d):
        return {"elevated": d["elevated"]}

    def _build(self):
        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, plotting.PALETTE
        (A["curve"],) = ax.plot([], [], **plotting.style("curve"))
        self._polygon_artist(ax)
        (A["elevated"],) = ax.plot([], [], **plotting.style("new_polygon"))
        self._set_legend(
            [
                ("curve", pal["blue"], False),
                ("control polygon (drag)", pal["grey"], True),
                ("elevated polygon", pal["green"], False),
            ]
        )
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
        self._show_readout(
            "<div style='font-family:sans-serif'>degree "
            f"{n} elevated {s['times']} time(s) to degree "
            f"<b class='explorer-point'>{n + s['times']}</b></div>"
            "<div style='max-height:300px;overflow:auto;font-family:monospace;font-size:12px'>"
            + self._points_readout(d["elevated"], "P*").replace(", P*", "<br>P*")
            + "</div>"
        )

    def _sync_controls(self):
        c, s = self.controls, self._state
        c["times"].value = s["times"]
        c["snap"].value = s["snap"]
        self._sync_play()

    def _play_to(self, f):
        self._from_control(times=round(f * self.max_times))

    def _play_fraction(self):
        return self._state["times"] / self.max_times


def elevation_explorer(points=None, times=0):
    r"""Explore degree elevation :math:`P_i^* = \frac{i}{n+1}P_{i-1} + \left(1 -
    \frac{i}{n+1}\right)P_i`.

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
    >>> from course_lib import fmt
    >>> e = elevation_explorer(times=1)
    >>> print(fmt(e.state()["elevated"]))
    [(1, 0), (1/4, 3/2), (3/2, 5/2), (11/4, 9/4), (2, 0)]
    """
    return ElevationExplorer(points, times)
