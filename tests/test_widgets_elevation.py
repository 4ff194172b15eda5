"""The degree elevation explorer (course_lib.widgets.elevation)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from widget_support import close_all

from course_lib import bezier, fmt
from course_lib import widgets as W


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def test_elevation_polygon():
    e = W.elevation_explorer()
    e.controls["times"].value = 2
    E = bezier.elevate(e.points, 2)
    assert np.allclose(e.artists["elevated"].get_xydata(), np.array(E, dtype=float))
    assert fmt(E[1]) in e.readout.value
