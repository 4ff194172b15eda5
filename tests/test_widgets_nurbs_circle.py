"""The NURBS circle explorer (course_lib.widgets.nurbs_circle)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
import sympy
from widget_support import close_all

from course_lib import Q, fmt, nurbs
from course_lib import widgets as W


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def test_nurbs_circle_exact_and_weight_sliders():
    e = W.nurbs_explorer()
    assert "x² + y² = 1" in e.readout.value and "(4/5, 3/5)" in e.readout.value
    assert len(e.controls["weights"]) == 7
    e.controls["weights"][1].value = 1.5
    assert e.weights[1] == Q("1.5")
    xy = e.artists["curve"].get_xydata()
    assert np.abs(np.hypot(xy[:, 0], xy[:, 1]) - 1).max() > 0.01
    e.controls["kind"].value = "nine"
    assert len(e.points) == 9 and len(e.controls["weights"]) == 9
    P, w, U, d = nurbs.circle(kind="nine")
    assert fmt(e.state()["point"]) == fmt(nurbs.de_boor(P, w, U, d, sympy.Rational(1, 8)))
    assert "x² + y² = 1" in e.readout.value
