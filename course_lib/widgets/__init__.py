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

How they are built. Every explorer describes its picture with matplotlib artists on one figure
(created outside pyplot, so the explorers work whatever ``%matplotlib`` backend is active, also
when a notebook runs without a browser), but the figure is not rasterized: its canvas
(:mod:`~course_lib.widgets.canvas`) records what matplotlib would paint as a compact vector scene
and the browser draws it. A change of a control calls the explorer's :meth:`Explorer.update`, which
validates the change, recomputes with the pure functions of :mod:`course_lib` (the explorers
contain no mathematics of their own, and neither does the page) and updates the existing artists in
place (``set_data``, ``set_offsets``, ``set_segments``, ``set_text``) before the next scene is
sent.
Control points (and knots) can be dragged with the mouse, the dragged handle following the pointer
at once in the page while the kernel's answer follows, or selected with Tab and moved with the
arrow keys (Shift: further); a *snap* box, on by default for exact input, rounds dragged
coordinates to a dyadic grid so that the results stay exact. Values are printed exactly
(``course_lib.fmt``) when the input is exact and as decimals otherwise. Parameters (t, τ, a knot to
insert) given as floats are read as the decimals they show, like slider values (0.3 is 3/10), so
exact control points give exact readouts; float control points give floats.

Every explorer has a Reset button and exposes its state: ``explorer.state()`` (a dict), the state
entries as attributes (``explorer.points``, ``explorer.t``, ...), ``explorer.fig``,
``explorer.artists`` and ``explorer.controls``.

Layout of the package: :mod:`~course_lib.widgets.base` (the base class :class:`Explorer`, and
:class:`~course_lib.widgets.base.PointsExplorer` with the dragging of control points),
:mod:`~course_lib.widgets.canvas` (the vector canvas; its front end is ``static/explorer.js``),
:mod:`~course_lib.widgets.png` (a PNG encoder, for comparisons with raster frames),
:mod:`~course_lib.widgets.markup` (HTML of the readouts), :mod:`~course_lib.widgets.values`
(state values and :func:`parse_knots`), :mod:`~course_lib.widgets.data` (the texts' default data),
:mod:`~course_lib.widgets.splines` (shared by the de Boor and knot insertion explorers) and one
module per explorer. Everything public is importable from ``course_lib.widgets``. The tuning
constants ``MIN_FRAME_S`` (0: no frame held back; the page paces a drag and Play's timer the
animation), ``READOUT_S`` and ``PICK_RADIUS`` are read in
:mod:`~course_lib.widgets.base`; setting one on the package sets it there too.
"""

from __future__ import annotations

import sys
import types

from . import base, basis, png
from .base import CURVE_SAMPLES as CURVE_SAMPLES
from .base import MIN_FRAME_S as MIN_FRAME_S
from .base import PICK_RADIUS as PICK_RADIUS
from .base import READOUT_S as READOUT_S
from .base import (
    Explorer,
    live_explorers,
)
from .basis import DOMAIN_ALPHA as DOMAIN_ALPHA
from .basis import SUPPORT_ALPHA as SUPPORT_ALPHA
from .basis import BasisExplorer as BasisExplorer
from .basis import basis_explorer
from .casteljau import CasteljauExplorer as CasteljauExplorer
from .casteljau import casteljau_explorer
from .data import BENITEZ_CUBIC as BENITEZ_CUBIC
from .data import BENSID_2_2 as BENSID_2_2
from .data import BENSID_2_3 as BENSID_2_3
from .data import BENSID_3_2 as BENSID_3_2
from .data import BENSID_4_1_KNOTS as BENSID_4_1_KNOTS
from .data import BENSID_5_1 as BENSID_5_1
from .data import BENSID_5_4 as BENSID_5_4
from .data import BENSID_6_2 as BENSID_6_2
from .deboor import DeBoorExplorer as DeBoorExplorer
from .deboor import deboor_explorer
from .derivative import DerivativeExplorer as DerivativeExplorer
from .derivative import derivative_explorer
from .elevation import ElevationExplorer as ElevationExplorer
from .elevation import elevation_explorer
from .knot_insertion import KnotInsertionExplorer as KnotInsertionExplorer
from .knot_insertion import knot_insertion_explorer
from .nurbs_circle import NurbsExplorer as NurbsExplorer
from .nurbs_circle import nurbs_explorer
from .subdivision import SubdivisionExplorer as SubdivisionExplorer
from .subdivision import subdivision_explorer
from .values import parse_knots
from .weights import WeightsExplorer as WeightsExplorer
from .weights import weights_explorer

#: The nine explorers by short kind (what the tests, the benchmarks and the demo page loop over).
EXPLORERS = {
    "casteljau": casteljau_explorer,
    "subdivision": subdivision_explorer,
    "elevation": elevation_explorer,
    "derivative": derivative_explorer,
    "weights": weights_explorer,
    "basis": basis_explorer,
    "deboor": deboor_explorer,
    "insertion": knot_insertion_explorer,
    "nurbs": nurbs_explorer,
}

__all__ = [
    "EXPLORERS",
    "Explorer",
    "basis_explorer",
    "casteljau_explorer",
    "deboor_explorer",
    "derivative_explorer",
    "elevation_explorer",
    "knot_insertion_explorer",
    "live_explorers",
    "nurbs_explorer",
    "parse_knots",
    "subdivision_explorer",
    "weights_explorer",
]

# Names of the single-module layout, kept for the tests and benchmarks that use them.
_png = png.encode_png
_deflate = png.deflate_function
_shading_bands = basis.shading_bands

_TUNING = ("MIN_FRAME_S", "READOUT_S", "PICK_RADIUS")


class _Package(types.ModuleType):
    """The package's module type: setting a tuning constant on it sets the one base reads."""

    def __setattr__(self, name, value):
        if name in _TUNING:
            setattr(base, name, value)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
