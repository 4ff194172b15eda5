"""The de Casteljau explorer (course_lib.widgets.casteljau)."""

from __future__ import annotations

import re

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
import sympy
from widget_support import close_all

from course_lib import Q, bezier, fmt
from course_lib import widgets as W


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def test_casteljau_exact_readout_and_decimals_for_floats():
    e = W.casteljau_explorer()
    assert "(5/2, 3/8)" in e.readout.value  # Bensid exemple 2.2
    assert "(3/2, -1/2)" in e.readout.value and "(2, 1/4)" in e.readout.value
    e.controls["t"].value = 0.25
    assert e.t == sympy.Rational(1, 4)
    assert fmt(bezier.de_casteljau(e.points, sympy.Rational(1, 4))) in e.readout.value
    f = W.casteljau_explorer([[1.0, -2.0], [2.0, 1.0], [3.0, 1.0], [4.0, -1.0]])
    assert re.search(r"explorer-point'>([^<]*)<", f.readout.value).group(1) == "(2.5, 0.375)"
    assert re.search(r"explorer-point'>([^<]*)<", e.readout.value).group(1) == "(7/4, -19/64)"


def test_casteljau_level_trace_hull_and_extrapolation():
    e = W.casteljau_explorer()
    assert len(e.artists["point"].get_xdata()) == 1
    e.controls["level"].value = 1
    assert len(e.artists["point"].get_xdata()) == 0
    assert len(e.artists["levels"].get_segments()) == 1
    e.controls["hull"].value = True
    assert e.artists["hull"].get_visible()
    e.controls["trace"].value = True
    trace = e.artists["trace"].get_xydata()
    assert e.artists["trace"].get_visible() and trace[-1][0] <= float(e.state()["point"][0]) + 1e-9
    e.controls["t"].value = 1.4
    assert e.t == Q("1.4")
    assert np.allclose([float(v) for v in e.state()["point"]], bezier.evaluate(e.points, [1.4])[0])


def test_casteljau_update_with_new_number_of_points():
    e = W.casteljau_explorer()
    line = e.artists["levels"]
    e.update(points=[[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]])
    assert e.level == 4 and e.controls["level"].max == 4 and e.artists["levels"] is line
    assert fmt(e.state()["point"]) == fmt(bezier.de_casteljau(e.points, sympy.Rational(1, 2)))
