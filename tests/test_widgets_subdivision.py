"""The subdivision explorer (course_lib.widgets.subdivision)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import pytest
import sympy
from widget_support import close_all

from course_lib import bezier, fmt
from course_lib import widgets as W


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def test_subdivision_halves_and_depth():
    e = W.subdivision_explorer()
    left, right = bezier.subdivide(e.points, sympy.Rational(1, 2))
    assert fmt(e.state()["left"]) == fmt(left) and fmt(e.state()["right"]) == fmt(right)
    assert fmt(left) in e.readout.value
    for depth in (0, 1, 3):
        e.controls["depth"].value = depth
        assert (
            len(e.artists["left"].get_segments())
            == 2**depth
            == len(e.artists["right"].get_segments())
        )
    with pytest.raises(ValueError, match="tau must lie"):
        e.update(tau=2)
