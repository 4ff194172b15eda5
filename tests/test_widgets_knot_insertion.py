"""The knot insertion explorer (course_lib.widgets.knot_insertion)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from widget_support import close_all

from course_lib import bspline, fmt, plotting
from course_lib import widgets as W


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def test_knot_insertion_preview_commit_and_point_on_curve():
    e = W.knot_insertion_explorer(degree=2)  # Bensid exemple 5.4
    assert fmt(e.state()["new_points"]) == "[(0, 0), (6, 12), (10, 12), (14, 8), (16, 4)]"
    assert e.state()["on_curve"] is None and len(e.artists["on_curve"].get_xdata()) == 0
    e.controls["times"].value = 2
    k = e.state()["on_curve"]
    assert k == 3 and list(e.state()["new_points"][k]) == list(
        bspline.de_boor(e.points, e.knots, 2, 2)
    )
    assert np.allclose(e.artists["on_curve"].get_xydata(), [[12, 10]])
    assert "lies on the curve" in e.readout.value

    ts, new_xy = plotting.bspline_samples(
        e.state()["new_points"], e.state()["new_knots"], 2, W.CURVE_SAMPLES
    )
    np.testing.assert_allclose(e.artists["new_curve"].get_xydata(), new_xy)
    np.testing.assert_allclose(
        new_xy, bspline.evaluate(e.points, e.knots, 2, ts), atol=1e-12
    )  # the same curve
    e.insert_button.click()
    assert len(e.points) == 6 and list(e.knots) == [0, 0, 0, 1, 2, 2, 3, 3, 3]
    e.controls["times"].value = 3
    assert e.state()["times_used"] == 1 and "at most 1 more" in e.message.value
