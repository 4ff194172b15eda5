"""The weights explorer (course_lib.widgets.weights)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from widget_support import close_all

from course_lib import fmt
from course_lib import widgets as W


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def test_weights_conic_types_and_presets():
    e = W.weights_explorer()
    assert (
        e.state()["conic"] == "ellipse" and "(3/5, 4/5)" in e.readout.value
    )  # Bensid exemple 3.3
    e.controls["weights"][1].value = 2.0
    assert e.state()["conic"] == "hyperbola" and e.weights[1] == 2.0
    e.preset("parabola")
    assert e.state()["conic"] == "parabola"
    e.preset("circle")
    assert (
        fmt(e.state()["shoulder"]) == "(sqrt(2)/2, sqrt(2)/2)" and e.state()["conic"] == "ellipse"
    )
    xy = e.artists["curve"].get_xydata()
    np.testing.assert_allclose(np.hypot(xy[:, 0], xy[:, 1]), 1, atol=1e-12)
    e.presets["hyperbola"].click()
    assert e.state()["conic"] == "hyperbola"
    with pytest.raises(ValueError, match="positive"):
        e.update(weights=[1, -1, 1])
