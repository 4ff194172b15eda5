"""2. The subdivision explorer."""

from __future__ import annotations

import numpy as np

from .. import bezier, plotting
from .._validate import as_count, is_exact_array, to_float
from .base import CURVE_SAMPLES, PointsExplorer
from .canvas import geometry_axes
from .data import BENSID_2_2
from .markup import approx_text, esc, html_table, value_text
from .values import as_param, as_planar


class SubdivisionExplorer(PointsExplorer):
    """Subdivision at τ, repeated (see :func:`subdivision_explorer`)."""

    kind = "subdivision"
    title = "Subdivision"
    played = "tau"
    max_depth = 6

    def __init__(self, points=None, tau=0.5, depth=0):
        P = as_planar(BENSID_2_2 if points is None else points)
        self._snap = self._snap_for(P)
        super().__init__({"points": P, "tau": tau, "depth": depth, "snap": is_exact_array(P)})

    def _normalize(self, name, value, state):
        if name == "tau":
            v = as_param(value, "tau")
            if not 0 <= v <= 1:
                raise ValueError(
                    "tau must lie in [0, 1] to split the "
                    f"curve into two pieces; got {value_text(v)}."
                )
            return v
        if name == "depth":
            k = as_count(value, "depth")
            if k > self.max_depth:
                raise ValueError(
                    f"depth must be at most {self.max_depth} (2^(depth+1) polygons); got {k}."
                )
            return k
        return self._normalize_common(name, value, state)

    def _compute(self, state, changed):
        P, tau, depth = state["points"], state["tau"], state["depth"]
        d = {}
        if "points" in changed or not self._derived:
            d["samples"] = plotting.bezier_samples(P, CURVE_SAMPLES)[1]
        else:
            d["samples"] = self._derived["samples"]
        left, right = bezier.subdivide(P, tau)
        d["left"], d["right"] = left, right
        d["left_pieces"] = bezier.subdivide_repeatedly(to_float(left), depth)
        d["right_pieces"] = bezier.subdivide_repeatedly(to_float(right), depth)
        return d

    def _public(self, d):
        return {
            "left": d["left"],
            "right": d["right"],
            "polygons": len(d["left_pieces"]) + len(d["right_pieces"]),
        }

    def _build(self):
        from matplotlib.collections import LineCollection

        self.fig.subplots_adjust(0.01, 0.01, 0.99, 0.99)
        ax = self.ax = self.fig.add_subplot()
        geometry_axes(ax)
        self._add_grid(ax)
        A, pal = self.artists, plotting.PALETTE
        (A["curve"],) = ax.plot([], [], **plotting.style("curve"))
        self._polygon_artist(ax)
        A["left"] = ax.add_collection(LineCollection([], color=pal["orange"], lw=1.6, zorder=6))
        A["right"] = ax.add_collection(LineCollection([], color=pal["sky"], lw=1.6, zorder=6))
        # points of one colour as a line's markers, not a scatter: before it draws, a scatter of
        # one marker measures the marker's outline (Path.get_extents through every Bezier segment
        # of a circle), 1.7 ms a frame; a line stamps its marker without that
        (A["left_points"],) = ax.plot(
            [],
            [],
            ls="",
            marker="o",
            ms=np.sqrt(22),
            mfc=pal["orange"],
            mec="black",
            mew=0.5,
            zorder=7,
        )
        (A["right_points"],) = ax.plot(
            [],
            [],
            ls="",
            marker="s",
            ms=np.sqrt(22),
            mfc=pal["sky"],
            mec="black",
            mew=0.5,
            zorder=7,
        )
        (A["split"],) = ax.plot([], [], **plotting.style("point"))
        self._set_legend(
            [
                ("curve", pal["blue"], False),
                ("control polygon (drag)", pal["grey"], True),
                ("left part [0, τ]", pal["orange"], False),
                ("right part [τ, 1]", pal["sky"], False),
            ]
        )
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
        self._show_readout(
            "<div style='font-family:sans-serif'>τ "
            f"= {esc(value_text(s['tau']))}, depth {s['depth']}: "
            f"{count} polygons<br>split point C(τ) = "
            f"<b class='explorer-point'>{esc(value_text(d['right'][0], exact))}</b>"
            f"{esc(approx_text(d['right'][0], exact))}</div>"
            + html_table(
                [
                    ["left", esc(value_text(d["left"], exact))],
                    ["right", esc(value_text(d["right"], exact))],
                ],
                caption="control points of the two halves",
            )
        )

    def _sync_controls(self):
        c, s = self.controls, self._state
        c["tau"].value = float(s["tau"])
        c["depth"].value = s["depth"]
        c["snap"].value = s["snap"]
        self._sync_play()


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
        State entries ``points``, ``tau``, ``depth``, ``snap``; ``state()`` adds ``left``,
        ``right`` and ``polygons``.

    Raises
    ------
    TypeError, ValueError
        Bad points, τ outside [0, 1], depth outside 0..6.

    Examples
    --------
    >>> from course_lib import Q, fmt
    >>> e = subdivision_explorer(tau=Q("1/2"))
    >>> print(fmt(e.state()["left"]))
    [(1, -2), (3/2, -1/2), (2, 1/4), (5/2, 3/8)]
    >>> e.update(depth=2).state()["polygons"]
    8
    """
    return SubdivisionExplorer(points, tau, depth)
