"""course_lib.widgets.values: knot vectors typed as text."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import pytest
from widget_support import close_all

from course_lib import Q
from course_lib import widgets as W


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def test_parse_knots():
    assert W.parse_knots("[0, 1.5; 2]").tolist() == [0, Q("3/2"), 2]
    with pytest.raises(TypeError):
        W.parse_knots([0, 1])
